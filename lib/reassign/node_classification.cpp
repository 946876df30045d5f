#include "reassign/node_classification.h"

namespace pam {

namespace {

void claim(EntityKey& slot, EntityKey candidate) {
  if (slot.dim < 0 || candidate.dim < slot.dim || (candidate.dim == slot.dim && candidate.id < slot.id))
    slot = candidate;
}

}  // namespace

std::vector<EntityKey> node_entities(const Mesh& mesh) {
  std::vector<EntityKey> entities(mesh.node_count(), EntityKey{-1, 0});
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& block = mesh.block(t);
    const int dim = element_dimension(t);
    for (std::size_t e = 0; e < block.size(); ++e) {
      const Index* nodes = block.element(e);
      for (int k = 0; k < block.stride(); ++k) claim(entities[static_cast<std::size_t>(nodes[k])], {dim, block.refs[e]});
    }
  }
  for (Index n : mesh.corners) claim(entities[static_cast<std::size_t>(n)], {0, mesh.node_refs[static_cast<std::size_t>(n)]});
  return entities;
}

}  // namespace pam
