#include "refine/tetgen_engine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <vector>

#include <tetgen.h>

#include "core/error.h"
#include "geom/predicates.h"
#include "quality/simplex_metrics.h"
#include "refine/refine_report.h"
#include "refine/tetgen_child.h"

namespace pam::refine {

namespace {

std::string format_switches(const TetgenOptions& o) {
  // r: refine the given tets; q: quality bound (radius-edge, and minimum
  // dihedral angle when given); A: carry region attributes; Q: quiet (the
  // library never prints); Y on request: keep boundary faces; m with sizes:
  // TetGen's sizing by point metrics.
  std::string s = "rq" + tetgen_number(o.radius_edge);
  if (o.min_dihedral > 0) s += "/" + tetgen_number(o.min_dihedral);
  s += "AQ";
  if (!o.node_size.empty()) s += "m";
  if (o.keep_boundary) s += "Y";
  s += o.extra_switches;
  return s;
}

struct TetQuality {
  std::int64_t bad = 0;
  double worst_radius_edge = 0;
  double min_dihedral = 180;
  std::int64_t not_positive = 0;
};

TetQuality tet_quality(const Mesh& m, double bound) {
  TetQuality q;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    const TetMetrics metrics = tet_metrics(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3]));
    if (metrics.radius_edge > bound) ++q.bad;
    q.worst_radius_edge = std::max(q.worst_radius_edge, metrics.radius_edge);
    q.min_dihedral = std::min(q.min_dihedral, metrics.min_dihedral);
    if (orient3d(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])) != Sign::Positive) ++q.not_positive;
  }
  return q;
}

}  // namespace

