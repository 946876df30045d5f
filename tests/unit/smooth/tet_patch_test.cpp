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

}  // namespace
}  // namespace pam::smooth
