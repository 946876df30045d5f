#include "packing/packing_check.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/generated_meshes_test_support.h"

namespace pam::packing {
namespace {

TEST(PackingCheck, AnEquilateralTriangleIsAGapExactlyWhenABallOfTheSpacingFitsAtItsCentre) {
  // Side L, spacing g everywhere: R = L / sqrt 3, a gap when R > (1 + beta) g / 2.
  const double L = 1.0;
  const Vec3 a{0, 0, 0}, b{L, 0, 0}, c{L / 2, L * std::sqrt(3.0) / 2, 0};
  const double R = L / std::sqrt(3.0);
  for (double g : {0.5, 0.6, 1.0}) {
    for (double beta : {0.25, 0.5, 1.0}) {
      const double ratio = triangle_gap_ratio(a, b, c, g, g, g, beta);
      EXPECT_NEAR(ratio, R / ((1 + beta) * g / 2), 1e-12);
    }
  }
  // The largest of the nodes' radii counts: one big ball closes the gap.
  EXPECT_LT(triangle_gap_ratio(a, b, c, 0.2, 0.2, 2.0, 1.0), triangle_gap_ratio(a, b, c, 0.2, 0.2, 0.2, 1.0));
}

TEST(PackingCheck, ARegularTetIsAGapPastTheSameBound) {
  const Vec3 a{1, 1, 1}, b{1, -1, -1}, c{-1, 1, -1}, d{-1, -1, 1};  // edge 2 sqrt 2, R sqrt 3
  const double g[4] = {1, 1, 1, 1};
  EXPECT_NEAR(tet_gap_ratio(a, b, c, d, g, 1.0), std::sqrt(3.0) / 1.0, 1e-12);
}

TEST(PackingCheck, AStretchedGridHasGapsAndASquashedOneOverlaps) {
  const Mesh grid = test::triangle_grid(6, 6);
  // The grid's own spacing 1 (its side): every triangle has R = sqrt(2)/2 < 1: no gap at beta 1.
  const std::vector<double> one(grid.node_count(), 1.0);
  const PackingCheck same = check_packing(grid, one, {});
  EXPECT_EQ(same.simplices, 72);
  EXPECT_EQ(same.gaps, 0);
  EXPECT_EQ(same.overlaps, 0);
  EXPECT_NEAR(same.beta_reached, std::sqrt(2.0) - 1, 1e-12);

  Mesh stretched = grid;
  for (std::size_t n = 0; n < stretched.node_count(); ++n) stretched.coords[3 * n + 1] *= 2;
  const PackingCheck s = check_packing(stretched, one, {});
  EXPECT_EQ(s.gaps, 72);  // R = sqrt(5)/2 > 1
  EXPECT_EQ(s.overlaps, 0);

  Mesh squashed = grid;
  for (std::size_t n = 0; n < squashed.node_count(); ++n) squashed.coords[3 * n + 1] *= 0.5;
  const PackingCheck q = check_packing(squashed, one, {});
  EXPECT_EQ(q.gaps, 0);
  EXPECT_EQ(q.overlaps, 6 * 7);  // the vertical edges, 0.5 < 1/sqrt 2
  // Measured against the original, an edge as long as it was there is no
  // overlap: only what got shorter than 1/sqrt 2 of its original length.
  const PackingCheck against = check_packing(squashed, one, {}, &grid);
  EXPECT_EQ(against.overlaps, 6 * 7);
  const PackingCheck unchanged = check_packing(grid, std::vector<double>(grid.node_count(), 3.0), {}, &grid);
  EXPECT_EQ(unchanged.overlaps, 0);
}

}  // namespace
}  // namespace pam::packing
