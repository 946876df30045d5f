#pragma once
// The axis-aligned box around a set of points, for tolerances relative to a
// mesh's size (a fraction of its diagonal, as geogram and fTetWild state
// theirs).

#include <cmath>
#include <limits>
#include <span>

namespace pam {

// Length of the diagonal of the box around the points `xyz` (x, y, z of
// each in turn); 0 for no point.
inline double bounding_box_diagonal(std::span<const double> xyz) {
  if (xyz.size() < 3) return 0;
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = xyz[static_cast<std::size_t>(k)];
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], xyz[i + k]);
      hi[k] = std::max(hi[k], xyz[i + k]);
    }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

}  // namespace pam
