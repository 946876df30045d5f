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

// The low 21 bits of v spread to every third bit (bit i to bit 3i).
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// 21 bits of each coordinate of p (scaled to [0, 1] in the box) interleaved:
// pieces sorted by this code lie along a Z-order curve, so any run of them
// is a compact cluster.
std::uint64_t morton_code(const double p[3], const double lo[3], const double scale[3]) {
  std::uint64_t q[3];
  for (int k = 0; k < 3; ++k) q[k] = static_cast<std::uint64_t>(std::clamp((p[k] - lo[k]) * scale[k], 0.0, 2097151.0));
  return spread_bits(q[0]) << 2 | spread_bits(q[1]) << 1 | spread_bits(q[2]);
}

// Piece indices in the order of their box centres' Morton codes, ties by
// index: a stable least-significant-digit radix sort (6 passes of 11 bits),
// linear in the count.
struct CurveOrder {
  std::vector<Index> order;          // piece indices along the curve
  std::vector<std::uint64_t> code;   // their codes, ascending
};

CurveOrder morton_order(const std::vector<PieceBox>& boxes) {
  const std::size_t n = boxes.size();
  std::vector<std::array<double, 3>> centre(n);
  double lo[3], hi[3], scale[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::numeric_limits<double>::infinity();
    hi[k] = -lo[k];
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      centre[i][k] = 0.5 * (boxes[i].lo[k] + boxes[i].hi[k]);
      lo[k] = std::min(lo[k], centre[i][k]);
      hi[k] = std::max(hi[k], centre[i][k]);
    }
  for (int k = 0; k < 3; ++k) scale[k] = hi[k] > lo[k] ? 2097151.0 / (hi[k] - lo[k]) : 0.0;
  struct Keyed {
    std::uint64_t code;
    Index index;
  };
  std::vector<Keyed> keys(n), spare(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = {morton_code(centre[i].data(), lo, scale), static_cast<Index>(i)};
  constexpr int kDigitBits = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
  for (int shift = 0; shift < 63; shift += kDigitBits) {
    std::vector<std::size_t> start(kBuckets + 1, 0);
    for (const Keyed& k : keys) ++start[(k.code >> shift & (kBuckets - 1)) + 1];
    for (std::size_t b = 1; b <= kBuckets; ++b) start[b] += start[b - 1];
    for (const Keyed& k : keys) spare[start[k.code >> shift & (kBuckets - 1)]++] = k;
    keys.swap(spare);
  }
  CurveOrder sorted;
  sorted.order.resize(n);
  sorted.code.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    sorted.order[i] = keys[i].index;
    sorted.code[i] = keys[i].code;
  }
  return sorted;
}

}  // namespace

std::vector<Index> curve_order(const std::vector<Vec3>& points) {
  std::vector<PieceBox> boxes(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) boxes[i] = {points[i], points[i]};
  return morton_order(boxes).order;
}

ClosestPointTree::ClosestPointTree(const std::vector<PieceBox>& boxes) {
  if (boxes.empty()) return;
  if (boxes.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 2))
    throw std::length_error("closest-point tree: too many pieces");
  // Sorted once along a Z-order curve, then cut (below): each node holds a
  // contiguous run of the curve, a compact cluster. One linear sort where a
  // median split per level cost a pass over the pieces at every level.
  CurveOrder curve = morton_order(boxes);
  order_ = std::move(curve.order);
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
  nodes_.reserve(boxes.size());  // leaves hold 2 to 4 pieces: at most n nodes

  // Depth first, left subtree right after its parent. A node's box is the
  // union of its children's, set on the way back up.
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
    const std::size_t mid = cut(begin, end);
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
