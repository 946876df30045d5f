// pam_check_invariants: the invariants of ARCHITECTURE §5 checked on one
// tool output, so that every end-to-end test can hold every stage to them.
// A test-support program, not a product tool: it prints one line per failed
// check ("FAIL <check>: <detail>") and exits 1 when any check fails, 0 when
// all pass, 2 on a usage error and 3 when an input cannot be read.
//
// Checks on OUT_MESH alone: element validity (exact orientation), conformity
// and a manifold boundary (lib/mesh/validate.h), and boundary faces all
// covered by boundary elements. Against --reference (the tool's input):
// boundary refs kept, region volumes, identical connectivity, the fraction of
// elements kept. Against --model (and --vt): every node lies on the geometry
// of each entity its mesh pieces name. With --lineage (a tool that removes
// nodes and renumbers the rest, coarsen), the reference checks see OUT_MESH
// numbered as the reference through the lineage's node_source.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/tool.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "model/design_model.h"
#include "vt/mesh_model.h"
#include "vt/virtual_topology.h"

namespace {

using pam::ElementType;
using pam::Index;
using pam::Mesh;
using pam::Ref;

struct CheckResult {
  std::string name;
  bool passed = true;
  std::string detail;  // why it failed, or what was measured
  // The measured figure a tolerance applies to (largest relative volume
  // change, kept fraction, largest node distance / model diagonal), NaN
  // when the check has none. Tests derive tolerances from it.
  double value = std::numeric_limits<double>::quiet_NaN();
};

class Checks {
 public:
  void pass(const std::string& name, const std::string& detail = "") { results_.push_back({name, true, detail}); }
  void fail(const std::string& name, const std::string& detail) { results_.push_back({name, false, detail}); }
  // `why` is kept only when the check fails.
  void expect(bool ok, const std::string& name, const std::string& why) {
    results_.push_back({name, ok, ok ? std::string() : why});
  }
  void set_value(double v) { results_.back().value = v; }
  const std::vector<CheckResult>& results() const { return results_; }
  std::size_t failures() const {
    return static_cast<std::size_t>(
        std::count_if(results_.begin(), results_.end(), [](const CheckResult& r) { return !r.passed; }));
  }

