#include "smooth/tet_patch.h"

#include <gtest/gtest.h>

#include "smooth/optimization_sweep.h"
#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::BoxConstraints;

// TetPatch is the optimisation objective with the other corners gathered
// once: at the node's own position and at displaced ones, on every node of
// a perturbed tet grid, it must give patch_distortion's value and gradient.
TEST(SmoothTetPatch, AgreesWithTheElementByElementObjective) {
  Mesh m = testing::cube_grid(4, ElementType::Tetrahedron);
  const BoxConstraints box(m);
  testing::perturb(m, box, 0.25, 0.3, 7);
  const SmoothingDomain d(m, box);
  TetPatch patch;
  int compared = 0;
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
    ASSERT_TRUE(patch.build(m, d, n));
    const Vec3 home = to_vec3(m.point(n));
    for (const Vec3 step : {Vec3{0, 0, 0}, Vec3{0.03, -0.02, 0.01}, Vec3{-0.05, 0.04, 0.02}}) {
      const Vec3 x = home + step;
      m.point(n)[0] = x[0], m.point(n)[1] = x[1], m.point(n)[2] = x[2];
      const double want = patch_distortion(m, d, n);
      const double got = patch.distortion(x);
      if (std::isinf(want)) {
        EXPECT_TRUE(std::isinf(got)) << n;
        continue;
      }
      EXPECT_NEAR(got, want, 1e-10 * want) << n;
      const Vec3 gw = patch_distortion_gradient(m, d, n), gg = patch.distortion_gradient(x);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(gg[k], gw[k], 1e-8 * (1 + norm(gw))) << n;
      ++compared;
    }
    m.point(n)[0] = home[0], m.point(n)[1] = home[1], m.point(n)[2] = home[2];
  }
  EXPECT_GT(compared, 300);
}

TEST(SmoothTetPatch, RefusesPatchesThatAreNotAllTets) {
  Mesh m = testing::cube_grid(2, ElementType::Hexahedron);
  const BoxConstraints box(m);
  const SmoothingDomain d(m, box);
  TetPatch patch;
  EXPECT_FALSE(patch.build(m, d, 0));
}

// distortion_derivatives: the same value and gradient as distortion and
// distortion_gradient, and a Hessian that matches central differences of
// the gradient, on every node of a perturbed grid.
TEST(SmoothTetPatch, HessianMatchesDifferencesOfTheGradient) {
  Mesh m = testing::cube_grid(3, ElementType::Tetrahedron);
  const BoxConstraints box(m);
  testing::perturb(m, box, 0.25, 0.3, 5);
  const SmoothingDomain d(m, box);
  TetPatch patch;
  int compared = 0;
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
    ASSERT_TRUE(patch.build(m, d, n));
    const Vec3 x = to_vec3(m.point(n)) + Vec3{0.01, -0.015, 0.005};
    double value = 0, hessian[3][3];
    Vec3 gradient{0, 0, 0};
    if (!patch.distortion_derivatives(x, &value, &gradient, hessian)) {
      EXPECT_TRUE(std::isinf(patch.distortion(x))) << n;
      continue;
    }
    EXPECT_NEAR(value, patch.distortion(x), 1e-12 * value) << n;
    const Vec3 g = patch.distortion_gradient(x);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(gradient[k], g[k], 1e-10 * (1 + norm(g))) << n;
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Vec3 plus = x, minus = x;
      plus[j] += h;
      minus[j] -= h;
      const Vec3 gp = patch.distortion_gradient(plus), gm = patch.distortion_gradient(minus);
      for (int i = 0; i < 3; ++i) {
        const double want = (gp[i] - gm[i]) / (2 * h);
        EXPECT_NEAR(hessian[i][j], want, 1e-4 * (1 + std::abs(want))) << n << " " << i << j;
      }
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(hessian[i][j], hessian[j][i]);
    ++compared;
  }
  EXPECT_GT(compared, 40);
}

}  // namespace
}  // namespace pam::smooth
