#include "geom/predicates.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

namespace pam {
namespace {

const double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};

TEST(Predicates, Orient3dFollowsTheVtkConvention) {
  EXPECT_EQ(orient3d(o, x, y, z), Sign::Positive);
  EXPECT_EQ(orient3d(o, y, x, z), Sign::Negative);
  const double w[3] = {0.5, 0.5, 0};
  EXPECT_EQ(orient3d(o, x, y, w), Sign::Zero);
}

TEST(Predicates, Orient3dIsExactNearDegeneracy) {
  // A point a denormal-scale distance off the plane z = 0, far from the
  // origin: the sign must still come out right, and exactly zero on the plane.
  const double a[3] = {1e8, 1e8, 0}, b[3] = {1e8 + 1, 1e8, 0}, c[3] = {1e8, 1e8 + 1, 0};
  const double up[3] = {1e8 + 0.5, 1e8 + 0.5, 1e-300};
  const double down[3] = {1e8 + 0.5, 1e8 + 0.5, -1e-300};
  EXPECT_EQ(orient3d(a, b, c, up), Sign::Positive);
  EXPECT_EQ(orient3d(a, b, c, down), Sign::Negative);
  const double on[3] = {1e8 + 0.5, 1e8 + 0.5, 0};
  EXPECT_EQ(orient3d(a, b, c, on), Sign::Zero);
}

// det[b-a, c-a, d-a] exactly, for coordinates that are multiples of 2^-30
// below 2^10 (given as those integers): 128-bit integers hold it.
__extension__ typedef __int128 Int128;

int exact_orient3d_sign(const std::int64_t* a, const std::int64_t* b, const std::int64_t* c, const std::int64_t* d) {
  Int128 u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], v[k] = c[k] - a[k], w[k] = d[k] - a[k];
  const Int128 det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                       u[2] * (v[0] * w[1] - v[1] * w[0]);
  return det > 0 ? 1 : det < 0 ? -1 : 0;
}

TEST(Predicates, Orient3dAgreesWithExactArithmeticOnNearlyFlatTets) {
  // Random tets whose fourth point lies exactly on the plane of the first
  // three (a combination of them in eighths, the coordinates multiples of
  // eight units of 2^-30), half of them then moved one unit off it, at
  // several offsets from the origin: rounding makes the floating-point
  // determinant of the flat ones non-zero, so a filter that decided them
  // would be wrong; the ones a unit off it must come out with their sign.
  std::mt19937_64 rng(7);
  const double unit = 0x1p-30;
  int decided[3] = {0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    const std::int64_t offset = (i % 4) * (std::int64_t{1} << 38);  // 0, 256, 512, 768
    std::int64_t p[4][3];
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) p[j][k] = offset + 8 * static_cast<std::int64_t>(rng() % (std::uint64_t{1} << 29));
    const std::int64_t s = static_cast<std::int64_t>(rng() % 17) - 4, t = static_cast<std::int64_t>(rng() % 17) - 4;
    for (int k = 0; k < 3; ++k) p[3][k] = p[0][k] + (s * (p[1][k] - p[0][k]) + t * (p[2][k] - p[0][k])) / 8;
    if (rng() % 2) p[3][rng() % 3] += rng() % 2 ? 1 : -1;
    double x[4][3];
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) x[j][k] = static_cast<double>(p[j][k]) * unit;
    const int want = exact_orient3d_sign(p[0], p[1], p[2], p[3]);
    const Sign got = orient3d(x[0], x[1], x[2], x[3]);
    ASSERT_EQ(static_cast<int>(got), want) << "tet " << i;
    ++decided[want + 1];
  }
  // All three signs came up, zero most.
  EXPECT_GT(decided[0], 1000);
  EXPECT_GT(decided[1], 5000);
  EXPECT_GT(decided[2], 1000);
}

TEST(Predicates, Orient2dAndIncircle) {
  EXPECT_EQ(orient2d(o, x, y), Sign::Positive);
  EXPECT_EQ(orient2d(o, y, x), Sign::Negative);
  const double in[3] = {0.5, 0.5, 0}, on[3] = {1, 1, 0}, out[3] = {2, 2, 0};
  EXPECT_EQ(incircle(o, x, y, in), Sign::Positive);
  EXPECT_EQ(incircle(o, x, y, on), Sign::Zero);
  EXPECT_EQ(incircle(o, x, y, out), Sign::Negative);
}

TEST(Predicates, Insphere) {
  const double in[3] = {0.25, 0.25, 0.25}, out[3] = {2, 2, 2}, on[3] = {1, 1, 1};
  EXPECT_EQ(insphere(o, x, y, z, in), Sign::Positive);
  EXPECT_EQ(insphere(o, x, y, z, out), Sign::Negative);
  EXPECT_EQ(insphere(o, x, y, z, on), Sign::Zero);
}

}  // namespace
}  // namespace pam
