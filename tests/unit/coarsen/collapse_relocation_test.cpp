#include "coarsen/collapse_relocation.h"

#include <gtest/gtest.h>

#include "mesh/generated_meshes_test_support.h"

namespace pam::coarsen {
namespace {

// The steps coarsen takes on a collapse onto the midpoint (the cached
// cavity before, the new elements up to the first past the limits, every
// orientation first) decide as the whole figures with admits or improves
// do, on every collapse of a grid's edges, the survivor moved to the
// midpoint and to points past it (which turn tets over).
TEST(CollapseRelocation, TheEarlyStoppingStepsDecideAsTheWholeFigures) {
  const simplex::TetComplex c = simplex::TetComplex::from_mesh(test::tet_grid(3, 3, 3));
  TetFiguresCache cache;
  CavityFigures mesh;
  mesh.worst_radius_edge = 1.2;
  mesh.min_dihedral = 40;
  mesh.worst_triangle_radius_edge = 1;
  int admitted = 0, refused = 0, inverted = 0;
  std::vector<Index> star;
  KeptStar kept;
  for (const QualityBounds b : {QualityBounds{2.5, 10}, QualityBounds{1.0, 50}})
    for (Index t = 0; t < c.tet_slots(); ++t)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          if (i == j) continue;
          TetCollapse col;
          ASSERT_TRUE(tet_collapse(c, c.tet(t)[i], c.tet(t)[j], col));
          c.node_star(col.kept, star);
          kept_star(c, col, star, kept);
          const CavityFigures before = figures_before(c, col, kept), cached = figures_before(c, col, kept, cache);
          EXPECT_EQ(cached.worst_radius_edge, before.worst_radius_edge);
          EXPECT_EQ(cached.min_dihedral, before.min_dihedral);
          EXPECT_EQ(cached.worst_triangle_radius_edge, before.worst_triangle_radius_edge);
          const double* p = c.point(col.removed);
          const double* q = c.point(col.kept);
          for (const double s : {0.5, 1.5, 3.0}) {
            // The survivor at q + s (p - q): the midpoint, and beyond the removed node.
            const std::array<double, 3> at{q[0] + s * (p[0] - q[0]), q[1] + s * (p[1] - q[1]), q[2] + s * (p[2] - q[2])};
            const CavityFigures after = figures_after(c, col, kept, at);
            CavityFigures within;
            const bool a = figures_after_within(c, col, kept, at, admits_limits(before, b, mesh), within) &&
                           admits(before, within, b, mesh);
            EXPECT_EQ(a, admits(before, after, b, mesh));
            const bool m = figures_after_within(c, col, kept, at, improves_limits(before, b), within) &&
                           improves(before, within, b);
            EXPECT_EQ(m, improves(before, after, b));
            if (!after.valid) ++inverted;
            else (a ? admitted : refused) += 1;
          }
        }
  EXPECT_GT(admitted, 0);
  EXPECT_GT(refused, 0);
  EXPECT_GT(inverted, 0);
}

}  // namespace
}  // namespace pam::coarsen
