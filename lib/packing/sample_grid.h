#pragma once
// A uniform grid over a set of points, for the smallest of a cost over the
// points that is at least the distance to them (the nearest point that
// passes a test, or min of f(s) + |x - s| with f >= 0): shells of cells
// around the query are searched outward until the next shell is farther
// than the best cost found; or the points one by one, nearest first.

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "geom/vec3.h"

namespace pam::packing {

class SampleGrid {
 public:
  // About `per_cell` points per occupied cell.
  explicit SampleGrid(std::span<const Vec3> points, double per_cell = 4);

  // min over the points i of cost(i, |x - points[i]|), where cost(i, d) >= d
  // (+infinity where a point does not count); +infinity without points.
  double minimum(const Vec3& x, const std::function<double(std::size_t, double)>& cost) const;

  // Visits the points in increasing distance from x (ties in grid order)
  // until `visit(i, |x - points[i]|)` returns true or none is left.
  void nearest_first(const Vec3& x, const std::function<bool(std::size_t, double)>& visit) const;

 private:
  std::int64_t cell_of(int i, int j, int k) const { return (static_cast<std::int64_t>(k) * ny_ + j) * nx_ + i; }
  // The cell holding x, clamped to the grid.
  std::array<int, 3> cell_at(const Vec3& x) const;
  // f(point) for each point of the cells at Chebyshev distance r from cell c.
  template <class F>
  void for_shell(const std::array<int, 3>& c, int r, F&& f) const;
  std::span<const Vec3> points_;
  Vec3 lo_{};
  double cell_ = 1;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::size_t> start_;  // CSR over cells
  std::vector<std::size_t> items_;
};

}  // namespace pam::packing
