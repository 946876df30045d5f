#include "transfer/tet_intersection.h"

#include <gtest/gtest.h>

#include <random>

#include "mesh/generated_meshes_test_support.h"

namespace pam::transfer {
namespace {

Tet tet_of(const Mesh& m, std::size_t e) {
  const Index* n = m.block(ElementType::Tetrahedron).element(e);
  return {to_vec3(m.point(n[0])), to_vec3(m.point(n[1])), to_vec3(m.point(n[2])), to_vec3(m.point(n[3]))};
}

TEST(TetIntersection, ATetWithItselfIsItsVolumeAndDisjointOnesShareNothing) {
  const Tet a{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  EXPECT_NEAR(tet_intersection_volume(a, a), 1.0 / 6, 1e-15);
  const Tet flipped{a[0], a[2], a[1], a[3]};  // the other orientation
  EXPECT_NEAR(tet_intersection_volume(a, flipped), 1.0 / 6, 1e-15);
  const Tet far{Vec3{2, 0, 0}, Vec3{3, 0, 0}, Vec3{2, 1, 0}, Vec3{2, 0, 1}};
  EXPECT_EQ(tet_intersection_volume(a, far), 0.0);
  // Half of the unit corner tet: cut by x <= 1/2 ... as a tet it is the corner tet scaled by 1/2.
  const Tet half{Vec3{0, 0, 0}, Vec3{0.5, 0, 0}, Vec3{0, 0.5, 0}, Vec3{0, 0, 0.5}};
  EXPECT_NEAR(tet_intersection_volume(a, half), 1.0 / 48, 1e-15);
}

// Any tet inside a tet grid: what it shares with the grid's tets sums to its volume.
TEST(TetIntersection, SharesWithATilingSumToTheVolume) {
  const Mesh grid = test::tet_grid(3, 3, 3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.2, 2.8);
  for (int trial = 0; trial < 20; ++trial) {
    Tet t{};
    for (Vec3& p : t) p = {u(rng), u(rng), u(rng)};
    double sum = 0;
    for (std::size_t e = 0; e < grid.block(ElementType::Tetrahedron).size(); ++e)
      sum += tet_intersection_volume(t, tet_of(grid, e));
    EXPECT_NEAR(sum, tet_volume(t), 1e-13 * std::max(1.0, tet_volume(t))) << trial;
  }
}

}  // namespace
}  // namespace pam::transfer
