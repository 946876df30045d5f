#include "smooth/node_descent.h"

#include <gtest/gtest.h>

#include <cmath>

#include "smooth/node_patch.h"
#include "smooth/tet_patch.h"
#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

TEST(SmoothNodeDescent, FreeNodeDescendsTowardsTheMinimum) {
  Mesh m = testing::cube_grid(2, ElementType::Hexahedron);
  const FreeExceptListed free({});
  const SmoothingDomain d(m, free);
  const Index n = testing::grid_node(2, 1, 1, 1);
  const Vec3 target{0.6, 0.45, 0.55};
  const Vec3 start = to_vec3(m.point(n));
  auto f = [&] { return squared_norm(to_vec3(m.point(n)) - target); };
  DescentOptions o;
  o.max_steps = 40;
  const DescentResult r = descend(m, d, free, n, f, o);
  EXPECT_TRUE(r.improved);
  EXPECT_LT(norm(r.position - target), 1e-3);
  EXPECT_EQ(to_vec3(m.point(n)), start);  // restored
}

TEST(SmoothNodeDescent, SurfaceNodeStaysOnTheSphere) {
  Mesh m = testing::sphere_mesh(3);
  const testing::SphereConstraints sphere;
  const SmoothingDomain d(m, sphere);
  const Index n = 5;
  const Vec3 target = normalized(to_vec3(m.point(n)) + Vec3{0.1, -0.05, 0.08});
  auto f = [&] { return squared_norm(to_vec3(m.point(n)) - target); };
  const DescentResult r = descend(m, d, sphere, n, f, {});
  EXPECT_TRUE(r.improved);
  EXPECT_NEAR(norm(r.position), 1.0, 1e-12);
}

TEST(SmoothNodeDescent, FixedNodeDoesNotMove) {
  Mesh m = testing::cube_grid(1, ElementType::Tetrahedron);
  const testing::BoxConstraints box(m);
  const SmoothingDomain d(m, box);
  auto f = [&] { return squared_norm(to_vec3(m.point(0)) - Vec3{0.5, 0.5, 0.5}); };
  const DescentResult r = descend(m, d, box, 0, f, {});
  EXPECT_FALSE(r.improved);
  EXPECT_EQ(r.position, (Vec3{0, 0, 0}));
}

TEST(SmoothNodeDescent, InfiniteStartIsLeftAlone) {
  Mesh m = testing::cube_grid(1, ElementType::Hexahedron);
  const FreeExceptListed free({});
  const SmoothingDomain d(m, free);
  const DescentResult r = descend(m, d, free, 3, [] { return INFINITY; }, {});
  EXPECT_FALSE(r.improved);
}

// A quadratic bowl f = (x - t)^T A (x - t) with A positive definite: the
// Newton step is exact, so the minimum is reached in one step (and the next
// one sees a zero decrement), with a handful of evaluations where steepest
// descent zig-zags along the bowl's long axis.
TEST(SmoothNodeDescent, NewtonReachesAQuadraticsMinimumInOneStep) {
  Mesh m = testing::cube_grid(2, ElementType::Hexahedron);
  const FreeExceptListed free({});
  const SmoothingDomain d(m, free);
  const Index n = testing::grid_node(2, 1, 1, 1);
  const Vec3 target{0.56, 0.47, 0.52};  // the node is at (0.5, 0.5, 0.5)
  const double a[3][3] = {{4, 1, 0}, {1, 2, 0.5}, {0, 0.5, 1}};
  int evaluations = 0;
  auto f = [&] {
    ++evaluations;
    const Vec3 r = to_vec3(m.point(n)) - target;
    double v = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) v += r[i] * a[i][j] * r[j];
    return v;
  };
  auto derivatives = [&](NodeDerivatives* out) {
    const Vec3 r = to_vec3(m.point(n)) - target;
    out->value = 0;
    for (int i = 0; i < 3; ++i) {
      out->gradient[i] = 0;
      for (int j = 0; j < 3; ++j) {
        out->gradient[i] += 2 * a[i][j] * r[j];
        out->hessian[i][j] = 2 * a[i][j];
        out->value += r[i] * a[i][j] * r[j];
      }
    }
    return true;
  };
  const Vec3 start = to_vec3(m.point(n));
  const DescentResult r = descend_newton(m, d, free, n, f, derivatives, {});
  EXPECT_TRUE(r.improved);
  EXPECT_LT(norm(r.position - target), 1e-12);
  EXPECT_LE(evaluations, 3);
  EXPECT_EQ(to_vec3(m.point(n)), start);  // restored
}

