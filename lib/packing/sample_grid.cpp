#include "packing/sample_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

namespace pam::packing {

std::array<int, 3> SampleGrid::cell_at(const Vec3& x) const {
  const int n[3] = {nx_, ny_, nz_};
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d)
    c[static_cast<std::size_t>(d)] = std::clamp(static_cast<int>(std::floor((x[d] - lo_[d]) / cell_)), 0, n[d] - 1);
  return c;
}

template <class F>
void SampleGrid::for_shell(const std::array<int, 3>& c, int r, F&& f) const {
  for (int k = c[2] - r; k <= c[2] + r; ++k) {
    if (k < 0 || k >= nz_) continue;
    for (int j = c[1] - r; j <= c[1] + r; ++j) {
      if (j < 0 || j >= ny_) continue;
      // Inside the shell's faces only its two ends along i are on the shell.
      const bool inner = std::abs(k - c[2]) < r && std::abs(j - c[1]) < r;
      for (int i = c[0] - r; i <= c[0] + r; i += (inner ? 2 * std::max(r, 1) : 1)) {
        if (i < 0 || i >= nx_) continue;
        const auto cell = static_cast<std::size_t>(cell_of(i, j, k));
        for (std::size_t a = start_[cell]; a < start_[cell + 1]; ++a) f(items_[a]);
      }
    }
  }
}

SampleGrid::SampleGrid(std::span<const Vec3> points, double per_cell) : points_(points) {
  if (points.empty()) return;
  Vec3 hi = points[0];
  lo_ = points[0];
  for (const Vec3& p : points)
    for (int d = 0; d < 3; ++d) lo_[d] = std::min(lo_[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  // Points on curves and surfaces: the cell from the extent's measure spread
  // over the points, in as many dimensions as the box has.
  double extent = 0;
  int dims = 0;
  for (int d = 0; d < 3; ++d)
    if (hi[d] - lo_[d] > 0) extent = std::max(extent, hi[d] - lo_[d]), ++dims;
  if (extent <= 0) extent = 1;
  const double cells = std::max(1.0, static_cast<double>(points.size()) / per_cell);
  cell_ = extent / std::max(1.0, std::pow(cells, 1.0 / std::max(1, std::min(dims, 2))));
  auto count = [&](int d) { return std::max(1, static_cast<int>(std::floor((hi[d] - lo_[d]) / cell_)) + 1); };
  nx_ = count(0), ny_ = count(1), nz_ = count(2);
  std::vector<std::int64_t> cell(points.size());
  start_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_ + 1, 0);
  for (std::size_t n = 0; n < points.size(); ++n) {
    const std::array<int, 3> c = cell_at(points[n]);
    cell[n] = cell_of(c[0], c[1], c[2]);
    ++start_[static_cast<std::size_t>(cell[n]) + 1];
  }
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
  items_.resize(points.size());
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t n = 0; n < points.size(); ++n) items_[fill[static_cast<std::size_t>(cell[n])]++] = n;
}

double SampleGrid::minimum(const Vec3& x, const std::function<double(std::size_t, double)>& cost) const {
  double best = std::numeric_limits<double>::infinity();
  if (points_.empty()) return best;
  const std::array<int, 3> c = cell_at(x);
  // How far x lies outside the grid along each axis bounds the first shells' distance from below.
  const int shells = std::max({nx_, ny_, nz_});
  for (int r = 0; r <= shells; ++r) {
    // Every point outside the shells up to r - 1 is at least (r - 1) cells from x's cell, so at least that far.
    if (r > 0 && best <= (r - 1) * cell_) break;
    for_shell(c, r, [&](std::size_t p) { best = std::min(best, cost(p, distance(x, points_[p]))); });
  }
  return best;
}

void SampleGrid::nearest_first(const Vec3& x, const std::function<bool(std::size_t, double)>& visit) const {
  if (points_.empty()) return;
  const std::array<int, 3> c = cell_at(x);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const int shells = std::max({nx_, ny_, nz_});
  int loaded = -1;  // shells 0..loaded are in the heap or visited
  while (true) {
    // Points of shells past `loaded` are at least `loaded` cells away.
    if (!heap.empty() && (loaded >= shells || heap.top().first <= loaded * cell_)) {
      const Item top = heap.top();
      heap.pop();
      if (visit(top.second, top.first)) return;
      continue;
    }
    if (loaded >= shells) return;
    const int r = ++loaded;
    for_shell(c, r, [&](std::size_t p) { heap.push({distance(x, points_[p]), p}); });
  }
}

}  // namespace pam::packing
