#pragma once
// NodeConstraints over a mesh model: each node moves on the mesh-model entity
// it is classified on (ARCHITECTURE §2.2) and is projected onto that
// entity's design geometry. Vertices are fixed; nodes of an edge slide along
// it; nodes of a face slide on it; nodes of a volume, of a split face or
// edge (no design geometry, §2.4), and of the face of a planar 2D mesh (the
// plane itself) are free.

#include <vector>

#include "smooth/node_constraints.h"
#include "vt/mesh_model.h"

namespace pam::smooth {

class ModelConstraints : public NodeConstraints {
 public:
  // model must outlive this object. node_entities: #nodes mesh-model
  // entities, one per node; a node with dim < 0 (on no entity) is fixed.
  // planar: the mesh is a planar 2D mesh (its faces' nodes are free).
  // Throws BadInput naming the first node classified on an entity the model
  // does not have.
  // start: the mesh being smoothed, whose node positions (on their entities)
  // bound the first projection of each node; without it the first one
  // searches the whole entity.
  ModelConstraints(const MeshModel& model, std::vector<EntityKey> node_entities, bool planar,
                   const Mesh* start = nullptr);

  NodeMotion motion(Index node) const override { return motions_[static_cast<std::size_t>(node)]; }
  Vec3 project(Index node, const Vec3& p) const override;
  Vec3 direction(Index node, const Vec3& p) const override;
  // Finds the foot at its start position of every movable node that slides
  // on a curve or surface and has none yet: one bounded tree search each,
  // in node order on `threads` threads, where the sweeps would make them
  // one at a time in colour order, a cache miss per tree level on a large
  // model. Only the movable ones: after refine, smoothing moves only the
  // nodes around refine's changes (docs/smooth.md).
  void prepare(const std::vector<std::uint8_t>& movable, int threads) const override;

  const EntityKey& entity(Index node) const { return entities_[static_cast<std::size_t>(node)]; }

 private:
  const MeshModel* model_;
  std::vector<EntityKey> entities_;
  std::vector<NodeMotion> motions_;
  // Per node, the last point it was projected to: a point on its entity
  // near the next query (smoothing moves a node by small steps), which
  // bounds that query's search (DesignModel::project with `near`).
  mutable std::vector<Projection> feet_;
  mutable std::vector<std::uint8_t> has_foot_;

  Projection project_node(Index node, const Vec3& p) const;
  // The unit tangent, at a curve node's foot, of the smooth curve through
  // its edge's polyline (cubic Hermite segments through the vertices, the
  // tangent at each the mean of its two chords' directions): what
  // direction() gives a curve node, so one at a polyline vertex is not
  // steered along one of its chords only (docs/smooth.md).
  Vec3 curve_tangent(const Projection& foot) const;
};

}  // namespace pam::smooth
