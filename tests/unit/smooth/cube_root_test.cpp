#include "smooth/cube_root.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace pam::smooth {
namespace {

// Within 4 units in the last place of std::cbrt across the range the fast
// path takes (2^-1000 .. 2^1000), and exact on perfect cubes.
TEST(SmoothCubeRoot, AgreesWithStdCbrt) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> exponent(-999, 999), mantissa(1, 2);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = std::exp2(exponent(random)) * mantissa(random);
    const double want = std::cbrt(x);
    worst = std::max(worst, std::abs(cube_root(x) - want) / want);
  }
  EXPECT_LT(worst, 4 * std::numeric_limits<double>::epsilon());
  for (double r : {1.0, 2.0, 0.5, 3.0, 10.0, 0.1}) EXPECT_NEAR(cube_root(r * r * r), r, 2e-16 * r);
}

// Outside the fast path it is std::cbrt itself: zero, negatives, tiny and
// huge values, infinities and NaN.
TEST(SmoothCubeRoot, OtherInputsGoToStdCbrt) {
  for (double x : {0.0, -8.0, 1e-310, 1e305, std::numeric_limits<double>::infinity()})
    EXPECT_EQ(cube_root(x), std::cbrt(x)) << x;
  EXPECT_TRUE(std::isnan(cube_root(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace pam::smooth
