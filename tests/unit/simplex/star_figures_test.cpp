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

TEST(StarFigures, WithinLimitsSaysWhatTheFullFiguresSay) {
  // Every free node of a displaced box, at home and moved part of the way
  // to a neighbour (some stars then not positive), against limits around
  // the star's own figures: within exactly when the full figures keep the
  // limits, and then the same figures.
  TetComplex c = TetComplex::from_mesh(test::displaced_box(4, 0.25, 3));
  QualityFloor floor = QualityFloor::of(c, 2.0);
  floor.min_dihedral += 3;  // some tets fail it
  const std::vector<std::uint8_t> free = c.free_nodes();
  std::vector<Index> star;
  int within_count = 0, outside_count = 0;
  for (Index v = 0; v < static_cast<Index>(free.size()); ++v) {
    if (!free[static_cast<std::size_t>(v)]) continue;
    c.node_star(v, star);
    double* x = c.coords.data() + 3 * static_cast<std::size_t>(v);
    const double home[3] = {x[0], x[1], x[2]};
    const Index* t = c.tet(star[0]);
    const Index w = t[0] != v ? t[0] : t[1];
    for (double f : {0.0, 0.3, 0.7, 1.2}) {
      for (int k = 0; k < 3; ++k) x[k] = home[k] + f * (c.point(w)[k] - home[k]);
      const StarFigures full = star_figures(c, star, &floor);
      for (double re : {1.0, 1.5, 3.0})
        for (double dmin : {0.0, 5.0, 15.0})
          for (std::int64_t failing : {0, 1, 3}) {
            const StarLimits lim{re * (full.positive ? full.worst_radius_edge : 1.0), dmin, failing};
            bool within = true;
            const StarFigures s = star_figures_within(c, star, floor, lim, &within);
            const bool keeps = full.positive && full.worst_radius_edge <= lim.max_radius_edge &&
                               full.min_dihedral >= lim.min_dihedral && full.failing <= lim.max_failing;
            ASSERT_EQ(within, keeps) << "node " << v << " f " << f;
            if (!within) {
              ++outside_count;
              continue;
            }
            ++within_count;
            EXPECT_EQ(s.failing, full.failing);
            EXPECT_EQ(s.shortfall, full.shortfall);
            EXPECT_EQ(s.min_dihedral, full.min_dihedral);
            EXPECT_EQ(s.worst_radius_edge, full.worst_radius_edge);
          }
    }
    for (int k = 0; k < 3; ++k) x[k] = home[k];
  }
  EXPECT_GT(within_count, 0);
  EXPECT_GT(outside_count, 0);
}

}  // namespace
}  // namespace pam::simplex
