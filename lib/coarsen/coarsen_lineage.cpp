#include "coarsen/coarsen_lineage.h"

#include <cstring>

#include "core/error.h"

namespace pam::coarsen {

lineage::Lineage coarsen_lineage(const Mesh& input, const CoarsenResult& r) {
  using lineage::NodeFate;
  const Mesh& output = r.mesh;
  if (r.old_to_new.size() != input.node_count() || r.merged_into.size() != input.node_count())
    throw_internal("coarsen lineage: a node map that does not fit the input");
  lineage::Lineage l;
  l.stages = {"coarsen"};
  l.input_nodes = static_cast<Index>(input.node_count());
  l.input_elements = static_cast<Index>(input.element_count());
  std::vector<Index> source(output.node_count(), kNoIndex);
  for (std::size_t n = 0; n < r.old_to_new.size(); ++n) {
    const Index o = r.old_to_new[n];
    if (o == kNoIndex) {
      const Index into = r.merged_into[n];
      if (into == kNoIndex || r.old_to_new[static_cast<std::size_t>(into)] == kNoIndex)
        throw_internal("coarsen lineage: node " + std::to_string(n) + " was removed into no survivor");
      l.removed_nodes.push_back({static_cast<Index>(n), NodeFate::Merged, r.old_to_new[static_cast<std::size_t>(into)]});
    } else {
      source[static_cast<std::size_t>(o)] = static_cast<Index>(n);
    }
  }
  for (std::size_t o = 0; o < source.size(); ++o) {
    const Index s = source[o];
    if (s == kNoIndex) throw_internal("coarsen lineage: output node " + std::to_string(o) + " comes from no input node");
    const bool same = std::memcmp(input.point(s), output.point(static_cast<Index>(o)), 3 * sizeof(double)) == 0;
    l.add_node(same ? NodeFate::Kept : NodeFate::Moved, s);
  }
  l.element_source = r.element_source;
  return l;
}

}  // namespace pam::coarsen