// Where the Hessian is not positive definite (a saddle), the step falls back
// to steepest descent and still decreases the objective.
TEST(SmoothNodeDescent, NewtonFallsBackToSteepestDescentOnASaddle) {
  Mesh m = testing::cube_grid(2, ElementType::Hexahedron);
  const FreeExceptListed free({});
  const SmoothingDomain d(m, free);
  const Index n = testing::grid_node(2, 1, 1, 1);
  const Vec3 c{0.55, 0.49, 0.5};
  auto value = [&] {
    const Vec3 r = to_vec3(m.point(n)) - c;
    return r[0] * r[0] - 0.1 * r[1] * r[1] + r[2] * r[2] + 0.5 * r[1] * r[1] * r[1] * r[1];
  };
  auto derivatives = [&](NodeDerivatives* out) {
    const Vec3 r = to_vec3(m.point(n)) - c;
    out->value = value();
    out->gradient = {2 * r[0], -0.2 * r[1] + 2 * r[1] * r[1] * r[1], 2 * r[2]};
    for (auto& row : out->hessian) row[0] = row[1] = row[2] = 0;
    out->hessian[0][0] = 2;
    out->hessian[1][1] = -0.2 + 6 * r[1] * r[1];
    out->hessian[2][2] = 2;
    return true;
  };
  const double before = value();
  const DescentResult r = descend_newton(m, d, free, n, value, derivatives, {});
  EXPECT_TRUE(r.improved);
  EXPECT_LT(r.value, before);
}

// On the mean-ratio objective of a perturbed tet grid, Newton and steepest
// descent find the same local minimum for every interior node, Newton with
// fewer objective evaluations in all.
TEST(SmoothNodeDescent, NewtonAndSteepestDescentAgreeOnTheMeanRatioObjective) {
  Mesh m = testing::cube_grid(4, ElementType::Tetrahedron);
  const testing::BoxConstraints box(m);
  testing::perturb(m, box, 0.25, 0.3, 11);
  const SmoothingDomain d(m, box);
  TetPatch patch;
  DescentOptions o;
  o.max_steps = 60;
  o.min_decrease = 1e-12;
  int newton_evaluations = 0, steepest_evaluations = 0, compared = 0;
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
    if (box.motion(n) != NodeMotion::Free) continue;
    ASSERT_TRUE(patch.build(m, d, n));
    int* counter = nullptr;
    auto f = [&] {
      ++*counter;
      return patch.distortion(to_vec3(m.point(n)));
    };
    auto g = [&] { return patch.distortion_gradient(to_vec3(m.point(n))); };
    auto h = [&](NodeDerivatives* out) {
      return patch.distortion_derivatives(to_vec3(m.point(n)), &out->value, &out->gradient, out->hessian);
    };
    counter = &newton_evaluations;
    const DescentResult newton = descend_newton(m, d, box, n, f, h, o);
    counter = &steepest_evaluations;
    const DescentResult steepest = descend_with_gradient(m, d, box, n, f, g, o);
    EXPECT_NEAR(newton.value, steepest.value, 1e-6 * steepest.value) << n;
    EXPECT_LE(newton.value, steepest.value * (1 + 1e-9)) << n;
    ++compared;
  }
  EXPECT_GT(compared, 20);
  EXPECT_LT(newton_evaluations, steepest_evaluations);
}

}  // namespace
}  // namespace pam::smooth
