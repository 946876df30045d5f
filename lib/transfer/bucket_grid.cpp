#include "transfer/bucket_grid.h"

#include <cmath>
#include <limits>

namespace pam::transfer {

BucketGrid::BucketGrid(const std::vector<std::array<double, 6>>& boxes, bool flat) {
  std::array<double, 3> hi{};
  lo_.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const auto& b : boxes)
    for (int d = 0; d < 3; ++d) {
      lo_[d] = std::min(lo_[d], b[d]);
      hi[d] = std::max(hi[d], b[3 + d]);
    }
  const int dims = flat ? 2 : 3;
  if (boxes.empty()) {
    lo_.fill(0);
    hi.fill(0);
  }
  // Buckets of about one item each, cubes over the box's extent.
  double extent = 1;
  std::array<double, 3> span{};
  for (int d = 0; d < 3; ++d) span[d] = hi[d] - lo_[d];
  double largest = std::max({span[0], span[1], span[2]});
  if (!(largest > 0)) largest = 1;
  for (int d = 0; d < dims; ++d) extent *= std::max(span[d], largest * 1e-3);
  const double target = std::max<double>(1, static_cast<double>(boxes.size()));
  const double side = std::pow(extent / target, 1.0 / dims);
  for (int d = 0; d < 3; ++d) {
    if (d >= dims) {
      n_[d] = 1;
      h_[d] = 1;
      continue;
    }
    n_[d] = std::clamp(static_cast<int>(std::ceil(span[d] / side)), 1, 1 << 10);
    h_[d] = span[d] > 0 ? span[d] / n_[d] : 1;
  }
  const std::size_t buckets = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]);
  offsets_.assign(buckets + 1, 0);
  auto range = [&](const std::array<double, 6>& b, std::array<int, 3>& from, std::array<int, 3>& to) {
    from = cell_of(b.data());
    to = cell_of(b.data() + 3);
  };
  std::array<int, 3> from{}, to{};
  for (const auto& b : boxes) {
    range(b, from, to);
    for (int k = from[2]; k <= to[2]; ++k)
      for (int j = from[1]; j <= to[1]; ++j)
        for (int i = from[0]; i <= to[0]; ++i) ++offsets_[bucket(i, j, k) + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) offsets_[b + 1] += offsets_[b];
  items_.resize(static_cast<std::size_t>(offsets_[buckets]));
  std::vector<std::int64_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t e = 0; e < boxes.size(); ++e) {
    range(boxes[e], from, to);
    for (int k = from[2]; k <= to[2]; ++k)
      for (int j = from[1]; j <= to[1]; ++j)
        for (int i = from[0]; i <= to[0]; ++i) items_[static_cast<std::size_t>(fill[bucket(i, j, k)]++)] = static_cast<Index>(e);
  }
}

std::array<int, 3> BucketGrid::cell_of(const double* p) const {
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d) {
    const double t = n_[d] == 1 ? 0 : std::floor((p[d] - lo_[d]) / h_[d]);
    c[d] = std::isfinite(t) ? static_cast<int>(std::clamp(t, 0.0, static_cast<double>(n_[d] - 1))) : 0;
  }
  return c;
}

double BucketGrid::ring_clearance(const double* p, const std::array<int, 3>& c, int r) const {
  // The nearest face of the cube of buckets [c - r, c + r] seen from p.
  double clear = std::numeric_limits<double>::infinity();
  for (int d = 0; d < 3; ++d) {
    if (n_[d] == 1) continue;
    const double below = p[d] - (lo_[d] + (c[d] - r) * h_[d]);
    const double above = (lo_[d] + (c[d] + r + 1) * h_[d]) - p[d];
    if (c[d] - r > 0) clear = std::min(clear, below);
    if (c[d] + r < n_[d] - 1) clear = std::min(clear, above);
  }
  return std::max(clear, 0.0);
}

}  // namespace pam::transfer
