#include "geom/predicates.h"

#include <gtest/gtest.h>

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