TetgenResult refine_with_tetgen(const Mesh& mesh, const TetgenOptions& o) {
  const char* what = "cannot refine with tetgen";
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  if (tets.empty()) throw_bad_input(what, "", 0, "the mesh has no tetrahedra (tetgen refines tet meshes only)");
  if (!mesh.block(ElementType::Hexahedron).empty() || !mesh.block(ElementType::Quadrilateral).empty())
    throw_bad_input(what, "", 0, "the mesh has hexahedra or quadrilaterals; tetgen takes tets and triangles only");

  TetgenResult result;
  TetgenStats& st = result.stats;
  st.switches = format_switches(o);
  st.nodes_before = static_cast<std::int64_t>(mesh.node_count());
  st.tets_before = static_cast<std::int64_t>(tets.size());
  st.triangles_before = static_cast<std::int64_t>(mesh.block(ElementType::Triangle).size());
  const TetQuality q0 = tet_quality(mesh, o.radius_edge);
  st.bad_before = q0.bad;
  st.worst_radius_edge_before = q0.worst_radius_edge;
  st.min_dihedral_before = q0.min_dihedral;

  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(mesh.node_count());
  in.pointlist = tetgen_array(mesh.coords);
  in.numberofcorners = 4;
  in.numberoftetrahedra = static_cast<int>(tets.size());
  // TetGen's positive tet is VTK/MEDIT's (orient3d > 0): no reordering.
  in.tetrahedronlist = tetgen_array(std::vector<int>(tets.nodes.begin(), tets.nodes.end()));
  in.numberoftetrahedronattributes = 1;
  in.tetrahedronattributelist = tetgen_array(std::vector<double>(tets.refs.begin(), tets.refs.end()));
  const ElementBlock& tris = mesh.block(ElementType::Triangle);
  if (!tris.empty()) {
    in.numberoftrifaces = static_cast<int>(tris.size());
    in.trifacelist = tetgen_array(std::vector<int>(tris.nodes.begin(), tris.nodes.end()));
    in.trifacemarkerlist = tetgen_array(std::vector<int>(tris.refs.begin(), tris.refs.end()));
  }
  const ElementBlock& edges = mesh.block(ElementType::Edge);
  if (!edges.empty()) {
    in.numberofedges = static_cast<int>(edges.size());
    in.edgelist = tetgen_array(std::vector<int>(edges.nodes.begin(), edges.nodes.end()));
    in.edgemarkerlist = tetgen_array(std::vector<int>(edges.refs.begin(), edges.refs.end()));
  }

  if (!o.node_size.empty()) {
    // -m's isotropic form: one size per point, the edge length wanted there.
    if (o.node_size.size() != mesh.node_count()) throw_internal("tetgen: one size per node expected");
    in.numberofpointmtrs = 1;
    in.pointmtrlist = tetgen_array(o.node_size);
  }
  TetgenOutput out;
  if (const int code = tetrahedralize_in_child(st.switches, in, out); code != 0) {
    if (code == 1 || code == 2) throw_internal(std::string("tetgen: ") + tetgen_failure(code));
    throw_bad_input(what, "", 0, std::string("tetgen ") + tetgen_failure(code) + " (code " + std::to_string(code) + ")");
  }
  if (out.point_count() < in.numberofpoints)
    throw_internal("tetgen returned fewer points than it was given");
  if (out.corners < 4) throw_internal("tetgen returned tets of " + std::to_string(out.corners) + " corners");

  Mesh& m = result.mesh;
  m = mesh;
  for (auto& b : m.blocks) b.clear();
  m.cell_data.clear();
  m.coords = out.points;
  m.node_refs.resize(static_cast<std::size_t>(out.point_count()), 0);
  // 0 at TetGen's new points: it gives no lineage to interpolate by (the tool warns).
  for (DataArray& a : m.point_data) a.values.resize(static_cast<std::size_t>(out.point_count()) * a.components, 0.0);
  ElementBlock& tb = m.block(ElementType::Tetrahedron);
  const std::size_t tet_count = out.corners > 0 ? out.tets.size() / static_cast<std::size_t>(out.corners) : 0;
  for (std::size_t e = 0; e < tet_count; ++e) {
    const int* v = out.tets.data() + static_cast<std::size_t>(out.corners) * e;
    const Index t[4] = {v[0], v[1], v[2], v[3]};
    const std::size_t a = static_cast<std::size_t>(std::max(out.tet_attributes, 0)) * e;
    const Ref ref = out.tet_attributes > 0 && a < out.attributes.size() ? static_cast<Ref>(std::lround(out.attributes[a])) : 0;
    tb.add(t, ref);
  }
  ElementBlock& fb = m.block(ElementType::Triangle);
  for (std::size_t f = 0; f < out.trifaces.size() / 3; ++f) {
    const int* v = out.trifaces.data() + 3 * f;
    const Index t[3] = {v[0], v[1], v[2]};
    const Ref ref = f < out.triface_markers.size() ? out.triface_markers[f] : 0;
    // Faces TetGen marks 0 are interior faces it lists with -f; not ours.
    if (ref == 0 && !tris.empty()) continue;
    fb.add(t, ref);
  }
  ElementBlock& eb = m.block(ElementType::Edge);
  if (!edges.empty()) {
    // TetGen marks every boundary edge, not only the segments it was given
    // (plain boundary edges get 1), so an output edge is kept only when it
    // lies on an input edge element of its marker.
    std::map<Ref, std::vector<std::size_t>> input_edges_of;
    for (std::size_t e = 0; e < edges.size(); ++e) input_edges_of[edges.refs[e]].push_back(e);
    auto on_segment = [&](const double* p, const double* a, const double* b) {
      if (!collinear3d(a, b, p)) return false;
      double t = 0, len2 = 0;
      for (int k = 0; k < 3; ++k) {
        t += (p[k] - a[k]) * (b[k] - a[k]);
        len2 += (b[k] - a[k]) * (b[k] - a[k]);
      }
      return t >= 0 && t <= len2;
    };
    for (std::size_t e = 0; e < out.edges.size() / 2; ++e) {
      const Ref ref = e < out.edge_markers.size() ? out.edge_markers[e] : 0;
      const auto it = input_edges_of.find(ref);
      if (it == input_edges_of.end()) continue;
      const Index v[2] = {out.edges[2 * e], out.edges[2 * e + 1]};
      for (std::size_t i : it->second) {
        const double* a = mesh.point(edges.element(i)[0]);
        const double* b = mesh.point(edges.element(i)[1]);
        if (on_segment(m.point(v[0]), a, b) && on_segment(m.point(v[1]), a, b)) {
          eb.add(v, ref);
          break;
        }
      }
    }
  }
  m.ridges.clear();

  std::set<std::array<Index, 4>> input_tets;
  for (std::size_t e = 0; e < tets.size(); ++e) {
    std::array<Index, 4> k;
    std::copy(tets.element(e), tets.element(e) + 4, k.begin());
    std::sort(k.begin(), k.end());
    input_tets.insert(k);
  }
  for (std::size_t e = 0; e < tb.size(); ++e) {
    std::array<Index, 4> k;
    std::copy(tb.element(e), tb.element(e) + 4, k.begin());
    std::sort(k.begin(), k.end());
    if (input_tets.count(k)) ++st.kept;
  }
  st.nodes_after = out.point_count();
  st.inserted = st.nodes_after - st.nodes_before;
  st.tets_after = static_cast<std::int64_t>(tb.size());
  st.triangles_after = static_cast<std::int64_t>(fb.size());
  const TetQuality q1 = tet_quality(m, o.radius_edge);
  st.bad_after = q1.bad;
  st.worst_radius_edge_after = q1.worst_radius_edge;
  st.min_dihedral_after = q1.min_dihedral;
  st.inverted_after = q1.not_positive;
  // Every bound asked for: TetGen's -q D is a goal it may miss, as refine's is.
  st.target_met = q1.bad == 0 && q1.not_positive == 0 && !(o.min_dihedral > 0 && q1.min_dihedral < o.min_dihedral);
  return result;
}

