#include "model/closest_point_tree.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "geom/curve_order.h"

namespace pam {

namespace {

// Pieces per leaf: a closest-point test on a triangle costs about as much as
// two box tests, so small leaves; 4 halves the nodes of single-piece leaves
// for no slower queries.
constexpr std::int32_t kLeafSize = 4;

// Piece indices in the order of their box centres along the Z-order curve
// (geom/curve_order.h), with their codes.
CurveOrder morton_order(const std::vector<PieceBox>& boxes) {
  std::vector<Vec3> centre(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (int k = 0; k < 3; ++k) centre[i][k] = 0.5 * (boxes[i].lo[k] + boxes[i].hi[k]);
  return curve_order(centre.data()->data(), centre.size());
}

}  // namespace

std::vector<Index> curve_order(const std::vector<Vec3>& points) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "points are read as one array of coordinates");
  if (points.empty()) return {};
  return curve_order(points.data()->data(), points.size()).order;
}

ClosestPointTree::ClosestPointTree(const std::vector<PieceBox>& boxes) {
  if (boxes.empty()) return;
  if (boxes.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 2))
    throw std::length_error("closest-point tree: too many pieces");
  // Sorted once along a Z-order curve, then cut (below): each node holds a
  // contiguous run of the curve, a compact cluster. One linear sort where a
  // median split per level cost a pass over the pieces at every level.
  CurveOrder curve = morton_order(boxes);
  std::vector<Index> order = std::move(curve.order);
  const std::vector<std::uint64_t>& code = curve.code;
  // Where to cut a run: where its codes' highest differing bit turns from 0
  // to 1, the boundary between two halves of a Z-order cell, so the two
  // children are compact; but never leaving less than a quarter on a side,
  // which bounds the depth (log base 4/3 of the count) on clustered input.
  const auto cut = [&](std::size_t begin, std::size_t end) {
    const std::size_t quarter = (end - begin) / 4;
    const std::uint64_t differ = code[begin] ^ code[end - 1];
    if (differ != 0) {
      const std::uint64_t top = std::uint64_t{1} << (63 - __builtin_clzll(differ));
      const std::uint64_t prefix = code[begin] & ~(2 * top - 1);
      const auto first_one = std::lower_bound(code.begin() + static_cast<std::ptrdiff_t>(begin),
                                              code.begin() + static_cast<std::ptrdiff_t>(end), prefix | top);
      const std::size_t at = static_cast<std::size_t>(first_one - code.begin());
      if (at >= begin + quarter && at <= end - quarter && at > begin && at < end) return at;
    }
    return begin + (end - begin) / 2;
  };
  std::vector<Node> nodes;
  nodes.reserve(boxes.size());  // leaves hold 2 to 4 pieces: at most n nodes

  // Depth first, left subtree right after its parent. A node's box is the
  // union of its children's, set on the way back up.
  const auto build = [&](auto&& self, std::size_t begin, std::size_t end) -> std::int32_t {
    const auto at = static_cast<std::int32_t>(nodes.size());
    nodes.emplace_back();
    if (end - begin <= static_cast<std::size_t>(kLeafSize)) {
      Node& leaf = nodes.back();
      leaf.first = static_cast<std::int32_t>(begin);
      leaf.count = static_cast<std::int32_t>(end - begin);
      for (int k = 0; k < 3; ++k) {
        leaf.lo[k] = std::numeric_limits<double>::infinity();
        leaf.hi[k] = -leaf.lo[k];
      }
      for (std::size_t i = begin; i < end; ++i) {
        const PieceBox& box = boxes[static_cast<std::size_t>(order[i])];
        for (int k = 0; k < 3; ++k) {
          leaf.lo[k] = std::min(leaf.lo[k], box.lo[k]);
          leaf.hi[k] = std::max(leaf.hi[k], box.hi[k]);
        }
      }
      return at;
    }
    const std::size_t mid = cut(begin, end);
    const std::int32_t left = self(self, begin, mid);
    const std::int32_t right = self(self, mid, end);
    Node& inner = nodes[static_cast<std::size_t>(at)];
    const Node& l = nodes[static_cast<std::size_t>(left)];
    const Node& r = nodes[static_cast<std::size_t>(right)];
    inner.first = right;
    inner.count = 0;
    for (int k = 0; k < 3; ++k) {
      inner.lo[k] = std::min(l.lo[k], r.lo[k]);
      inner.hi[k] = std::max(l.hi[k], r.hi[k]);
    }
    return at;
  };
  build(build, 0, boxes.size());
  nodes_ = std::move(nodes);
  order_ = std::move(order);
}

}  // namespace pam

namespace pam {

bool ClosestPointTree::from_parts(MappedArray<Node> nodes, MappedArray<Index> order, std::size_t pieces,
                                  ClosestPointTree* tree, std::string* why) {
  const auto fail = [&](const std::string& reason) {
    *why = reason;
    return false;
  };
  if (order.size() != pieces) return fail("tree holds " + std::to_string(order.size()) + " pieces, not " + std::to_string(pieces));
  if (nodes.empty() != order.empty()) return fail("tree nodes without pieces, or pieces without nodes");
  if (nodes.size() > order.size() * 2) return fail("tree has more nodes than its pieces need");
  // Each piece once: a piece left out could never be found.
  std::vector<std::uint8_t> seen(pieces, 0);
  for (Index piece : order) {
    if (piece < 0 || static_cast<std::size_t>(piece) >= pieces) return fail("tree piece " + std::to_string(piece) + " out of range");
    if (seen[static_cast<std::size_t>(piece)]++) return fail("tree piece " + std::to_string(piece) + " listed twice");
  }
  const auto n = static_cast<std::int64_t>(nodes.size());
  std::vector<std::int32_t> depth(nodes.size(), 0);
  // One parent per node: a node shared by two parents is a DAG, where a
  // query can take every path, exponentially many in the depth.
  std::vector<std::uint8_t> has_parent(nodes.size(), 0);
  for (std::int64_t i = 0; i < n; ++i) {
    const Node& node = nodes[static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k)
      if (!(node.lo[k] <= node.hi[k])) return fail("tree node " + std::to_string(i) + " has no box");
    if (node.count > 0) {
      if (node.first < 0 || static_cast<std::int64_t>(node.first) + node.count > static_cast<std::int64_t>(order.size()))
        return fail("tree leaf " + std::to_string(i) + " runs outside its pieces");
      continue;
    }
    // Children come after their parent, so each node's depth is set by the
    // time it is reached, and every descent ends.
    if (node.count < 0 || i + 1 >= n || node.first <= i + 1 || node.first >= n)
      return fail("tree node " + std::to_string(i) + " has children out of order");
    const std::int32_t below = depth[static_cast<std::size_t>(i)] + 1;
    if (below > kMaxDepth) return fail("tree deeper than " + std::to_string(kMaxDepth));
    for (const std::int64_t child : {i + 1, static_cast<std::int64_t>(node.first)}) {
      if (has_parent[static_cast<std::size_t>(child)]++) return fail("tree node " + std::to_string(child) + " has two parents");
      depth[static_cast<std::size_t>(child)] = below;
    }
  }
  tree->nodes_ = std::move(nodes);
  tree->order_ = std::move(order);
  return true;
}

}  // namespace pam
