#include "remesh/model_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "coarsen/coarsen.h"
#include "geom/vec3.h"
#include "model/closest_point_tree.h"
#include "model/local_projection.h"
#include "quality/simplex_metrics.h"
#include "remesh/orientation.h"
#include "remesh/surface_shells.h"
#include "remesh/tet_faces.h"
#include "simplex/simplex_geometry.h"

namespace pam::remesh {
namespace {

using Tri = std::array<Index, 3>;

std::string volume_name(Ref v) { return "volume " + std::to_string(v); }

// One part's new surface: the triangles of its volume's faces in mesh node
// ids, turned so that each closed shell of them has the part on its
// positive side. False (with the reason) when a side is not used by
// exactly two of them.
bool orient_shells(const Mesh& mesh, std::vector<Tri>& tris, Ref volume, std::string* why) {
  // Every side with its triangle and whether the triangle runs it from its
  // lower node, sorted so that the uses of one side are adjacent.
  struct SideUse {
    Index lo, hi;
    Index tri;
    bool forward;
    bool operator<(const SideUse& o) const {
      return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : tri < o.tri;
    }
  };
  std::vector<SideUse> uses;
  uses.reserve(3 * tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = tris[t][k], b = tris[t][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<Index>(t), a < b});
    }
  std::sort(uses.begin(), uses.end());
  // Per triangle side, the other triangle on it and whether the two run it
  // the same way (then one of them must turn).
  std::vector<std::array<std::pair<Index, bool>, 3>> across(tris.size());
  std::vector<int> filled(tris.size(), 0);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    if (j - i != 2) {
      *why = "the model's faces around " + volume_name(volume) + " are not a closed surface (a side of " +
             std::to_string(j - i) + " of their triangles)";
      return false;
    }
    const SideUse &x = uses[i], &y = uses[i + 1];
    const bool same_way = x.forward == y.forward;
    across[static_cast<std::size_t>(x.tri)][static_cast<std::size_t>(filled[static_cast<std::size_t>(x.tri)]++)] = {y.tri, same_way};
    across[static_cast<std::size_t>(y.tri)][static_cast<std::size_t>(filled[static_cast<std::size_t>(y.tri)]++)] = {x.tri, same_way};
    i = j;
  }

  // Each triangle turned to agree with the first of its shell (a walk
  // through the sides), then each shell turned whole to the rule of
  // surface_shells.h: the outer one enclosing a positive volume, the
  // others (cavities) a negative one.
  std::vector<std::uint8_t> reached(tris.size(), 0), turn(tris.size(), 0);
  for (std::size_t seed = 0; seed < tris.size(); ++seed) {
    if (reached[seed]) continue;
    reached[seed] = 1;
    std::vector<Index> stack{static_cast<Index>(seed)};
    while (!stack.empty()) {
      const std::size_t t = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      for (const auto& [u, same_way] : across[t]) {
        const std::size_t ui = static_cast<std::size_t>(u);
        if (reached[ui]) continue;
        reached[ui] = 1;
        turn[ui] = static_cast<std::uint8_t>(turn[t] ^ (same_way ? 1 : 0));
        stack.push_back(u);
      }
    }
  }
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (turn[t]) std::swap(tris[t][1], tris[t][2]);
  const SurfaceShells shells = surface_shells(mesh, tris);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const std::size_t k = static_cast<std::size_t>(shells.shell[t]);
    if ((shells.volume[k] > 0) != (k == shells.outer)) std::swap(tris[t][1], tris[t][2]);
  }
  return true;
}

// Per input face ref, a tree over its triangles, for the lineage: the old
// boundary triangle nearest a new surface node on the same faces.
struct OldTriangles {
  const Mesh& mesh;
  std::map<Ref, std::vector<Index>> by_ref;  // input triangle ids
  std::map<Ref, ClosestPointTree> trees;

