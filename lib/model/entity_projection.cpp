// Closest points on design edges and faces through one bounding-box tree
// per entity (closest_point_tree.h), built on first use.

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/parallel_chunks.h"
#include "geom/vec3.h"
#include "model/closest_point_tree.h"
#include "model/design_model_impl.h"
#include "model/local_projection.h"
#include "model/projection_cache.h"

namespace pam {

namespace {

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

PieceBox box_of(std::initializer_list<Vec3> corners) {
  PieceBox b{*corners.begin(), *corners.begin()};
  for (const Vec3& c : corners)
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], c[k]);
      b.hi[k] = std::max(b.hi[k], c[k]);
    }
  return b;
}

double squared_distance(const Vec3& a, const Vec3& b) { return dot(a - b, a - b); }

}  // namespace

void ProjectionCacheDeleter::operator()(ProjectionCache* cache) const { delete cache; }

ProjectionCache* make_projection_cache(const DesignModel::Impl& impl) {
  auto cache = std::make_unique<ProjectionCache>();
  for (const auto& [edge, poly] : impl.edge_polyline) cache->edges[edge] = std::make_unique<EdgeTree>();
  for (const auto& [face, triangles] : impl.face_triangles) cache->faces[face] = std::make_unique<FaceTree>();
  return cache.release();
}

namespace {

const EdgeTree* edge_tree(const DesignModel::Impl& impl, int edge) {
  const auto it = impl.cache->edges.find(edge);
  if (it == impl.cache->edges.end()) impl.unknown({1, edge});
  EdgeTree& slot = *it->second;
  std::call_once(slot.built, [&] {
    const auto& poly = impl.edge_polyline.at(edge);
    std::vector<PieceBox> boxes;
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) boxes.push_back(box_of({impl.point(poly[i]), impl.point(poly[i + 1])}));
    slot.tree = ClosestPointTree(boxes);
  });
  return &slot;
}

// with_neighbours: also the triangle adjacency of the face, for walks.
const FaceTree* face_tree(const DesignModel::Impl& impl, int face, bool with_neighbours) {
  const auto it = impl.cache->faces.find(face);
  if (it == impl.cache->faces.end()) impl.unknown({2, face});
  FaceTree& slot = *it->second;
  const auto& triangles = impl.face_triangles.at(face);
  std::call_once(slot.built, [&] {
    std::vector<PieceBox> boxes;
    boxes.reserve(triangles.size());
    for (const auto& t : triangles) boxes.push_back(box_of({impl.point(t[0]), impl.point(t[1]), impl.point(t[2])}));
    slot.tree = ClosestPointTree(boxes);
  });
  if (with_neighbours) std::call_once(slot.walkable, [&] { slot.neighbours = triangle_neighbours(triangles); });
  return &slot;
}

}  // namespace

const EdgeTree& built_edge_tree(const DesignModel::Impl& impl, int edge) { return *edge_tree(impl, edge); }
const FaceTree& built_face_tree(const DesignModel::Impl& impl, int face) { return *face_tree(impl, face, true); }

namespace {

// The search's starting ball (ClosestPointTree::closest): the start piece's
// distance when one is given (the answer is never worse than that piece),
// else the bound (INFINITY: unbounded).
template <class Closest>
std::pair<Index, Vec3> search(const ClosestPointTree& tree, const Vec3& p, double bound, Index start_piece,
                              std::size_t pieces, Closest&& closest) {
  Index best = kNoIndex;
  double best_d2 = std::isfinite(bound) ? bound * bound : INFINITY;
  if (start_piece != kNoIndex && static_cast<std::size_t>(start_piece) < pieces) {
    best = start_piece;
    best_d2 = squared_distance(p, closest(start_piece));
  }
  const Index found = tree.closest(p, &best_d2, [&](Index piece) { return squared_distance(p, closest(piece)); });
  if (found != kNoIndex) best = found;
  if (best == kNoIndex) return {kNoIndex, p};
  return {best, closest(best)};
}

}  // namespace

Projection project_on_edge(const DesignModel::Impl& impl, int edge, const Vec3& p, double bound, Index start_piece) {
  const EdgeTree* slot = edge_tree(impl, edge);
  const EntityKey on{1, edge};
  const auto& poly = impl.edge_polyline.at(edge);
  if (slot->tree.empty()) return landed(on, impl.point(poly.front()), kNoIndex, p);
  if (start_piece != kNoIndex) {
    const WalkResult w = walk_to_closest_on_polyline(impl.geometry.coords, poly, start_piece, p);
    if (w.found) return landed(on, w.point, w.piece, p);
  }
  const auto closest = [&](Index s) {
    int end;
    return closest_on_segment(p, impl.point(poly[static_cast<std::size_t>(s)]),
                              impl.point(poly[static_cast<std::size_t>(s) + 1]), &end);
  };
  const auto [piece, q] = search(slot->tree, p, bound, start_piece, poly.size() - 1, closest);
  if (piece == kNoIndex) return not_within_bound(landed(on, p, kNoIndex, p));
  return landed(on, q, piece, p);
}

Projection project_on_face(const DesignModel::Impl& impl, int face, const Vec3& p, double bound, Index start_piece) {
  const FaceTree* slot = face_tree(impl, face, start_piece != kNoIndex);
  const EntityKey on{2, face};
  const auto& triangles = impl.face_triangles.at(face);
  if (start_piece != kNoIndex) {
    const WalkResult w = walk_to_closest_on_triangles(impl.geometry.coords, triangles, slot->neighbours, start_piece, p);
    if (w.found) return landed(on, w.point, w.piece, p);
  }
  const auto closest = [&](Index t) {
    const auto& n = triangles[static_cast<std::size_t>(t)];
    TriangleRegion region;
    return closest_on_triangle(p, impl.point(n[0]), impl.point(n[1]), impl.point(n[2]), &region);
  };
  const auto [piece, q] = search(slot->tree, p, bound, start_piece, triangles.size(), closest);
  if (piece == kNoIndex) return not_within_bound(landed(on, p, kNoIndex, p));
  return landed(on, q, piece, p);
}

}  // namespace pam

namespace pam {

void DesignModel::prepare_projections(int threads) const {
  // One entity per task, largest first, so the big faces start at once and
  // the small ones fill in around them; trees do not depend on who builds.
  struct Task {
    std::size_t pieces;
    int dim, id;
  };
  std::vector<Task> tasks;
  for (const auto& [edge, poly] : impl_->edge_polyline) tasks.push_back({poly.size(), 1, edge});
  for (const auto& [face, triangles] : impl_->face_triangles) tasks.push_back({triangles.size(), 2, face});
  std::stable_sort(tasks.begin(), tasks.end(), [](const Task& a, const Task& b) { return a.pieces > b.pieces; });
  std::atomic<std::size_t> next{0};
  parallel_chunks(static_cast<std::size_t>(std::max(threads, 1)), threads, 1, [&](std::size_t, std::size_t, int) {
    for (std::size_t t = next++; t < tasks.size(); t = next++) {
      if (tasks[t].dim == 1)
        built_edge_tree(*impl_, tasks[t].id);
      else
        built_face_tree(*impl_, tasks[t].id);
    }
  });
}

}  // namespace pam
