#include "model/closest_point_tree.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace pam {

namespace {

// Pieces per leaf: a closest-point test on a triangle costs about as much as
// two box tests, so small leaves; 4 halves the nodes of single-piece leaves
// for no slower queries.
constexpr std::int32_t kLeafSize = 4;

struct Builder {
  const std::vector<PieceBox>& boxes;
  std::vector<std::array<double, 3>> centre;
  std::vector<Index>& order;

  // Splits order[begin, end) at the median of the box centres along the
  // axis where they spread most; returns the split point.
  std::size_t split(std::size_t begin, std::size_t end) {
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::numeric_limits<double>::infinity();
      hi[k] = -lo[k];
    }
    for (std::size_t i = begin; i < end; ++i) {
      const auto& c = centre[static_cast<std::size_t>(order[i])];
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], c[k]);
        hi[k] = std::max(hi[k], c[k]);
      }
    }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    const std::size_t mid = begin + (end - begin) / 2;
    // Ties by index: the same tree for the same input, whatever the sort does.
    std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(mid),
                     order.begin() + static_cast<std::ptrdiff_t>(end), [&](Index a, Index b) {
                       const double ca = centre[static_cast<std::size_t>(a)][axis];
                       const double cb = centre[static_cast<std::size_t>(b)][axis];
                       return ca < cb || (ca == cb && a < b);
                     });
    return mid;
  }
};

}  // namespace

ClosestPointTree::ClosestPointTree(const std::vector<PieceBox>& boxes) {
  if (boxes.empty()) return;
  if (boxes.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 2))
    throw std::length_error("closest-point tree: too many pieces");
  order_.resize(boxes.size());
  std::iota(order_.begin(), order_.end(), Index{0});
  Builder b{boxes, {}, order_};
  b.centre.resize(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (int k = 0; k < 3; ++k) b.centre[i][k] = 0.5 * (boxes[i].lo[k] + boxes[i].hi[k]);
  nodes_.reserve(boxes.size());  // leaves hold 2 to 4 pieces: at most n nodes

  // Depth first, left subtree right after its parent. A node's box is the
  // union of its children's, set on the way back up, so each level costs one
  // pass for the split only.
  const auto build = [&](auto&& self, std::size_t begin, std::size_t end) -> std::int32_t {
    const auto at = static_cast<std::int32_t>(nodes_.size());
    nodes_.emplace_back();
    if (end - begin <= static_cast<std::size_t>(kLeafSize)) {
      Node& leaf = nodes_.back();
      leaf.first = static_cast<std::int32_t>(begin);
      leaf.count = static_cast<std::int32_t>(end - begin);
      for (int k = 0; k < 3; ++k) {
        leaf.lo[k] = std::numeric_limits<double>::infinity();
        leaf.hi[k] = -leaf.lo[k];
      }
      for (std::size_t i = begin; i < end; ++i) {
        const PieceBox& box = boxes[static_cast<std::size_t>(order_[i])];
        for (int k = 0; k < 3; ++k) {
          leaf.lo[k] = std::min(leaf.lo[k], box.lo[k]);
          leaf.hi[k] = std::max(leaf.hi[k], box.hi[k]);
        }
      }
      return at;
    }
    const std::size_t mid = b.split(begin, end);
    const std::int32_t left = self(self, begin, mid);
    const std::int32_t right = self(self, mid, end);
    Node& inner = nodes_[static_cast<std::size_t>(at)];
    const Node& l = nodes_[static_cast<std::size_t>(left)];
    const Node& r = nodes_[static_cast<std::size_t>(right)];
    inner.first = right;
    inner.count = 0;
    for (int k = 0; k < 3; ++k) {
      inner.lo[k] = std::min(l.lo[k], r.lo[k]);
      inner.hi[k] = std::max(l.hi[k], r.hi[k]);
    }
    return at;
  };
  build(build, 0, boxes.size());
}

}  // namespace pam
