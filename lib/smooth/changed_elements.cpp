#include "smooth/changed_elements.h"

#include <algorithm>
#include <array>
#include <memory>

#include "quality/figure_reuse.h"

namespace pam::smooth {
namespace {

using NodeTuple = std::array<Index, 8>;  // sorted node ids, the first `count` used

// Insertion sort: elements have at most eight nodes.
NodeTuple sorted_tuple(const Index* nodes, int count) {
  NodeTuple t;
  for (int i = 0; i < count; ++i) {
    int j = i;
    for (; j > 0 && t[j - 1] > nodes[i]; --j) t[j] = t[j - 1];
    t[j] = nodes[i];
  }
  return t;
}

// The elements of one block of the reference as sorted node tuples, filed
// under their lowest node by a counting sort: an element of the mesh is
// looked up in the few tuples of its own lowest node, with no sort of the
// whole block and no hashing.
class TuplesByLowestNode {
 public:
  TuplesByLowestNode(const ElementBlock& block, std::size_t node_count)
      : stride_(block.stride()), offsets_(node_count + 1, 0) {
    // An element with a node outside [0, node_count) is filed nowhere: no
    // element of the mesh whose nodes all stand where they stood in the
    // reference can have that node.
    auto lowest = [&](const Index* v) {
      const auto [lo, hi] = std::minmax_element(v, v + stride_);
      return *lo >= 0 && static_cast<std::size_t>(*hi) < node_count ? *lo : kNoIndex;
    };
    for (std::size_t e = 0; e < block.size(); ++e) {
      const Index low = lowest(block.element(e));
      if (low != kNoIndex) ++offsets_[static_cast<std::size_t>(low) + 1];
    }
    for (std::size_t n = 0; n < node_count; ++n) offsets_[n + 1] += offsets_[n];
    // Default-initialised: the fill below writes every slot.
    tuples_.reset(new Index[offsets_.back() * static_cast<std::size_t>(stride_)]);
    std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t e = 0; e < block.size(); ++e) {
      const Index* v = block.element(e);
      const Index low = lowest(v);
      if (low == kNoIndex) continue;
      const NodeTuple t = sorted_tuple(v, stride_);
      std::copy_n(t.begin(), stride_, tuples_.get() + fill[static_cast<std::size_t>(low)]++ * stride_);
    }
  }

  // Starts fetching the tuples of node `low`, a lookup soon to come
  // (kNoIndex: none).
  void prefetch(Index low) const {
    if (low == kNoIndex) return;
    __builtin_prefetch(tuples_.get() + offsets_[static_cast<std::size_t>(low)] * stride_);
  }

  // `t` is sorted and its nodes are in [0, node_count).
  bool contains(const NodeTuple& t) const {
    const std::size_t low = static_cast<std::size_t>(t[0]);
    for (std::size_t i = offsets_[low]; i < offsets_[low + 1]; ++i) {
      const Index* u = tuples_.get() + i * stride_;
      int k = 1;  // u[0] == t[0]: both are in the bucket of that node
      while (k < stride_ && u[k] == t[k]) ++k;
      if (k == stride_) return true;
    }
    return false;
  }

 private:
  int stride_;
  std::vector<std::size_t> offsets_;
  std::unique_ptr<Index[]> tuples_;
};

}  // namespace

std::vector<std::uint8_t> changed_cells(const Mesh& mesh, const Mesh& reference) {
  const std::vector<std::uint8_t> node_kept = nodes_in_place(mesh, reference);
  const std::size_t shared = std::min(mesh.node_count(), reference.node_count());

  std::vector<std::uint8_t> changed(mesh.element_count(), 0);
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& block = mesh.block(t);
    if (block.empty()) continue;
    const ElementBlock& old_block = reference.block(t);
    const int stride = block.stride();
    const std::size_t offset = mesh.cell_offset(t);
    if (old_block.empty()) {
      std::fill_n(changed.begin() + offset, block.size(), 1);
      continue;
    }
    // The block as it was, element for element (a repair that kept the
    // connectivity: reassign's copy, a smoothing): each element is its own
    // old element, so it changed exactly when one of its nodes did. No
    // tuples to file or look up.
    if (block.nodes == old_block.nodes) {
      for (std::size_t e = 0; e < block.size(); ++e) {
        const Index* nodes = block.element(e);
        bool kept = true;
        for (int k = 0; k < stride && kept; ++k) kept = node_kept[static_cast<std::size_t>(nodes[k])] != 0;
        changed[offset + e] = kept ? 0 : 1;
      }
      continue;
    }
    // Kept nodes are below `shared`, so every tuple looked up is in range.
    const TuplesByLowestNode old_tuples(old_block, shared);
    // Lookups land in random buckets: each is prefetched a few elements
    // ahead (only where all its nodes are kept, the only lookups made).
    constexpr std::size_t kAhead = 8;
    auto lookup_node = [&](std::size_t e) {
      const Index* nodes = block.element(e);
      Index low = nodes[0];
      for (int k = 0; k < stride; ++k) {
        if (!node_kept[static_cast<std::size_t>(nodes[k])]) return kNoIndex;
        low = std::min(low, nodes[k]);
      }
      return low;
    };
    for (std::size_t e = 0; e < block.size(); ++e) {
      if (e + kAhead < block.size()) old_tuples.prefetch(lookup_node(e + kAhead));
      const Index* nodes = block.element(e);
      bool kept = true;
      for (int k = 0; k < stride && kept; ++k) kept = node_kept[static_cast<std::size_t>(nodes[k])] != 0;
      kept = kept && old_tuples.contains(sorted_tuple(nodes, stride));
      changed[offset + e] = kept ? 0 : 1;
    }
  }
  return changed;
}

}  // namespace pam::smooth
