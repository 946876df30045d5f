#pragma once
// How hexsheet --auto compares its figures (ARs, scaled Jacobians, the
// badness |log AR|): as equal within a relative tolerance, so that inputs
// that differ by rounding (a copy whose nodes moved by 5e-16 through
// another build's smoothing) make the same decisions; a tie goes to the
// lowest sheet id. 1e-9 is far above the rounding of a sum of a few dozen
// edge lengths (about 1e-14 relative) and far below any difference the
// decisions are meant to see.

#include <algorithm>
#include <cmath>

namespace pam::hex {

inline constexpr double kFigureTolerance = 1e-9;

// a and b equal within kFigureTolerance relative to the larger magnitude.
inline bool nearly_equal(double a, double b) {
  return std::fabs(a - b) <= kFigureTolerance * std::max(std::fabs(a), std::fabs(b));
}
// a > b and not nearly equal.
inline bool clearly_above(double a, double b) { return a > b && !nearly_equal(a, b); }
// a >= b within the tolerance.
inline bool at_least(double a, double b) { return a >= b || nearly_equal(a, b); }

}  // namespace pam::hex
