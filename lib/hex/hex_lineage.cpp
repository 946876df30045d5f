#include "hex/hex_lineage.h"

#include <cstring>

#include "hex/node_placement.h"

namespace pam::hex {

lineage::Lineage sheet_lineage(const Mesh& input, const HexMesh& h, const std::vector<Index>& old_to_new,
                               const MeshModel* model) {
  lineage::Lineage l;
  l.stages = {"hexsheet"};
  l.input_nodes = h.input_nodes;
  l.input_elements = h.input_elements;
  for (std::size_t n = 0; n < h.node_count(); ++n) {
    if (!h.alive[n]) continue;
    if (static_cast<Index>(n) < h.input_nodes) {
      const double* p = input.point(static_cast<Index>(n));
      const bool same = std::memcmp(p, h.points[n].data(), 3 * sizeof(double)) == 0;
      l.add_node(same ? lineage::NodeFate::Kept : lineage::NodeFate::Moved, static_cast<Index>(n));
      continue;
    }
    lineage::InsertedNode i;
    i.node = old_to_new[n];
    i.element = h.origins[n].element;
    i.from = h.origins[n].nodes;
    i.weights = h.origins[n].weights;
    const NodeEntity e = h.entities[n];
    i.kind = e.dim == 1   ? lineage::InsertionKind::BoundaryEdge
             : e.dim == 2 ? lineage::InsertionKind::BoundaryFace
                          : lineage::InsertionKind::Interior;
    i.entity = e.id;
    i.projected = placed_on_geometry(model, e);
    l.add_inserted(std::move(i));
  }
  for (Index n = 0; n < h.input_nodes; ++n)
    if (!h.alive[n]) {
      // Merged by a removal, or deleted with a re-swept part's inner layers.
      if (h.merged_into[n] == kNoIndex) l.removed_nodes.push_back({n, lineage::NodeFate::Deleted, kNoIndex});
      else l.removed_nodes.push_back({n, lineage::NodeFate::Merged, old_to_new[h.representative(n)]});
    }
  if (h.edges_written)
    for (Index s : h.edge_source) l.element_source.push_back(s);
  for (Index s : h.quad_source) l.element_source.push_back(s);
  for (Index s : h.hex_source) l.element_source.push_back(s);
  return l;
}

}  // namespace pam::hex
