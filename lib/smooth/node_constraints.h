#pragma once
// How each node may move while the mesh is smoothed. The smoothing kernels
// know nothing about models: a caller (the smooth tool with a DesignModel,
// or a test with a plane or a sphere) answers, per node, whether it is fixed,
// slides on a curve or a surface, or is free, and where the closest point of
// its entity is. Nodes on a virtual split face, which has no design
// geometry, are reported Free so that they move like interior nodes.

#include <cstdint>
#include <vector>

#include "geom/vec3.h"
#include "mesh/mesh.h"

namespace pam::smooth {

enum class NodeMotion : std::int8_t {
  Fixed,    // a model vertex (or a node the caller pins): never moves
  Curve,    // on a model edge: moves along it
  Surface,  // on a model face: moves on it
  Free,     // interior (or on a face without geometry): moves in space
};

const char* node_motion_name(NodeMotion m);

class NodeConstraints {
 public:
  virtual ~NodeConstraints() = default;

  virtual NodeMotion motion(Index node) const = 0;

  // The point of node's entity closest to p. Called for Curve and Surface
  // nodes only; p is near the entity (within a few element sizes).
  virtual Vec3 project(Index node, const Vec3& p) const = 0;

  // At p (on node's entity): the unit normal of the surface for a Surface
  // node, the unit tangent of the curve for a Curve node. The sign of the
  // normal does not matter; the kernels orient it against the mesh.
  virtual Vec3 direction(Index node, const Vec3& p) const = 0;

  // Called once before the sweeps with the nodes that may move (#nodes
  // flags): set-up each of them needs, done for all at once on up to
  // `threads` threads, with a result that does not depend on the count.
  virtual void prepare(const std::vector<std::uint8_t>& movable, int threads) const {}
};

// Every node Free: for meshes whose boundary the caller does not constrain
// (a test, or an interior-only region). Fixed nodes are listed.
class FreeExceptListed : public NodeConstraints {
 public:
  // fixed_nodes: #nodes flags, nonzero for a node that must not move.
  explicit FreeExceptListed(std::vector<std::uint8_t> fixed_nodes) : fixed_(std::move(fixed_nodes)) {}
  NodeMotion motion(Index node) const override;
  Vec3 project(Index node, const Vec3& p) const override { return p; }
  Vec3 direction(Index node, const Vec3& p) const override { return {0, 0, 1}; }

 private:
  std::vector<std::uint8_t> fixed_;
};

}  // namespace pam::smooth
