#include "smooth/changed_elements.h"

#include <algorithm>
#include <array>

namespace pam::smooth {
namespace {

using NodeTuple = std::array<Index, 8>;  // sorted node ids, unused slots kNoIndex

NodeTuple sorted_tuple(const Index* nodes, int count) {
  NodeTuple t;
  t.fill(kNoIndex);
  std::copy(nodes, nodes + count, t.begin());
  std::sort(t.begin(), t.begin() + count);
  return t;
}

}  // namespace

std::vector<std::uint8_t> changed_cells(const Mesh& mesh, const Mesh& reference) {
  std::vector<std::uint8_t> node_kept(mesh.node_count(), 0);
  const std::size_t shared = std::min(mesh.node_count(), reference.node_count());
  for (std::size_t n = 0; n < shared; ++n) {
    const double* p = mesh.point(static_cast<Index>(n));
    const double* q = reference.point(static_cast<Index>(n));
    node_kept[n] = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  }

  std::vector<std::uint8_t> changed(mesh.element_count(), 0);
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& block = mesh.block(t);
    if (block.empty()) continue;
    const ElementBlock& old_block = reference.block(t);
    const int stride = block.stride();
    std::vector<NodeTuple> old_tuples(old_block.size());
    for (std::size_t e = 0; e < old_block.size(); ++e) old_tuples[e] = sorted_tuple(old_block.element(e), stride);
    std::sort(old_tuples.begin(), old_tuples.end());
    const std::size_t offset = mesh.cell_offset(t);
    for (std::size_t e = 0; e < block.size(); ++e) {
      const Index* nodes = block.element(e);
      bool kept = true;
      for (int k = 0; k < stride && kept; ++k) kept = node_kept[static_cast<std::size_t>(nodes[k])] != 0;
      kept = kept && std::binary_search(old_tuples.begin(), old_tuples.end(), sorted_tuple(nodes, stride));
      changed[offset + e] = kept ? 0 : 1;
    }
  }
  return changed;
}

}  // namespace pam::smooth
