#pragma once
// Private state of DesignModel, shared by its .cpp files (construction,
// sizes, projection). Not part of the public API.

#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "core/mapped_array.h"
#include "model/design_model.h"
#include "model/geometry_view.h"

namespace pam {

// Closest-point trees per entity (entity_projection.cpp).
struct ProjectionCache;
struct ProjectionCacheDeleter {
  void operator()(ProjectionCache* cache) const;
};

struct DesignModel::Impl {
  // What the arrays read in place from a compiled model borrow (its mapped
  // file), or null. Declared first, so released last.
  std::shared_ptr<const void> backing;
  std::string source;
  // The geometry mesh's arrays, which the model's queries read: views into
  // `mesh` (from_mesh), or into the compiled file (backing).
  GeometryView geometry;
  // The geometry mesh itself: from_mesh's, or, for a compiled model, made
  // from `geometry` the first time mesh() is asked for.
  mutable Mesh mesh;
  mutable std::once_flag mesh_made;
  int top_dim = 0;
  std::array<std::vector<int>, 4> ids;
  std::map<EntityKey, std::vector<int>> boundary;
  std::map<EntityKey, std::vector<int>> cobounding;

  std::map<int, Index> vertex_node;                          // vertex id -> node
  std::map<int, std::vector<Index>> edge_polyline;           // edge id -> ordered nodes
  std::map<int, std::vector<double>> edge_arc;               // cumulative length per polyline node
  std::map<int, std::array<int, 2>> edge_vertices;           // {start, end}
  std::map<int, MappedArray<std::array<Index, 3>>> face_triangles;
  // Per volume, per bounding face (in boundary order): +1 when the face's
  // triangles point out of the volume, -1 when they point in.
  std::map<int, std::vector<int>> volume_face_sign;
  BoundingBox bbox;

  std::unique_ptr<ProjectionCache, ProjectionCacheDeleter> cache;

  Vec3 point(Index n) const {
    const double* p = geometry.point(n);
    return {p[0], p[1], p[2]};
  }
  [[noreturn]] void unknown(EntityKey e) const;
  void require(EntityKey e) const;
};

// Closest point on one design edge / face (entity_projection.cpp). With a
// finite bound only points within it are sought: when there is none the
// result has distance INFINITY and piece kNoIndex. start_piece, a segment
// or triangle of the entity known to be close to p, starts a walk
// (local_projection.h) and, when the walk gives up, seeds the tree search
// (the bound is then moot: the answer is never farther than that piece).
Projection project_on_edge(const DesignModel::Impl& impl, int edge, const Vec3& p, double bound = INFINITY,
                           Index start_piece = kNoIndex);
Projection project_on_face(const DesignModel::Impl& impl, int face, const Vec3& p, double bound = INFINITY,
                           Index start_piece = kNoIndex);
// A slot for every edge and face of `impl` (entity_projection.cpp).
ProjectionCache* make_projection_cache(const DesignModel::Impl& impl);

}  // namespace pam