 private:
  std::vector<CheckResult> results_;
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// ---------------------------------------------------------------------------
// Which blocks are regions and which are their boundary.

int top_dimension(const Mesh& mesh) { return mesh.top_dimension(); }

bool is_region_block(const Mesh& mesh, ElementType t) {
  return pam::element_dimension(t) == top_dimension(mesh) && top_dimension(mesh) >= 2;
}

bool is_boundary_block(const Mesh& mesh, ElementType t) {
  return pam::element_dimension(t) == top_dimension(mesh) - 1 && top_dimension(mesh) >= 2;
}

std::size_t count_elements(const Mesh& mesh, bool (*selected)(const Mesh&, ElementType)) {
  std::size_t n = 0;
  for (ElementType t : pam::kAllElementTypes)
    if (selected(mesh, t)) n += mesh.block(t).size();
  return n;
}

// An element by its type and its node set: equal keys mean the same element
// whatever the node order it was written in.
using ElementKey = std::array<Index, 9>;  // type, then up to 8 sorted nodes (kNoIndex padded)

ElementKey element_key(ElementType t, const Index* nodes) {
  ElementKey k;
  k.fill(pam::kNoIndex);
  k[0] = static_cast<Index>(t);
  const int n = pam::nodes_per_element(t);
  std::copy(nodes, nodes + n, k.begin() + 1);
  std::sort(k.begin() + 1, k.begin() + 1 + n);
  return k;
}

// ---------------------------------------------------------------------------
// Measures.

std::array<double, 3> sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

double triple(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

double tet_volume(const Mesh& m, const Index* e) {
  const double* a = m.point(e[0]);
  return triple(sub(m.point(e[1]), a), sub(m.point(e[2]), a), sub(m.point(e[3]), a)) / 6.0;
}

// The hex as the polyhedron whose faces are fanned from their centroids:
// a closed, consistently oriented triangle surface, so the divergence
// theorem gives its volume whatever the faces' warp.
double hex_volume(const Mesh& m, const Index* e) {
  double centre[3] = {0, 0, 0};
  for (int k = 0; k < 8; ++k)
    for (int d = 0; d < 3; ++d) centre[d] += m.point(e[k])[d] / 8.0;
  double v = 0;
  for (int s = 0; s < pam::local_side_count(ElementType::Hexahedron); ++s) {
    const auto& side = pam::local_side(ElementType::Hexahedron, s);
    double f[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) f[d] += m.point(e[side[k]])[d] / 4.0;
    for (int k = 0; k < 4; ++k) {
      const double* a = m.point(e[side[k]]);
      const double* b = m.point(e[side[(k + 1) % 4]]);
      v += triple(sub(a, centre), sub(b, centre), sub(f, centre)) / 6.0;
    }
  }
  return v;
}

// Signed area in the xy plane (planar meshes), unsigned area in 3D.
double polygon_area(const Mesh& m, const Index* e, int n) {
  if (m.dimension == 2) {
    double a = 0;
    for (int k = 0; k < n; ++k) {
      const double* p = m.point(e[k]);
      const double* q = m.point(e[(k + 1) % n]);
      a += p[0] * q[1] - q[0] * p[1];
    }
    return a / 2.0;
  }
  double area = 0;
  const double* o = m.point(e[0]);
  for (int k = 1; k + 1 < n; ++k) {
    const auto u = sub(m.point(e[k]), o);
    const auto w = sub(m.point(e[k + 1]), o);
    const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    area += std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / 2.0;
  }
  return area;
}

double element_measure(const Mesh& m, ElementType t, const Index* e) {
  switch (t) {
    case ElementType::Tetrahedron: return tet_volume(m, e);
    case ElementType::Hexahedron: return hex_volume(m, e);
    case ElementType::Triangle: return polygon_area(m, e, 3);
    case ElementType::Quadrilateral: return polygon_area(m, e, 4);
    case ElementType::Edge: break;
  }
  return 0;
}

// Volume (area) of each region, by element ref.
std::map<Ref, double> region_measures(const Mesh& m) {
  std::map<Ref, double> measures;
  for (ElementType t : pam::kAllElementTypes) {
    if (!is_region_block(m, t)) continue;
    const pam::ElementBlock& b = m.block(t);
    for (std::size_t e = 0; e < b.size(); ++e) measures[b.refs[e]] += element_measure(m, t, b.element(e));
  }
  return measures;
}

// ---------------------------------------------------------------------------
// The checks.

template <class Id, class Describe>
void expect_none(Checks& checks, const std::string& name, const pam::Findings<Id>& f, Describe describe) {
  if (f.empty()) {
    checks.pass(name);
    return;
  }
  std::ostringstream s;
  s << f.count << " found; first:";
  for (const Id& id : f.first) s << " " << describe(id);
  checks.fail(name, s.str());
}

std::string element_name(const pam::ElementId& id) {
  return std::string(pam::element_type_name(id.type)) + " " + std::to_string(id.index);
}

std::string face_name(const pam::FaceNodes& f) {
  std::string s = "(";
  for (Index n : f)
    if (n != pam::kNoIndex) s += (s.size() > 1 ? " " : "") + std::to_string(n);
  return s + ")";
}

std::string edge_name(const pam::EdgeNodes& e) {
  return "(" + std::to_string(e[0]) + " " + std::to_string(e[1]) + ")";
}

void check_validity(Checks& checks, const Mesh& out, const std::optional<Mesh>& reference) {
  const pam::Validation v = pam::validate(out);
  expect_none(checks, "indices", v.out_of_range, element_name);
  expect_none(checks, "repeated-nodes", v.repeated_nodes, element_name);
  expect_none(checks, "inverted", v.inverted, element_name);
  expect_none(checks, "degenerate", v.degenerate, element_name);
  expect_none(checks, "conformity", v.nonmanifold_faces, face_name);
  expect_none(checks, "nonconforming-faces", v.nonconforming_faces, face_name);
  expect_none(checks, "detached-boundary-elements", v.detached_boundary_elements, element_name);
  expect_none(checks, "nonmanifold-edges", v.nonmanifold_edges, edge_name);
  expect_none(checks, "nonmanifold-vertices", v.nonmanifold_vertices, [](Index n) { return std::to_string(n); });

  // A file may leave boundary faces without boundary elements; a tool whose
  // input covered them all must not lose any. Without a reference, a mesh
  // that has boundary elements at all is held to covering its boundary.
  bool must_cover = count_elements(out, is_boundary_block) > 0;
  if (reference) {
    const pam::Validation rv = pam::validate(*reference);
    must_cover = rv.unreferenced_boundary_faces.empty() && count_elements(*reference, is_boundary_block) > 0;
  }
  if (must_cover) expect_none(checks, "boundary-faces-referenced", v.unreferenced_boundary_faces, face_name);
}

void check_same_connectivity(Checks& checks, const Mesh& out, const Mesh& ref) {
  std::string why;
  if (out.node_count() != ref.node_count())
    why = std::to_string(out.node_count()) + " nodes, reference " + std::to_string(ref.node_count());
  for (ElementType t : pam::kAllElementTypes) {
    if (!why.empty()) break;
    const pam::ElementBlock& a = out.block(t);
    const pam::ElementBlock& b = ref.block(t);
    const std::string type = pam::element_type_plural(t);
    if (a.size() != b.size()) {
      why = std::to_string(a.size()) + " " + type + ", reference " + std::to_string(b.size());
      break;
    }
    for (std::size_t e = 0; e < a.size() && why.empty(); ++e) {
      if (!std::equal(a.element(e), a.element(e) + a.stride(), b.element(e)))
        why = std::string(pam::element_type_name(t)) + " " + std::to_string(e) + " has other nodes";
      else if (a.refs[e] != b.refs[e])
        why = std::string(pam::element_type_name(t)) + " " + std::to_string(e) + " has ref " +
              std::to_string(a.refs[e]) + ", reference " + std::to_string(b.refs[e]);
    }
  }
  if (why.empty() && out.corners != ref.corners) why = "other corners";
  checks.expect(why.empty(), "same-connectivity", why);
}

std::string ref_list(const std::set<Ref>& refs) {
  std::string s;
  for (Ref r : refs) s += (s.empty() ? "" : " ") + std::to_string(r);
  return s;
}

void check_boundary_refs(Checks& checks, const Mesh& out, const Mesh& ref) {
  std::set<Ref> out_refs, ref_refs;
  std::map<ElementKey, Ref> ref_faces;
  for (ElementType t : pam::kAllElementTypes) {
    if (is_boundary_block(ref, t)) {
      const pam::ElementBlock& b = ref.block(t);
      for (std::size_t e = 0; e < b.size(); ++e) {
        ref_refs.insert(b.refs[e]);
        ref_faces.emplace(element_key(t, b.element(e)), b.refs[e]);
      }
    }
  }
  std::size_t changed = 0;
  std::string first;
  for (ElementType t : pam::kAllElementTypes) {
    if (!is_boundary_block(out, t)) continue;
    const pam::ElementBlock& b = out.block(t);
    for (std::size_t e = 0; e < b.size(); ++e) {
      out_refs.insert(b.refs[e]);
      const auto it = ref_faces.find(element_key(t, b.element(e)));
      if (it != ref_faces.end() && it->second != b.refs[e]) {
        if (changed++ == 0)
          first = std::string(pam::element_type_name(t)) + " " + std::to_string(e) + " has ref " +
                  std::to_string(b.refs[e]) + ", reference " + std::to_string(it->second);
      }
    }
  }
  std::set<Ref> missing, extra;
  std::set_difference(ref_refs.begin(), ref_refs.end(), out_refs.begin(), out_refs.end(),
                      std::inserter(missing, missing.end()));
  std::set_difference(out_refs.begin(), out_refs.end(), ref_refs.begin(), ref_refs.end(),
                      std::inserter(extra, extra.end()));
  std::string why;
  if (!missing.empty()) why += "refs lost: " + ref_list(missing);
  if (!extra.empty()) why += std::string(why.empty() ? "" : "; ") + "refs added: " + ref_list(extra);
  checks.expect(why.empty(), "boundary-ref-set", why);
  checks.expect(changed == 0, "boundary-refs-kept",
                std::to_string(changed) + " unchanged boundary elements changed ref; first: " + first);
}

void check_volumes(Checks& checks, const Mesh& out, const Mesh& ref, double rel_tol) {
  const std::map<Ref, double> a = region_measures(out);
  const std::map<Ref, double> b = region_measures(ref);
  double total = 0;
  for (const auto& [r, v] : b) total += std::abs(v);
  std::string why;
  double worst = 0;
  for (const auto& [r, v] : b) {
    const auto it = a.find(r);
    if (it == a.end()) {
      why += (why.empty() ? "" : "; ") + std::string("region ") + std::to_string(r) + " lost";
      continue;
    }
    // Relative to the region itself; a region of (near) zero measure is held
    // to the whole mesh's measure so that rounding cannot fail it.
    const double scale = std::max(std::abs(v), 1e-12 * total);
    const double rel = std::abs(it->second - v) / scale;
    worst = std::max(worst, rel);
    if (rel > rel_tol)
      why += (why.empty() ? "" : "; ") + std::string("region ") + std::to_string(r) + ": " + fmt(it->second) +
             ", reference " + fmt(v) + " (relative change " + fmt(rel) + ")";
  }
  for (const auto& [r, v] : a)
    if (!b.count(r)) why += (why.empty() ? "" : "; ") + std::string("region ") + std::to_string(r) + " added";
  if (why.empty())
    checks.pass("volumes-preserved", "largest relative change " + fmt(worst));
  else
    checks.fail("volumes-preserved", why + " (tolerance " + fmt(rel_tol) + ")");
  checks.set_value(worst);
}

void check_kept_fraction(Checks& checks, const Mesh& out, const Mesh& ref, double minimum) {
  std::vector<ElementKey> present;
  for (ElementType t : pam::kAllElementTypes) {
    if (!is_region_block(out, t)) continue;
    const pam::ElementBlock& b = out.block(t);
    for (std::size_t e = 0; e < b.size(); ++e) present.push_back(element_key(t, b.element(e)));
  }
  std::sort(present.begin(), present.end());
  std::size_t total = 0, kept = 0;
  for (ElementType t : pam::kAllElementTypes) {
    if (!is_region_block(ref, t)) continue;
    const pam::ElementBlock& b = ref.block(t);
    for (std::size_t e = 0; e < b.size(); ++e) {
      ++total;
      if (std::binary_search(present.begin(), present.end(), element_key(t, b.element(e)))) ++kept;
    }
  }
  const double fraction = total ? static_cast<double>(kept) / static_cast<double>(total) : 1.0;
  const std::string detail = std::to_string(kept) + " of " + std::to_string(total) +
                             " reference elements kept (" + fmt(fraction) + ", minimum " + fmt(minimum) + ")";
  if (fraction >= minimum)
    checks.pass("kept-fraction", detail);
  else
    checks.fail("kept-fraction", detail);
  checks.set_value(fraction);
}

// Every node must lie on each model entity its mesh pieces name: a corner
// at its vertex, a node of an edge element with ref r on edge r, a node of a
// boundary triangle/quad (or of a face element of a 2D mesh) on face r.
// This covers the node's classification (its lowest entity) and the
// entities above it, and needs no derived ids.
void check_on_model(Checks& checks, const Mesh& out, const pam::MeshModel& model, double rel_tol) {
  const double tol = rel_tol * model.design().diagonal();
  std::set<std::pair<Index, pam::EntityKey>> claims;
  for (Index c : out.corners) claims.insert({c, pam::EntityKey{0, out.node_refs[c]}});
  for (ElementType t : pam::kAllElementTypes) {
    const int dim = pam::element_dimension(t);
    if (dim > 2) continue;
    const pam::ElementBlock& b = out.block(t);
    for (std::size_t e = 0; e < b.size(); ++e)
      for (int k = 0; k < b.stride(); ++k) claims.insert({b.element(e)[k], pam::EntityKey{dim, b.refs[e]}});
  }
  std::size_t off = 0, off_nodes = 0, unknown = 0, checked = 0;
  Index last_off_node = pam::kNoIndex;
  double worst = 0;
  std::string first_off, first_unknown;
  std::set<pam::EntityKey> unknown_entities;
  for (const auto& [node, entity] : claims) {
    if (!model.has(entity)) {
      if (unknown_entities.insert(entity).second && unknown_entities.size() <= 4)
        first_unknown += (first_unknown.empty() ? "" : ", ") + pam::entity_name(entity) + " (node " +
                         std::to_string(node) + ")";
      ++unknown;
      continue;
    }
    if (!model.has_geometry(entity)) continue;  // a split face: placed, not projected
    const double* p = out.point(node);
    const pam::Projection pr = model.project(entity, pam::Vec3{p[0], p[1], p[2]});
    ++checked;
    worst = std::max(worst, pr.distance);
    if (pr.distance <= tol) continue;
    if (node != last_off_node) ++off_nodes;
    last_off_node = node;
    if (off++ < 4)
      first_off += (first_off.empty() ? "" : ", ") + std::string("node ") + std::to_string(node) + " is " +
                   fmt(pr.distance) + " from " + pam::entity_name(entity);
  }
  checks.expect(unknown == 0, "entities-in-model",
                std::to_string(unknown_entities.size()) + " entities the model lacks: " + first_unknown);
  const std::string measured = std::to_string(checked) + " node-entity pairs, largest distance " + fmt(worst) +
                               " (tolerance " + fmt(tol) + ")";
  if (off == 0)
    checks.pass("nodes-on-model", measured);
  else
    checks.fail("nodes-on-model", std::to_string(off_nodes) + " nodes off their entities; first: " + first_off + "; " +
                                      measured);
  checks.set_value(model.design().diagonal() > 0 ? worst / model.design().diagonal() : worst);
}

}  // namespace

// `out` with its nodes numbered as the reference's, through the lineage's
// node_source (each output node is the input node it was); the reference's
// nodes the output lost keep their reference positions, in no element, and
// inserted nodes (no source) follow the reference's.
Mesh in_reference_ids(const Mesh& out, const Mesh& ref, const pam::lineage::Lineage& l) {
  if (static_cast<std::size_t>(l.output_nodes()) != out.node_count() ||
      static_cast<std::size_t>(l.input_nodes) != ref.node_count())
    throw pam::Error(pam::ErrorKind::BadInput, "the lineage does not join the meshes", "", 0,
                     "it goes from " + std::to_string(l.input_nodes) + " to " + std::to_string(l.output_nodes()) +
                         " nodes; the reference has " + std::to_string(ref.node_count()) + ", the mesh " +
                         std::to_string(out.node_count()));
  Mesh m = out;
  m.coords = ref.coords;
  m.node_refs = ref.node_refs;
  m.node_refs.resize(ref.node_count(), 0);
  m.point_data.clear();
  m.msh.reset();
  std::vector<Index> to_ref(out.node_count());
  for (std::size_t n = 0; n < out.node_count(); ++n) {
    Index s = l.node_source[n];
    if (s == pam::kNoIndex) {
      s = static_cast<Index>(m.coords.size() / 3);
      m.coords.insert(m.coords.end(), {0.0, 0.0, 0.0});
      m.node_refs.push_back(0);
    } else if (s < 0 || static_cast<std::size_t>(s) >= ref.node_count()) {
      throw pam::Error(pam::ErrorKind::BadInput, "the lineage does not join the meshes", "", 0,
                       "output node " + std::to_string(n) + " has source " + std::to_string(s) +
                           ", not a reference node");
    }
    to_ref[n] = s;
    for (int k = 0; k < 3; ++k) m.coords[3 * static_cast<std::size_t>(s) + k] = out.coords[3 * n + k];
    if (n < out.node_refs.size()) m.node_refs[static_cast<std::size_t>(s)] = out.node_refs[n];
  }
  for (pam::ElementBlock& b : m.blocks)
    for (Index& v : b.nodes) v = to_ref[static_cast<std::size_t>(v)];
  for (Index& v : m.corners) v = to_ref[static_cast<std::size_t>(v)];
  for (Index& v : m.required_vertices) v = to_ref[static_cast<std::size_t>(v)];
  return m;
}

int main(int argc, char** argv) {
  CLI::App app{
      "pam_check_invariants: check a tool's output against the invariants of ARCHITECTURE §5 (test support).\n"
      "  pam_check_invariants OUT_MESH [--model MODEL.msh] [--vt VT.json] [--reference IN_MESH [--lineage L.json]]\n"
      "      [--same-connectivity] [--volumes-preserved REL_TOL] [--geometry-tol REL]\n"
      "      [--kept-fraction-min F] [--json -]\n"
      "Prints 'FAIL <check>: <detail>' per failed check; exit 0 all pass, 1 a check failed,\n"
      "2 usage error, 3 unreadable input."};
  std::string out_path, model_path, vt_path, reference_path, json_path, lineage_path;
  bool same_connectivity = false;
  std::optional<double> volume_tol, kept_min;
  double geometry_tol = 1e-6;
  app.add_option("mesh", out_path, "the mesh to check")->required();
  app.add_option("--model", model_path, "design model (geometry mesh): nodes must lie on their entities");
  app.add_option("--vt", vt_path, "mesh model (.vt.json) over --model; default: the design model itself");
  app.add_option("--reference", reference_path, "the mesh the tool read: refs, volumes and connectivity compare to it");
  app.add_option("--lineage", lineage_path,
                 "the tool's lineage (pam.lineage/1), for a mesh whose nodes it renumbered: the reference checks "
                 "compare through its node_source");
  app.add_flag("--same-connectivity", same_connectivity, "element blocks must equal the reference's");
  app.add_option("--volumes-preserved", volume_tol, "each region's volume (area) within this relative change");
  app.add_option("--geometry-tol", geometry_tol,
                 "distance allowed from a node to its entity, as a fraction of the model's bounding-box diagonal")
      ->capture_default_str();
  app.add_option("--kept-fraction-min", kept_min, "minimum fraction of the reference's elements kept unchanged");
  app.add_option("--json", json_path, "write the results as JSON to stdout ('-' only)")->check(CLI::IsMember({"-"}));
  pam::cli::CommonOptions common;

  return pam::cli::run("pam_check_invariants", app, argc, argv, common, [&]() -> int {
    const bool needs_reference = same_connectivity || volume_tol || kept_min;
    if (needs_reference && reference_path.empty()) {
      std::fprintf(stderr,
                   "pam_check_invariants: error: --same-connectivity, --volumes-preserved and --kept-fraction-min "
                   "need --reference IN_MESH\n");
      return pam::cli::kUsage;
    }
    if (!lineage_path.empty() && reference_path.empty()) {
      std::fprintf(stderr, "pam_check_invariants: error: --lineage needs --reference IN_MESH\n");
      return pam::cli::kUsage;
    }
    if (!vt_path.empty() && model_path.empty()) {
      std::fprintf(stderr, "pam_check_invariants: error: --vt needs --model MODEL\n");
      return pam::cli::kUsage;
    }
    const Mesh out = pam::read_mesh(out_path);
    std::optional<Mesh> reference;
    if (!reference_path.empty()) reference = pam::read_mesh(reference_path);
    std::optional<pam::DesignModel> design;
    std::optional<pam::MeshModel> model;
    if (!model_path.empty()) {
      design = pam::DesignModel::load(model_path);
      if (vt_path.empty())
        model.emplace(*design);
      else
        model.emplace(*design, pam::read_virtual_topology(vt_path), vt_path);
    }

    Checks checks;
    check_validity(checks, out, reference);
    if (reference) {
      std::optional<Mesh> renumbered;
      if (!lineage_path.empty()) renumbered = in_reference_ids(out, *reference, pam::lineage::read_lineage(lineage_path));
      const Mesh& compared = renumbered ? *renumbered : out;
      check_boundary_refs(checks, compared, *reference);
      if (same_connectivity) check_same_connectivity(checks, compared, *reference);
      if (volume_tol) check_volumes(checks, out, *reference, *volume_tol);
      if (kept_min) check_kept_fraction(checks, compared, *reference, *kept_min);
    }
    if (model) check_on_model(checks, out, *model, geometry_tol);

    std::FILE* lines = json_path.empty() ? stdout : stderr;
    for (const CheckResult& r : checks.results())
      if (!r.passed) std::fprintf(lines, "FAIL %s: %s\n", r.name.c_str(), r.detail.c_str());
    const int exit_code = checks.failures() ? pam::cli::kCheckFailed : pam::cli::kDone;
    if (!json_path.empty()) {
      nlohmann::ordered_json j;
      j["schema"] = "pam.check_invariants/1";
      j["mesh"] = out_path;
      j["reference"] = reference_path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(reference_path);
      j["model"] = model_path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(model_path);
      j["failures"] = checks.failures();
      nlohmann::ordered_json list = nlohmann::ordered_json::array();
      for (const CheckResult& r : checks.results())
        list.push_back({{"check", r.name},
                        {"passed", r.passed},
                        {"detail", r.detail},
                        {"value", std::isnan(r.value) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.value)}});
      j["checks"] = list;
      j["exit_code"] = exit_code;
      std::cout << j.dump(2) << "\n";
    }
    return exit_code;
  });
}
