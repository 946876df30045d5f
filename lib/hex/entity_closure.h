#pragma once
// Which model entity lies on which one's boundary, as the mesh shows it: a
// vertex on a model edge when an edge element of that edge has the vertex's
// node, an edge or vertex on a face when a boundary quad of the face has
// one of its nodes, anything on a volume when a hex of the volume does.
// Sheet removal merges two nodes on different entities only when one lies
// on the other's boundary (GMDS's and PUMI's rule), and this is that test.

#include <set>
#include <utility>

#include "hex/hex_mesh.h"

namespace pam::hex {

class EntityClosure {
 public:
  explicit EntityClosure(const HexMesh& h);
  // True when `lower` lies on the boundary of `higher` (lower dimension).
  bool bounds(NodeEntity lower, NodeEntity higher) const;

 private:
  std::set<std::pair<NodeEntity, NodeEntity>> on_;
};

}  // namespace pam::hex
