// Closest points on design edges and faces through CGAL AABB trees, one per
// entity, built on first use. CGAL is included here only: it compiles slowly.

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

// Projections run on several threads at once (ProjectionCache below); CGAL
// then guards the lazy builds of its trees.
#ifndef CGAL_HAS_THREADS
#error "pam needs CGAL built with CGAL_HAS_THREADS"
#endif

#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "model/design_model_impl.h"
#include "model/local_projection.h"
#include "model/vec3.h"

namespace pam {

namespace {

// Closest-point queries construct points, so an inexact kernel is right here;
// no orientation decision is taken from them.
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Segment = Kernel::Segment_3;
using Triangle = Kernel::Triangle_3;
using Segments = std::vector<Segment>;
using Triangles = std::vector<Triangle>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, Segments::const_iterator>>>;
using TriangleTree =
    CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>>>;

struct EdgeTree {
  Segments segments;
  SegmentTree tree;
};
struct FaceTree {
  Triangles triangles;
  TriangleTree tree;
  std::vector<std::array<Index, 3>> neighbours;  // for walks; built on the first one
};

Point to_point(const Vec3& p) { return {p[0], p[1], p[2]}; }

// The projection of p that landed at `point` on `piece` of entity `on`.
Projection landed(EntityKey on, const Vec3& point, Index piece, const Vec3& p) {
  Projection r;
  r.on = on;
  r.point = point;
  r.piece = piece;
  r.distance = distance(point, p);
  return r;
}

Projection not_within_bound(Projection r) {
  r.distance = INFINITY;
  r.piece = kNoIndex;
  return r;
}
Vec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

// Trees and walk adjacency per entity, made on first use. Projection is a
// const operation that may run on several threads at once (smoothing's
// coloured sweeps, node_colouring.h), so making an entry holds the mutex;
// CGAL guards its own lazy builds (CGAL_HAS_THREADS), and a made entry is
// only read.
struct ProjectionCache {
  std::mutex mutex;
  std::map<int, std::unique_ptr<EdgeTree>> edges;
  std::map<int, std::unique_ptr<FaceTree>> faces;
};

void ProjectionCacheDeleter::operator()(ProjectionCache* cache) const { delete cache; }
ProjectionCache* make_projection_cache() { return new ProjectionCache; }

namespace {

// Closest point of the primitives in `tree` to p, through CGAL's hinted
// traversal, which prunes every box farther from p than the hint point and
// replaces the hint only by a strictly better primitive:
//  - start piece given (a primitive close to p: where the node was last
//    projected): the hint is p's closest point on it, so the ball searched
//    is as small as it gets and the answer is never worse than that piece;
//  - else a finite bound: the hint is a point at that distance carrying the
//    past-the-end id, a sentinel that comes back when nothing is closer;
//  - else the unbounded query, whose first guess comes from CGAL's kd-tree
//    (built lazily, on the first such query only).
template <class Tree, class Pieces>
std::pair<Point, typename Pieces::const_iterator> closest_in(const Tree& tree, const Pieces& pieces, const Vec3& p,
                                                             double bound, Index start_piece) {
  const Point q = to_point(p);
  if (start_piece != kNoIndex && static_cast<std::size_t>(start_piece) < pieces.size()) {
    const auto it = pieces.cbegin() + start_piece;
    const Point on = Kernel().construct_projected_point_3_object()(*it, q);
    return tree.closest_point_and_primitive(q, {on, it});
  }
  if (std::isfinite(bound)) return tree.closest_point_and_primitive(q, {Point(p[0] + bound, p[1], p[2]), pieces.cend()});
  return tree.closest_point_and_primitive(q);
}

const EdgeTree* edge_tree(const DesignModel::Impl& impl, int edge) {
  std::lock_guard<std::mutex> lock(impl.cache->mutex);
  auto& slot = impl.cache->edges[edge];
  if (!slot) {
    slot = std::make_unique<EdgeTree>();
    const auto& poly = impl.edge_polyline.at(edge);
    for (std::size_t i = 0; i + 1 < poly.size(); ++i)
      slot->segments.emplace_back(to_point(impl.point(poly[i])), to_point(impl.point(poly[i + 1])));
    // CGAL builds the tree on the first query.
    slot->tree.insert(slot->segments.begin(), slot->segments.end());
  }
  return slot.get();
}

// with_neighbours: also the triangle adjacency of the face, for walks.
const FaceTree* face_tree(const DesignModel::Impl& impl, int face, bool with_neighbours) {
  std::lock_guard<std::mutex> lock(impl.cache->mutex);
  auto& slot = impl.cache->faces[face];
  if (!slot) {
    slot = std::make_unique<FaceTree>();
    for (const auto& t : impl.face_triangles.at(face))
      slot->triangles.emplace_back(to_point(impl.point(t[0])), to_point(impl.point(t[1])), to_point(impl.point(t[2])));
    slot->tree.insert(slot->triangles.begin(), slot->triangles.end());
  }
  if (with_neighbours) {
    const auto& triangles = impl.face_triangles.at(face);
    if (slot->neighbours.size() != triangles.size()) slot->neighbours = triangle_neighbours(triangles);
  }
  return slot.get();
}

}  // namespace

Projection project_on_edge(const DesignModel::Impl& impl, int edge, const Vec3& p, double bound, Index start_piece) {
  const EdgeTree* slot = edge_tree(impl, edge);
  const EntityKey on{1, edge};
  if (slot->segments.empty()) return landed(on, impl.point(impl.edge_polyline.at(edge).front()), kNoIndex, p);
  if (start_piece != kNoIndex) {
    const WalkResult w = walk_to_closest_on_polyline(impl.mesh, impl.edge_polyline.at(edge), start_piece, p);
    if (w.found) return landed(on, w.point, w.piece, p);
  }
  const auto [q, it] = closest_in(slot->tree, slot->segments, p, bound, start_piece);
  if (it == slot->segments.cend()) return not_within_bound(landed(on, p, kNoIndex, p));
  return landed(on, to_vec(q), static_cast<Index>(it - slot->segments.cbegin()), p);
}

Projection project_on_face(const DesignModel::Impl& impl, int face, const Vec3& p, double bound, Index start_piece) {
  const FaceTree* slot = face_tree(impl, face, start_piece != kNoIndex);
  const EntityKey on{2, face};
  if (start_piece != kNoIndex) {
    const auto& triangles = impl.face_triangles.at(face);
    const WalkResult w = walk_to_closest_on_triangles(impl.mesh, triangles, slot->neighbours, start_piece, p);
    if (w.found) return landed(on, w.point, w.piece, p);
  }
  const auto [q, it] = closest_in(slot->tree, slot->triangles, p, bound, start_piece);
  if (it == slot->triangles.cend()) return not_within_bound(landed(on, p, kNoIndex, p));
  return landed(on, to_vec(q), static_cast<Index>(it - slot->triangles.cbegin()), p);
}

}  // namespace pam
