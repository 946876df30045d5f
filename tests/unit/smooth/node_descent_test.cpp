#include "smooth/node_descent.h"

#include <gtest/gtest.h>

#include <cmath>

#include "smooth/node_patch.h"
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

}  // namespace
}  // namespace pam::smooth
