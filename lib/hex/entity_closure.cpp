#include "hex/entity_closure.h"

namespace pam::hex {

EntityClosure::EntityClosure(const HexMesh& h) {
  const auto note = [&](Index n, NodeEntity higher) {
    const NodeEntity lower = h.entities[n];
    if (lower.dim < higher.dim) on_.insert({lower, higher});
  };
  for (std::size_t e = 0; e < h.edges.size(); ++e)
    for (Index n : h.edges[e]) note(n, {1, h.edge_refs[e]});
  for (std::size_t e = 0; e < h.quads.size(); ++e)
    for (Index n : h.quads[e]) note(n, {2, h.quad_refs[e]});
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    for (Index n : h.hexes[e]) note(n, {3, h.hex_refs[e]});
}

bool EntityClosure::bounds(NodeEntity lower, NodeEntity higher) const {
  return lower.dim < higher.dim && on_.count({lower, higher}) > 0;
}

}  // namespace pam::hex
