#include "model/closest_point_tree.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pam {

namespace {

// Pieces per leaf: a closest-point test on a triangle costs about as much as
// two box tests, so small leaves; 4 halves the nodes of single-piece leaves
// for no slower queries.
constexpr std::int32_t kLeafSize = 4;

// A piece's box centre next to its index: the median splits move these
// records, contiguous in memory, instead of indices into a centre array
// (whose random reads were most of the build on a 950k-triangle face).
struct Piece {
  double centre[3];
  Index index;
};

// Splits pieces[begin, end) at the median of the box centres along the axis
// where they spread most; returns the split point.
std::size_t split(std::vector<Piece>& pieces, std::size_t begin, std::size_t end) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::numeric_limits<double>::infinity();
    hi[k] = -lo[k];
  }
  for (std::size_t i = begin; i < end; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], pieces[i].centre[k]);
      hi[k] = std::max(hi[k], pieces[i].centre[k]);
    }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  const std::size_t mid = begin + (end - begin) / 2;
  // Ties by index: the same tree for the same input, whatever the sort does.
  const auto first = pieces.begin();
  std::nth_element(first + static_cast<std::ptrdiff_t>(begin), first + static_cast<std::ptrdiff_t>(mid),
                   first + static_cast<std::ptrdiff_t>(end), [axis](const Piece& a, const Piece& b) {
                     return a.centre[axis] < b.centre[axis] || (a.centre[axis] == b.centre[axis] && a.index < b.index);
                   });
  return mid;
}

}  // namespace

ClosestPointTree::ClosestPointTree(const std::vector<PieceBox>& boxes) {
  if (boxes.empty()) return;
  if (boxes.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 2))
    throw std::length_error("closest-point tree: too many pieces");
  std::vector<Piece> pieces(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (int k = 0; k < 3; ++k) pieces[i].centre[k] = 0.5 * (boxes[i].lo[k] + boxes[i].hi[k]);
    pieces[i].index = static_cast<Index>(i);
  }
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
        const PieceBox& box = boxes[static_cast<std::size_t>(pieces[i].index)];
        for (int k = 0; k < 3; ++k) {
          leaf.lo[k] = std::min(leaf.lo[k], box.lo[k]);
          leaf.hi[k] = std::max(leaf.hi[k], box.hi[k]);
        }
      }
      return at;
    }
    const std::size_t mid = split(pieces, begin, end);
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
  order_.resize(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) order_[i] = pieces[i].index;
}

}  // namespace pam