nlohmann::ordered_json tetgen_report(const std::string& input, const std::string& output, int exit_code,
                                     const Mesh& before, const TetgenResult& result, const TetgenOptions& options) {
  using Json = nlohmann::ordered_json;
  const TetgenStats& s = result.stats;
  Json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "refine";
  j["input"] = input;
  j["output"] = output;
  j["status"] = s.target_met ? "target met" : "target not met";
  j["exit_code"] = exit_code;
  j["engine"] = "tetgen";
  j["options"] = Json{{"radius_edge", options.radius_edge}, {"min_dihedral", options.min_dihedral},
                      {"keep_boundary", options.keep_boundary}, {"switches", s.switches}};
  j["tets"] = Json{{"before", s.tets_before},
                   {"after", s.tets_after},
                   {"kept", s.kept},
                   {"kept_fraction", s.tets_before ? static_cast<double>(s.kept) / static_cast<double>(s.tets_before) : 1.0}};
  j["triangles"] = Json{{"before", s.triangles_before}, {"after", s.triangles_after}};
  j["nodes"] = Json{{"before", s.nodes_before}, {"after", s.nodes_after}, {"inserted", s.inserted}};
  j["bad"] = Json{{"radius_edge_before", s.bad_before}, {"radius_edge_after", s.bad_after}};
  j["quality"] = Json{{"before", Json{{"worst_radius_edge", s.worst_radius_edge_before}, {"min_dihedral", s.min_dihedral_before}}},
                      {"after", Json{{"worst_radius_edge", s.worst_radius_edge_after},
                                     {"min_dihedral", s.min_dihedral_after},
                                     {"inverted", s.inverted_after}}}};
  Json vols = Json::array();
  double worst = 0;
  for (const RegionVolume& v : region_volumes(before, result.mesh)) {
    vols.push_back(Json{{"ref", v.ref}, {"before", v.before}, {"after", v.after}, {"relative_change", v.relative_change()}});
    worst = std::max(worst, std::abs(v.relative_change()));
  }
  j["volumes"] = vols;
  j["max_relative_volume_change"] = worst;
  j["target_met"] = s.target_met;
  return j;
}

}  // namespace pam::refine
