#include "transfer/tet_intersection.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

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

namespace pam::transfer {
namespace {

// Planes through each other's vertices, edges and faces exactly (hex
// splits, structured meshes): a unit cube split into six tets around one
// diagonal against the same cube split around another; and a flat box
// spanning two cubes (a hex made where a sheet was removed and its
// neighbour split) against the cubes' splits: every tet shares its whole
// volume with the other split.
TEST(TetIntersection, DegenerateContactsBetweenSplitsKeepEveryVolume) {
  const std::array<std::array<int, 4>, 6> around{
      {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}};
  auto split = [&](const std::array<Vec3, 8>& c) {
    std::vector<Tet> out;
    for (const auto& s : around) out.push_back({c[static_cast<std::size_t>(s[0])], c[static_cast<std::size_t>(s[1])],
                                                c[static_cast<std::size_t>(s[2])], c[static_cast<std::size_t>(s[3])]});
    return out;
  };
  auto box = [](double x0, double x1, double y0, double y1, double z0, double z1) {
    return std::array<Vec3, 8>{Vec3{x0, y0, z0}, Vec3{x1, y0, z0}, Vec3{x1, y1, z0}, Vec3{x0, y1, z0},
                               Vec3{x0, y0, z1}, Vec3{x1, y0, z1}, Vec3{x1, y1, z1}, Vec3{x0, y1, z1}};
  };
  const std::array<Vec3, 8> cube = box(0, 1, 0, 1, 0, 1);
  // The same cube numbered from another corner: its diagonal is 1-7.
  const std::array<Vec3, 8> turned{cube[1], cube[2], cube[3], cube[0], cube[5], cube[6], cube[7], cube[4]};
  for (const Tet& t : split(cube)) {
    double sum = 0;
    for (const Tet& o : split(turned)) sum += tet_intersection_volume(t, o);
    EXPECT_NEAR(sum, tet_volume(t), 1e-14);
  }
  std::vector<Tet> two = split(box(0, 1, 1, 2, 0, 1));
  for (const Tet& t : split(box(0, 1, 2, 3, 0, 1))) two.push_back(t);
  for (const Tet& t : split(box(0, 1, 1, 3, 1.0 / 3, 2.0 / 3))) {
    double sum = 0;
    for (const Tet& o : two) sum += tet_intersection_volume(t, o);
    EXPECT_NEAR(sum, tet_volume(t), 1e-14);
  }
}

}  // namespace
}  // namespace pam::transfer
