#pragma once
// A uniform grid of buckets over a box, each bucket listing the items whose
// box overlaps it (CSR), for the point searches of transfer: about one item
// per bucket, so a query looks at a handful of items. Items are listed in
// increasing order in each bucket, so a search that breaks ties by the
// smaller item is deterministic.

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace pam::transfer {

class BucketGrid {
 public:
  // boxes: per item, min xyz then max xyz. flat: a planar set (z ignored).
  BucketGrid(const std::vector<std::array<double, 6>>& boxes, bool flat);

  // The bucket holding p, clamped into the grid.
  std::array<int, 3> cell_of(const double* p) const;
  // Calls f(item) for every item of the buckets at Chebyshev distance
  // exactly r from `cell` (r = 0: the cell itself); false when that ring
  // lies wholly outside the grid.
  template <class F>
  bool for_ring(const std::array<int, 3>& cell, int r, F&& f) const;
  // The distance from p to the nearest point of the buckets at ring r + 1
  // and beyond: an item not yet seen is at least this far (for p inside
  // the grid).
  double ring_clearance(const double* p, const std::array<int, 3>& cell, int r) const;
  int max_ring() const { return std::max({n_[0], n_[1], n_[2]}); }
  // Calls f(item) for every item of the buckets the box (min xyz, max xyz)
  // overlaps (an item once per bucket: a caller that must not see it twice
  // dedupes).
  template <class F>
  void for_box(const std::array<double, 6>& box, F&& f) const;

 private:
  std::size_t bucket(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n_[0]) +
           static_cast<std::size_t>(i);
  }
  std::array<double, 3> lo_{}, h_{1, 1, 1};
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::int64_t> offsets_;
  std::vector<Index> items_;
};

template <class F>
bool BucketGrid::for_ring(const std::array<int, 3>& c, int r, F&& f) const {
  std::array<int, 3> lo{}, hi{};
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::max(c[d] - r, 0);
    hi[d] = std::min(c[d] + r, n_[d] - 1);
    if (lo[d] > hi[d]) return false;
  }
  // Only the shell: a row whose j and k are inside the cube holds two of
  // its buckets (i = c - r and c + r), so a ring costs O(r^2), not O(r^3).
  bool any = false;
  auto visit = [&](int i, int j, int k) {
    any = true;
    const std::size_t b = bucket(i, j, k);
    for (std::int64_t at = offsets_[b]; at < offsets_[b + 1]; ++at) f(items_[static_cast<std::size_t>(at)]);
  };
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      if (std::abs(j - c[1]) == r || std::abs(k - c[2]) == r) {
        for (int i = lo[0]; i <= hi[0]; ++i) visit(i, j, k);
      } else {
        if (c[0] - r >= 0) visit(c[0] - r, j, k);
        if (r > 0 && c[0] + r < n_[0]) visit(c[0] + r, j, k);
      }
    }
  return any;
}

template <class F>
void BucketGrid::for_box(const std::array<double, 6>& box, F&& f) const {
  const std::array<int, 3> lo = cell_of(box.data()), hi = cell_of(box.data() + 3);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const std::size_t b = bucket(i, j, k);
        for (std::int64_t at = offsets_[b]; at < offsets_[b + 1]; ++at) f(items_[static_cast<std::size_t>(at)]);
      }
}

}  // namespace pam::transfer
