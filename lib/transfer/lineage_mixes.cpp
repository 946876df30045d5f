#include "transfer/lineage_mixes.h"

#include <algorithm>
#include <array>

namespace pam::transfer {

namespace {

// The element type of cell-order element e.
ElementType type_of(const Mesh& m, std::size_t e) {
  for (ElementType t : kAllElementTypes) {
    const std::size_t begin = m.cell_offset(t);
    if (e >= begin && e < begin + m.block(t).size()) return t;
  }
  return ElementType::Edge;
}

}  // namespace

NodeMixes lineage_mixes(const lineage::Lineage& l, MergedNodes merged, LineageMixCounts* counts) {
  LineageMixCounts c;
  // The old nodes merged into each new node, in old-node order.
  std::vector<std::vector<Index>> merged_into;
  if (merged == MergedNodes::Average) merged_into.resize(static_cast<std::size_t>(l.output_nodes()));
  for (const lineage::RemovedNode& r : l.removed_nodes)
    if (r.fate == lineage::NodeFate::Merged) {
      ++c.merged_nodes;
      if (merged == MergedNodes::Average) merged_into[static_cast<std::size_t>(r.into)].push_back(r.node);
    }
  NodeMixes m;
  m.offsets.reserve(static_cast<std::size_t>(l.output_nodes()) + 1);
  m.nodes.reserve(static_cast<std::size_t>(l.output_nodes()) + 3 * l.inserted.size());
  m.weights.reserve(m.nodes.capacity());
  std::size_t next_inserted = 0;
  for (Index n = 0; n < l.output_nodes(); ++n) {
    const bool averaged = merged == MergedNodes::Average && !merged_into[static_cast<std::size_t>(n)].empty();
    const std::size_t begin = m.nodes.size();
    if (l.node_fate[static_cast<std::size_t>(n)] == lineage::NodeFate::Inserted) {
      const lineage::InsertedNode& in = l.inserted[next_inserted++];
      for (std::size_t k = 0; k < in.from.size(); ++k) m.add(in.from[k], in.weights[k]);
      ++c.interpolated;
    } else {
      m.add(l.node_source[static_cast<std::size_t>(n)], 1.0);
      ++c.copied;
    }
    if (averaged) {
      // The node's own mix and each merged node, all of equal weight.
      const std::vector<Index>& extra = merged_into[static_cast<std::size_t>(n)];
      const double share = 1.0 / static_cast<double>(extra.size() + 1);
      for (std::size_t k = begin; k < m.weights.size(); ++k) m.weights[k] *= share;
      for (Index o : extra) m.add(o, share);
      ++c.averaged;
    }
    m.end_node();
  }
  if (counts) *counts = c;
  return m;
}

std::string lineage_misfit(const lineage::Lineage& l, const Mesh& old_mesh, const Mesh& new_mesh) {
  if (std::string why = lineage::mismatch(l, old_mesh, new_mesh); !why.empty()) return why;
  if (std::string why = lineage::inconsistency(l); !why.empty()) return why;
  for (std::size_t e = 0; e < l.element_source.size(); ++e) {
    const Index s = l.element_source[e];
    if (s == kNoIndex) continue;
    const ElementType kept = type_of(old_mesh, static_cast<std::size_t>(s)), is = type_of(new_mesh, e);
    if (kept != is)
      return std::string("element ") + std::to_string(e) + " (a " + element_type_name(is) + ") is kept from input element " +
             std::to_string(s) + ", a " + element_type_name(kept);
    // A kept element has its old nodes (in any order): the sources of its
    // nodes are the old element's nodes.
    const ElementBlock& ob = old_mesh.block(kept);
    const ElementBlock& nb = new_mesh.block(is);
    const Index* on = ob.element(static_cast<std::size_t>(s) - old_mesh.cell_offset(kept));
    const Index* nn = nb.element(e - new_mesh.cell_offset(is));
    std::array<Index, 8> a{}, b{};
    const int k = nb.stride();
    for (int i = 0; i < k; ++i) {
      a[static_cast<std::size_t>(i)] = on[i];
      b[static_cast<std::size_t>(i)] = l.node_source[static_cast<std::size_t>(nn[i])];
    }
    std::sort(a.begin(), a.begin() + k);
    std::sort(b.begin(), b.begin() + k);
    if (!std::equal(a.begin(), a.begin() + k, b.begin()))
      return std::string("element ") + std::to_string(e) + " is kept from input element " + std::to_string(s) +
             " but its nodes do not come from that element's nodes";
  }
  return {};
}

}  // namespace pam::transfer
