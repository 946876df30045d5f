#include "geom/curve_order.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace pam {
namespace {

TEST(CurveOrder, IsAPermutationWithAscendingCodesAndCompactRuns) {
  // A 4x4x4 grid in scrambled order: along the Z-order curve each run of 8
  // is one 2x2x2 cell of the grid.
  std::vector<double> xyz;
  for (int i = 0; i < 64; ++i) {
    const int j = (i * 37) % 64;  // 37 is prime to 64: a scrambled permutation
    xyz.insert(xyz.end(), {static_cast<double>(j % 4), static_cast<double>(j / 4 % 4), static_cast<double>(j / 16)});
  }
  const CurveOrder c = curve_order(xyz.data(), 64);
  ASSERT_EQ(c.order.size(), 64u);
  ASSERT_EQ(c.code.size(), 64u);
  std::vector<int> seen(64, 0);
  for (std::int32_t i : c.order) ++seen[static_cast<std::size_t>(i)];
  for (int n : seen) EXPECT_EQ(n, 1);
  for (std::size_t i = 1; i < 64; ++i) EXPECT_LT(c.code[i - 1], c.code[i]);
  for (std::size_t run = 0; run < 8; ++run) {
    const double* first = &xyz[3 * static_cast<std::size_t>(c.order[8 * run])];
    for (std::size_t k = 1; k < 8; ++k) {
      const double* p = &xyz[3 * static_cast<std::size_t>(c.order[8 * run + k])];
      for (int d = 0; d < 3; ++d) EXPECT_EQ(std::floor(p[d] / 2), std::floor(first[d] / 2)) << "run " << run;
    }
  }
}

TEST(CurveOrder, TiesKeepIndexOrderAndFlatOrBadCoordinatesAreSafe) {
  // Two points twice over, in a plane (z flat): equal points keep their order.
  const std::vector<double> xyz = {1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0};
  const CurveOrder c = curve_order(xyz.data(), 4);
  EXPECT_EQ(c.order, (std::vector<std::int32_t>{1, 3, 0, 2}));
  EXPECT_EQ(c.code[0], 0u);
  // NaN sorts as the low side of its axis, infinities clamp: no undefined
  // conversion, and still a permutation.
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<double> bad = {nan, 2, 2, 1, 1, 1, 3, inf, 0};
  const CurveOrder b = curve_order(bad.data(), 3);
  std::vector<int> seen(3, 0);
  for (std::int32_t i : b.order) ++seen[static_cast<std::size_t>(i)];
  EXPECT_EQ(seen, (std::vector<int>{1, 1, 1}));
  EXPECT_TRUE(curve_order(nullptr, 0).order.empty());
}

}  // namespace
}  // namespace pam