  explicit OldTriangles(const Mesh& m) : mesh(m) {
    const ElementBlock& tb = m.block(ElementType::Triangle);
    for (std::size_t e = 0; e < tb.size(); ++e) by_ref[tb.refs[e]].push_back(static_cast<Index>(e));
    for (const auto& [ref, ids] : by_ref) {
      std::vector<PieceBox> boxes;
      boxes.reserve(ids.size());
      for (Index e : ids) {
        const Index* v = tb.element(static_cast<std::size_t>(e));
        PieceBox b{to_vec3(m.point(v[0])), to_vec3(m.point(v[0]))};
        for (int k = 1; k < 3; ++k)
          for (int d = 0; d < 3; ++d) {
            b.lo[d] = std::min(b.lo[d], m.point(v[k])[d]);
            b.hi[d] = std::max(b.hi[d], m.point(v[k])[d]);
          }
        boxes.push_back(b);
      }
      trees.emplace(ref, ClosestPointTree(boxes));
    }
  }

  Vec3 corner(Index e, int k) const {
    return to_vec3(mesh.point(mesh.block(ElementType::Triangle).element(static_cast<std::size_t>(e))[k]));
  }

  // The nearest old triangle to p among those of `refs` (all of them when
  // none of refs has any), ties to the lower ref, and p's weights there.
  std::pair<Index, std::array<double, 3>> nearest(const Vec3& p, const std::set<Ref>& refs) const {
    Index best = kNoIndex;
    double best_d2 = std::numeric_limits<double>::infinity();
    Vec3 best_point = p;
    const auto search = [&](Ref ref) {
      const auto it = trees.find(ref);
      if (it == trees.end()) return;
      const std::vector<Index>& ids = by_ref.at(ref);
      const Index piece = it->second.closest(p, &best_d2, [&](Index i) {
        const Index e = ids[static_cast<std::size_t>(i)];
        TriangleRegion region;
        return squared_norm(closest_on_triangle(p, corner(e, 0), corner(e, 1), corner(e, 2), &region) - p);
      });
      if (piece == kNoIndex) return;
      best = ids[static_cast<std::size_t>(piece)];
      TriangleRegion region;
      best_point = closest_on_triangle(p, corner(best, 0), corner(best, 1), corner(best, 2), &region);
    };
    for (Ref r : refs) search(r);
    if (best == kNoIndex)
      for (const auto& [ref, ids] : by_ref) search(ref);
    if (best == kNoIndex) return {kNoIndex, {1, 0, 0}};
    return {best, simplex::triangle_barycentric(corner(best, 0), corner(best, 1), corner(best, 2), best_point)};
  }
};

}  // namespace

