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

// What coarsen shares between the two directions of an edge: with the
// survivor at the same point, the tets' step decides the same way and gives
// the same tet figures, whichever end is removed (its limits from the old
// tets alone), on every edge of a grid with a node pressed toward another.
TEST(CollapseRelocation, TheTetsStepIsTheSameInBothDirections) {
  Mesh m = test::tet_grid(3, 3, 3);
  // Press one inner node most of the way toward a neighbour, so that some
  // cavities fail and others pass.
  m.coords[3 * 21 + 0] += 0.3;
  m.coords[3 * 21 + 2] -= 0.2;
  const simplex::TetComplex c = simplex::TetComplex::from_mesh(m);
  TetFiguresCache cache;
  CavityFigures mesh;
  mesh.worst_radius_edge = 1.2;
  mesh.min_dihedral = 40;
  int passed = 0, failed = 0;
  std::vector<Index> star;
  const auto step = [&](Index removed, Index kept, const std::array<double, 3>& at, const QualityBounds& b,
                        CavityFigures& out) {
    TetCollapse col;
    EXPECT_TRUE(tet_collapse(c, removed, kept, col));
    c.node_star(kept, star);
    KeptStar ks;
    kept_star(c, col, star, ks);
    const CavityFigures before = figures_before(c, col, ks, cache);
    return tets_after_within(c, col, ks, at, admits_limits(before, b, mesh), out);
  };
  for (const QualityBounds b : {QualityBounds{2.5, 10}, QualityBounds{1.5, 30}})
    for (Index t = 0; t < c.tet_slots(); ++t)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const Index x = c.tet(t)[i], y = c.tet(t)[j];
          const double* p = c.point(x);
          const double* q = c.point(y);
          const std::array<double, 3> at{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2};
          CavityFigures one, other;
          const bool a = step(x, y, at, b, one);
          EXPECT_EQ(a, step(y, x, at, b, other));
          if (a) {
            EXPECT_EQ(one.worst_radius_edge, other.worst_radius_edge);
            EXPECT_EQ(one.min_dihedral, other.min_dihedral);
          }
          (a ? passed : failed) += 1;
        }
  EXPECT_GT(passed, 0);
  EXPECT_GT(failed, 0);
}

}  // namespace
}  // namespace pam::coarsen
