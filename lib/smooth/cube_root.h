#pragma once
// A cube root for the smoothing objective's inner loop. The mean ratio of a
// tet needs (det^2 / 4)^(1/3) for every tet of a patch at every trial point;
// glibc's cbrt, with its frexp/ldexp calls, was a large share of smoothing's
// instructions (docs/smooth.md). This one takes the exponent divided by
// three as its first guess and refines it by two steps of Halley's
// iteration, which triple the correct bits (5 -> 15 -> 45), and one of
// Newton's, which doubles them. It
// agrees with std::cbrt to a few units in the last place
// (tests/unit/smooth/cube_root_test.cpp), which the objective does not
// notice; quality figures keep using std::cbrt.

#include <bit>
#include <cmath>
#include <cstdint>

namespace pam::smooth {

// x^(1/3) for a finite x > 0 (a normal double); other inputs go to std::cbrt.
inline double cube_root(double x) {
  if (!(x >= 0x1p-1000 && x <= 0x1p1000)) return std::cbrt(x);
  // Dividing the biased exponent (and the mantissa bits with it) by three
  // gives a guess within about 6% of the root.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  double y = std::bit_cast<double>(bits / 3 + 0x2A9F7893782DA1CEull);
  for (int i = 0; i < 2; ++i) {
    const double y3 = y * y * y;
    y *= (y3 + 2 * x) / (2 * y3 + x);  // the ratio first: y * (y3 + 2x) underflows for tiny x
  }
  // One Newton step (doubling the correct bits) takes it to full precision.
  return y - (y * y * y - x) / (3 * y * y);
}

}  // namespace pam::smooth