ModelSurface model_surface(const Mesh& mesh, Region& region, const MeshModel& model, double radius_edge,
                           const ModelSurfaceSizing* sizing) {
  ModelSurface result;
  const auto refuse = [&](std::string why) {
    result.failure = std::move(why);
    return result;
  };
  const DesignModel& design = model.design();
  const Mesh& geometry = design.mesh();
  if (mesh.block(ElementType::Triangle).empty()) return refuse("the mesh has no boundary triangles to take the lineage from");

  // The faces of each part's volume, and each face's design triangles.
  std::set<Ref> volumes;
  std::map<int, std::vector<Tri>> face_triangles;  // mesh-model face -> its members' triangles, design node ids
  for (const RegionPart& p : region.parts) {
    if (!model.has({3, p.ref})) return refuse(volume_name(p.ref) + " of the mesh is no volume of the model");
    if (!volumes.insert(p.ref).second) return refuse(volume_name(p.ref) + " is in two pieces of the mesh");
    if (!p.embedded.empty()) return refuse(volume_name(p.ref) + " has triangles inside it");
    const std::vector<int>& faces = model.boundary({3, p.ref});
    if (faces.empty()) return refuse("the model gives " + volume_name(p.ref) + " no bounding faces");
    for (int f : faces) {
      if (face_triangles.count(f)) continue;
      std::vector<Tri>& list = face_triangles[f];
      for (int member : model.members({2, f}))
        for (const auto& t : design.face_triangles(member)) list.push_back(t);
      if (list.empty()) return refuse("face " + std::to_string(f) + " has no triangles in the model");
    }
  }

  // The model's surface as a triangle mesh of its own: the faces' design
  // triangles (ref: the mesh-model face), the edges' polylines (ref: the
  // mesh-model edge) and the vertices as corners (node ref: the vertex).
  Mesh surface;
  surface.dimension = 3;
  {
    std::vector<Index> node_of(geometry.node_count(), kNoIndex);  // design node -> surface node
    const auto surface_node = [&](Index d) {
      Index& n = node_of[static_cast<std::size_t>(d)];
      if (n == kNoIndex) {
        const double* x = geometry.point(d);
        n = surface.add_node(x[0], x[1], x[2], 0);
      }
      return n;
    };
    for (const auto& [f, list] : face_triangles)
      for (const Tri& t : list) {
        const Index v[3] = {surface_node(t[0]), surface_node(t[1]), surface_node(t[2])};
        surface.block(ElementType::Triangle).add(v, f);
      }
    std::set<int> edges;
    for (const auto& [f, list] : face_triangles)
      for (int e : model.boundary({2, f})) edges.insert(e);
    for (int e : edges)
      for (int member : model.members({1, e})) {
        const std::vector<Index>& poly = design.edge_polyline(member);
        for (std::size_t k = 0; k + 1 < poly.size(); ++k) {
          const Index seg[2] = {surface_node(poly[k]), surface_node(poly[k + 1])};
          surface.block(ElementType::Edge).add(seg, e);
        }
      }
    std::set<Index> corners;
    for (int e : edges)
      for (int v : model.boundary({1, e}))
        for (int member : model.members({0, v})) {
          // The design vertex is an end of its edges' polylines: the end nearest its point.
          const Vec3 at = design.vertex_point(member);
          Index best = kNoIndex;
          double best_d = std::numeric_limits<double>::infinity();
          for (int de : model.members({1, e}))
            for (Index end : {design.edge_polyline(de).front(), design.edge_polyline(de).back()}) {
              const double d = distance(to_vec3(geometry.point(end)), at);
              if (d < best_d) best_d = d, best = end;
            }
          if (best != kNoIndex && corners.insert(surface_node(best)).second) {
            surface.corners.push_back(surface_node(best));
            surface.node_refs[static_cast<std::size_t>(surface_node(best))] = v;
          }
        }
  }
  const OldTriangles old(mesh);
  // The faces each surface node lies on, for its nearest old triangle.
  const auto faces_of_nodes = [](const Mesh& m) {
    std::vector<std::set<Ref>> at(m.node_count());
    const ElementBlock& t = m.block(ElementType::Triangle);
    for (std::size_t e = 0; e < t.size(); ++e)
      for (int k = 0; k < 3; ++k) at[static_cast<std::size_t>(t.element(e)[k])].insert(t.refs[e]);
    return at;
  };

  // With the sizes the mesh should have, the model's surface is coarsened
  // to them first (coarsen's triangle engine, its rules keeping every face,
  // edge and vertex): a design model is finer than the analysis mesh.
  if (sizing) {
    const std::vector<std::set<Ref>> faces_at = faces_of_nodes(surface);
    coarsen::CoarsenOptions co;
    co.size_map.sizes.resize(surface.node_count());
    co.size_map.source = "the mesh's size at the nearest boundary triangle";
    for (std::size_t n = 0; n < surface.node_count(); ++n) {
      const auto [triangle, w] = old.nearest(to_vec3(surface.point(static_cast<Index>(n))), faces_at[n]);
      const Index* v = mesh.block(ElementType::Triangle).element(static_cast<std::size_t>(triangle));
      double h = 0;
      for (int k = 0; k < 3; ++k) h += w[static_cast<std::size_t>(k)] * sizing->input_size[static_cast<std::size_t>(v[k])];
      co.size_map.sizes[n] = h > 0 ? h : std::numeric_limits<double>::max();
    }
    co.radius_edge = sizing->radius_edge;
    const coarsen::CoarsenResult coarse = coarsen::coarsen(surface, &model, co);
    result.surface_collapses = coarse.stats.collapses();
    surface = coarse.mesh;
  }

  SurfaceRemesh& s = result.surface;
  s.mesh = mesh;
  Mesh& out = s.mesh;
  out.cell_data.clear();  // the elements changed
  const Index first_new = static_cast<Index>(mesh.node_count());
  for (std::size_t n = 0; n < surface.node_count(); ++n) {
    const double* x = surface.point(static_cast<Index>(n));
    out.add_node(x[0], x[1], x[2], 0);
  }
  const auto mesh_node = [&](Index n) { return first_new + n; };
  std::map<int, std::vector<Tri>> face_mesh_triangles;  // mesh-model face -> its triangles, mesh node ids
  {
    const ElementBlock& st = surface.block(ElementType::Triangle);
    for (std::size_t e = 0; e < st.size(); ++e) {
      const Index* v = st.element(e);
      face_mesh_triangles[st.refs[e]].push_back({mesh_node(v[0]), mesh_node(v[1]), mesh_node(v[2])});
    }
  }
  ElementBlock new_edges;  // an edge block (ElementBlock's default type)
  std::map<Index, Ref> edge_of;  // mesh node -> the first mesh-model edge through it
  {
    const ElementBlock& se = surface.block(ElementType::Edge);
    for (std::size_t e = 0; e < se.size(); ++e) {
      const Index seg[2] = {mesh_node(se.element(e)[0]), mesh_node(se.element(e)[1])};
      new_edges.add(seg, se.refs[e]);
      for (Index n : seg) edge_of.emplace(n, se.refs[e]);
    }
  }
  std::map<Index, Ref> corner_of;  // mesh node -> mesh-model vertex
  for (Index c : surface.corners) corner_of.emplace(mesh_node(c), surface.node_refs[static_cast<std::size_t>(c)]);

  // Each part's surface: its faces' triangles, oriented by shell.
  std::vector<std::vector<Tri>> part_surface(region.parts.size());
  for (std::size_t p = 0; p < region.parts.size(); ++p) {
    for (int f : model.boundary({3, region.parts[p].ref})) {
      const std::vector<Tri>& list = face_mesh_triangles.at(f);
      part_surface[p].insert(part_surface[p].end(), list.begin(), list.end());
    }
    std::string why;
    if (!orient_shells(out, part_surface[p], region.parts[p].ref, &why)) return refuse(why);
  }

  // The input's triangle elements against its parts' surfaces: the output's
  // are turned the same way (an interface counts once each way).
  const ElementBlock& tb = mesh.block(ElementType::Triangle);
  std::map<Tri, Tri> element_of;  // sorted nodes -> the element as the input has it
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const Index* v = tb.element(e);
    element_of.emplace(sorted_face({v[0], v[1], v[2]}), Tri{v[0], v[1], v[2]});
  }
  std::int64_t same = 0, turned = 0;
  for (const RegionPart& p : region.parts)
    for (const Tri& f : p.surface) {
      const auto it = element_of.find(sorted_face(f));
      if (it != element_of.end()) ++(same_orientation(f, it->second) ? same : turned);
    }
  const bool elements_turned = turned > same;

  // The new triangle elements: each face's, as the first part bounded by it
  // has them (turned as the input's are).
  std::map<Tri, Tri> oriented;  // sorted -> as the first part has it
  for (const std::vector<Tri>& list : part_surface)
    for (const Tri& t : list) oriented.emplace(sorted_face(t), t);
  s.patch_triangles = static_cast<std::int64_t>(tb.size());
  s.triangles_removed = static_cast<std::int64_t>(tb.size());
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const Index* v = tb.element(e);
    s.bad_before += triangle_metrics(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), false).radius_edge > radius_edge;
  }
  ElementBlock& ot = out.block(ElementType::Triangle);
  ot.clear();
  for (const auto& [f, list] : face_mesh_triangles)
    for (const Tri& t : list) {
      Tri w = oriented.at(sorted_face(t));
      if (elements_turned) std::swap(w[1], w[2]);
      ot.add(w.data(), f);
      s.triangle_source.push_back(kNoIndex);
      ++s.triangles_created;
      s.bad_after += triangle_metrics(out.point(w[0]), out.point(w[1]), out.point(w[2]), false).radius_edge > radius_edge;
    }
  out.block(ElementType::Edge) = std::move(new_edges);
  s.edge_source.assign(out.block(ElementType::Edge).size(), kNoIndex);
  for (const auto& [n, v] : corner_of) {
    out.corners.push_back(n);
    out.node_refs[static_cast<std::size_t>(n)] = v;
  }
  for (DataArray& a : out.point_data) a.values.resize(out.node_count() * static_cast<std::size_t>(a.components), 0.0);
  if (out.msh) {
    out.msh->node_entity_dim.resize(out.node_count(), -1);
    out.msh->node_entity_tag.resize(out.node_count(), 0);
    if (!out.msh->node_param.empty()) out.msh->node_param.resize(2 * out.node_count(), std::nan(""));
  }

  // Sizes at the new nodes: the mean length of their sides.
  s.node_size.assign(out.node_count(), 0);
  {
    std::vector<double> count(out.node_count(), 0);
    for (std::size_t e = 0; e < ot.size(); ++e) {
      const Index* v = ot.element(e);
      for (int k = 0; k < 3; ++k) {
        const Index a = v[k], b = v[(k + 1) % 3];
        const double l = distance(to_vec3(out.point(a)), to_vec3(out.point(b)));
        for (Index n : {a, b}) {
          s.node_size[static_cast<std::size_t>(n)] += l;
          ++count[static_cast<std::size_t>(n)];
        }
      }
    }
    for (std::size_t n = 0; n < count.size(); ++n)
      if (count[n] > 0) s.node_size[n] /= count[n];
  }

  // Lineage: each new node on the old boundary triangle nearest it, on the
  // faces it lies on.
  const std::vector<std::set<Ref>> faces_at = faces_of_nodes(surface);  // by surface node: first_new + n here
  for (Index n = first_new; n < static_cast<Index>(out.node_count()); ++n) {
    lineage::Insertion at;
    at.node = n;
    const auto edge = edge_of.find(n);
    at.kind = edge != edge_of.end() ? lineage::InsertionKind::BoundaryEdge : lineage::InsertionKind::BoundaryFace;
    const std::set<Ref>& refs = faces_at[static_cast<std::size_t>(n - first_new)];
    at.entity = edge != edge_of.end() ? edge->second : (refs.empty() ? 0 : *refs.begin());
    const auto [triangle, weights] = old.nearest(to_vec3(out.point(n)), refs);
    at.triangle = triangle;
    at.triangle_barycentric = weights;
    s.insertions.push_back(at);
  }

  // The parts' surfaces, and how much more each encloses than before.
  for (std::size_t p = 0; p < region.parts.size(); ++p) {
    RegionPart& part = region.parts[p];
    const double* origin = out.point(part_surface[p].front()[0]);
    double before = 0, after = 0;
    for (const Tri& f : part.surface) before += signed_volume(out.point(f[0]), out.point(f[1]), out.point(f[2]), origin);
    for (const Tri& f : part_surface[p]) after += signed_volume(out.point(f[0]), out.point(f[1]), out.point(f[2]), origin);
    part.surface = std::move(part_surface[p]);
    part.volume_change = after - before;
  }
  s.changed = true;
  return result;
}

}  // namespace pam::remesh
