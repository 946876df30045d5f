#include "coarsen/collapse_rules.h"

#include <algorithm>

#include "simplex/complex_classification.h"

namespace pam::coarsen {

using simplex::ConstrainedEdge;
using simplex::SurfaceTriangle;
using simplex::TetComplex;
using simplex::TriComplex;
using simplex::TriSegment;

namespace {

void promote_corners(const Mesh& mesh, std::vector<EntityKey>& entity) {
  auto promote = [&](const std::vector<Index>& nodes) {
    for (Index n : nodes)
      if (n >= 0 && static_cast<std::size_t>(n) < entity.size() && entity[static_cast<std::size_t>(n)].dim >= 0)
        entity[static_cast<std::size_t>(n)] = {0, mesh.node_refs.empty() ? 0 : mesh.node_refs[static_cast<std::size_t>(n)]};
  };
  promote(mesh.corners);
  promote(mesh.required_vertices);
}

// The CSR of (node, ref) pairs, each pair once, refs ascending per node.
void fill_touches(std::vector<std::pair<Index, Ref>> pairs, std::size_t nodes, NodeClasses& out) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  out.touch_offsets.assign(nodes + 1, 0);
  for (const auto& [n, r] : pairs) ++out.touch_offsets[static_cast<std::size_t>(n) + 1];
  for (std::size_t i = 0; i < nodes; ++i) out.touch_offsets[i + 1] += out.touch_offsets[i];
  out.touches.resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) out.touches[i] = pairs[i].second;
}

}  // namespace

NodeClasses node_classes(const TetComplex& c, const Mesh& mesh) {
  NodeClasses out;
  out.entity = simplex::classify_complex_nodes(c);
  promote_corners(mesh, out.entity);
  std::vector<std::pair<Index, Ref>> pairs;
  for (const SurfaceTriangle& t : c.triangles)
    if (t.alive && t.ref != 0)
      for (Index v : t.nodes) pairs.push_back({v, t.ref});
  fill_touches(std::move(pairs), static_cast<std::size_t>(c.node_count()), out);
  return out;
}

NodeClasses node_classes(const TriComplex& c, const Mesh& mesh) {
  NodeClasses out;
  out.entity = simplex::classify_complex_nodes(c);
  promote_corners(mesh, out.entity);
  std::vector<std::pair<Index, Ref>> pairs;
  for (const TriSegment& s : c.segments())
    if (s.alive && s.ref != 0)
      for (Index v : s.nodes) pairs.push_back({v, s.ref});
  fill_touches(std::move(pairs), static_cast<std::size_t>(c.node_count()), out);
  return out;
}

EntityKey edge_entity(const TetComplex& c, Index a, Index b, std::span<const Index> tets_at_edge) {
  const auto it = c.edge_index.find(simplex::edge_key(a, b));
  if (it != c.edge_index.end()) return {1, c.edges[it->second].ref};
  bool on_triangle = false, mixed = false;
  Ref face = 0;
  for (Index t : tets_at_edge) {
    const int ia = c.slot_of(t, a), ib = c.slot_of(t, b);
    for (int k = 0; k < 4; ++k) {
      if (k == ia || k == ib) continue;
      const Index tri = c.face_triangle(t, k);
      if (tri == kNoIndex) continue;
      const Ref r = c.triangles[tri].ref;
      if (on_triangle && r != face) mixed = true;
      face = r;
      on_triangle = true;
    }
  }
  if (on_triangle) return mixed ? EntityKey{-1, 0} : EntityKey{2, face};
  if (tets_at_edge.empty()) return {-1, 0};
  const Ref volume = c.tet_refs[tets_at_edge.front()];
  for (Index t : tets_at_edge)
    if (c.tet_refs[t] != volume) return {-1, 0};
  return {3, volume};
}

EntityKey edge_entity(const TriComplex& c, Index a, Index b) {
  const Index s = c.segment(a, b);
  if (s != kNoIndex) return {1, c.segments()[s].ref};
  const std::vector<Index> on = c.triangles_on(a, b);
  if (on.empty()) return {-1, 0};
  const Ref face = c.tri(on.front()).ref;
  for (Index t : on)
    if (c.tri(t).ref != face) return {-1, 0};
  return {2, face};
}

Rejection check_collapse_class(EntityKey removed, EntityKey kept, EntityKey edge) {
  if (removed.dim < 0) return Rejection::Unclassified;
  // (a)
  if (removed.dim == 0) return Rejection::Vertex;
  // (e)
  if (kept.dim == removed.dim && kept.id != removed.id) return Rejection::DifferentEntities;
  // (b)
  if (removed.dim == 1 && !(edge.dim == 1 && edge.id == removed.id)) return Rejection::OffEdge;
  // (c)
  if (removed.dim == 2 && !(edge.dim == 2 && edge.id == removed.id)) return Rejection::OffFace;
  // (d): an interior node goes anywhere its edges reach.
  return Rejection::None;
}

bool exposes_boundary_entity(const NodeClasses& classes, std::span<const Index> element_nodes) {
  if (element_nodes.empty()) return false;
  for (Ref r : classes.touched_by(element_nodes.front())) {
    bool all = true;
    for (std::size_t i = 1; i < element_nodes.size() && all; ++i) {
      const std::span<const Ref> t = classes.touched_by(element_nodes[i]);
      all = std::binary_search(t.begin(), t.end(), r);
    }
    if (all) return true;
  }
  return false;
}

}  // namespace pam::coarsen
