#include "simplex/star_figures.h"

#include <gtest/gtest.h>

#include "simplex/simplex_test_support.h"

namespace pam::simplex {
namespace {

TEST(StarFigures, ShortfallIsZeroExactlyWhenTheFloorAdmits) {
  QualityFloor f;
  f.min_dihedral = 10;
  f.min_mean_ratio = 0.3;
  f.max_radius_edge = 2;
  TetFigures m;
  m.radius_edge = 1.5;
  m.min_dihedral = 12;
  m.max_dihedral = 100;
  m.mean_ratio = 0.5;
  m.scaled_jacobian = 0.5;
  EXPECT_EQ(floor_shortfall(f, m), 0);
  m.min_dihedral = 5;  // half the bound
  EXPECT_NEAR(floor_shortfall(f, m), 0.5, 1e-12);
  m.mean_ratio = 0.15;  // half again
  EXPECT_NEAR(floor_shortfall(f, m), 1.0, 1e-12);
}

TEST(StarFigures, ANodeDraggedThroughItsStarMakesItNotPositive) {
  TetComplex c = TetComplex::from_mesh(test::displaced_box(3, 0.1, 1));
  const std::vector<std::uint8_t> free = c.free_nodes();
  Index v = 0;
  while (!free[static_cast<std::size_t>(v)]) ++v;
  std::vector<Index> star;
  c.node_star(v, star);
  const QualityFloor floor = QualityFloor::of(c, 2.0);
  const StarFigures before = star_figures(c, star, &floor);
  EXPECT_TRUE(before.positive);
  EXPECT_EQ(before.failing, 0);  // the input is its own floor
  EXPECT_GT(before.min_dihedral, 0);
  EXPECT_LT(before.min_dihedral, 180);
  c.coords[3 * static_cast<std::size_t>(v)] += 5;  // far outside its star
  EXPECT_FALSE(star_figures(c, star, &floor).positive);
}

}  // namespace
}  // namespace pam::simplex
