#include "coarsen/collapse_qualities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "mesh/generated_meshes_test_support.h"

namespace pam::coarsen {
namespace {

CavityFigures figures(double radius_edge, double min_dihedral, double triangle_radius_edge = 0) {
  CavityFigures f;
  f.worst_radius_edge = radius_edge;
  f.min_dihedral = min_dihedral;
  f.worst_triangle_radius_edge = triangle_radius_edge;
  return f;
}

TEST(CollapseQualities, AGoodCavityMayGoUpToTheBoundsAndNoFurther) {
  const QualityBounds b{2.5, 10};
  const CavityFigures mesh = figures(7, 3, 4);
  EXPECT_TRUE(admits(figures(1, 30), figures(2.5, 10), b, mesh));
  EXPECT_FALSE(admits(figures(1, 30), figures(2.6, 30), b, mesh));
  EXPECT_FALSE(admits(figures(1, 30), figures(1, 9.9), b, mesh));
  EXPECT_FALSE(admits(figures(1, 30, 1), figures(1, 30, 2.6), b, mesh));
}

TEST(CollapseQualities, ACavityPastTheBoundsGetsNoWorseThanItselfOrTheMesh) {
  const QualityBounds b{2.5, 10};
  const CavityFigures mesh = figures(7, 3, 4);
  // Its own worst 4 and the mesh's 7: up to 7.
  EXPECT_TRUE(admits(figures(4, 30), figures(7, 30), b, mesh));
  EXPECT_FALSE(admits(figures(4, 30), figures(7.1, 30), b, mesh));
  // Worse than the mesh already: up to its own.
  EXPECT_TRUE(admits(figures(8, 30), figures(8, 30), b, mesh));
  // Dihedral past D: down to min(own, mesh's).
  EXPECT_TRUE(admits(figures(1, 6), figures(1, 3), b, mesh));
  EXPECT_FALSE(admits(figures(1, 6), figures(1, 2.9), b, mesh));
}

TEST(CollapseQualities, TheQualityPassTakesOnlyACollapseThatMendsAFailedFigure) {
  const QualityBounds b{2.5, 10};
  // A sliver's cavity: its smallest dihedral must rise, no other figure
  // past what it was or the bound.
  EXPECT_TRUE(improves(figures(4, 3), figures(4, 3.5), b));
  EXPECT_FALSE(improves(figures(4, 3), figures(4, 3), b));
  EXPECT_FALSE(improves(figures(4, 3), figures(4.1, 20), b));
  EXPECT_TRUE(improves(figures(2, 3), figures(2.5, 20), b));
  EXPECT_FALSE(improves(figures(2, 3, 1), figures(2, 20, 2.6), b));
  // A long circumradius: the worst radius-edge must fall.
  EXPECT_TRUE(improves(figures(4, 20), figures(3, 15), b));
  EXPECT_FALSE(improves(figures(4, 20), figures(3, 9), b));
  // A cavity within the bounds has nothing to mend.
  EXPECT_FALSE(improves(figures(2, 20), figures(1.5, 30), b));
  CavityFigures inverted = figures(1, 30);
  inverted.valid = false;
  EXPECT_FALSE(improves(figures(4, 3), inverted, b));
}

TEST(CollapseQualities, AnInvertedCavityIsNeverAdmitted) {
  CavityFigures after = figures(1, 30);
  after.valid = false;
  EXPECT_FALSE(admits(figures(1, 30), after, {2.5, 10}, figures(7, 3)));
}

TEST(CollapseQualities, FiguresOfARealCollapseAndAnInvertingOne) {
  const simplex::TetComplex c = simplex::TetComplex::from_mesh(test::tet_grid(2, 2, 2));
  auto at = [&](double x, double y, double z) {
    for (Index v = 0; v < c.node_count(); ++v)
      if (c.point(v)[0] == x && c.point(v)[1] == y && c.point(v)[2] == z) return v;
    return kNoIndex;
  };
  TetCollapse col;
  ASSERT_TRUE(tet_collapse(c, at(1, 1, 1), at(1, 1, 0), col));
  const CavityFigures before = figures_before(c, col), after = figures_after(c, col);
  EXPECT_TRUE(before.valid);
  // The centre of a grid onto a face's centre: the tets on the far side
  // stretch, none inverts.
  EXPECT_TRUE(after.valid);
  EXPECT_GE(after.worst_radius_edge, before.worst_radius_edge);
  // An edge node onto the centre: the tet (1,0,0) (1,0,1) (2,0,1) (2,1,1)
  // gets its apex on the plane z = 1 of its opposite face, flat (the
  // filling is still built; the figures say it is not valid).
  ASSERT_TRUE(tet_collapse(c, at(1, 0, 0), at(1, 1, 1), col));
  EXPECT_FALSE(figures_after(c, col).valid);
}

// The steps that stop early (positive filling, limits, figures within them)
// decide as figures_after with admits or improves do, and the per-tet cache
// gives figures_before's figures, on every collapse of a grid's edges.
TEST(CollapseQualities, TheEarlyStoppingStepsDecideAsTheWholeFigures) {
  const simplex::TetComplex c = simplex::TetComplex::from_mesh(test::tet_grid(3, 3, 3));
  TetFiguresCache cache;
  const CavityFigures mesh = figures(1.2, 40, 1);
  int admitted = 0, refused = 0, inverted = 0;
  for (const QualityBounds b : {QualityBounds{2.5, 10}, QualityBounds{1.0, 50}})
    for (Index t = 0; t < c.tet_slots(); ++t)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          if (i == j) continue;
          TetCollapse col;
          ASSERT_TRUE(tet_collapse(c, c.tet(t)[i], c.tet(t)[j], col));
          const CavityFigures before = figures_before(c, col), cached = figures_before(c, col, cache);
          EXPECT_EQ(cached.worst_radius_edge, before.worst_radius_edge);
          EXPECT_EQ(cached.min_dihedral, before.min_dihedral);
          EXPECT_EQ(cached.worst_triangle_radius_edge, before.worst_triangle_radius_edge);
          const CavityFigures after = figures_after(c, col);
          EXPECT_EQ(filling_positive(c, col), after.valid);
          if (!after.valid) {
            ++inverted;
            continue;
          }
          CavityFigures within;
          const bool a = figures_after_within(c, col, admits_limits(before, b, mesh), within) &&
                         admits(before, within, b, mesh);
          EXPECT_EQ(a, admits(before, after, b, mesh));
          const bool m = figures_after_within(c, col, improves_limits(before, b), within) && improves(before, within, b);
          EXPECT_EQ(m, improves(before, after, b));
          (a ? admitted : refused) += 1;
        }
  EXPECT_GT(admitted, 0);
  EXPECT_GT(refused, 0);
  EXPECT_GT(inverted, 0);
}

// The figures figures_after_within gives each new tet are those the cache
// measures for the tet the collapse makes (coarsen remembers them for it):
// every admitted collapse of a grid's edges, applied to a copy.
TEST(CollapseQualities, EachNewTetsFiguresAreWhatTheCacheMeasures) {
  const simplex::TetComplex grid = simplex::TetComplex::from_mesh(test::tet_grid(3, 3, 3));
  const QualityBounds b{2.5, 10};
  const CavityFigures mesh = figures(1.2, 40, 1);
  int applied = 0;
  for (Index t = 0; t < grid.tet_slots(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        if (i == j) continue;
        simplex::TetComplex c = grid;
        TetCollapse col;
        ASSERT_TRUE(tet_collapse(c, c.tet(t)[i], c.tet(t)[j], col));
        if (!filling_positive(c, col)) continue;
        const CavityFigures before = figures_before(c, col);
        CavityFigures within;
        std::vector<TetFiguresCache::Figures> each;
        if (!figures_after_within(c, col, admits_limits(before, b, mesh), within, &each)) continue;
        ASSERT_EQ(each.size(), col.filling.size());
        std::vector<Index> created;
        if (!c.remove_node(col.removed, col.filling, col.new_triangles, col.old_triangles, col.new_edges, &created))
          continue;
        ASSERT_EQ(created.size(), each.size());
        TetFiguresCache fresh;
        for (std::size_t k = 0; k < created.size(); ++k) {
          const TetFiguresCache::Figures& m = fresh.of(c, created[k]);
          EXPECT_EQ(m.positive, each[k].positive);
          EXPECT_EQ(m.radius_edge, each[k].radius_edge);
          EXPECT_EQ(m.min_dihedral, each[k].min_dihedral);
        }
        ++applied;
      }
  EXPECT_GT(applied, 50);
}

// figures_after_within with a tet to measure first gives the answer, the
// figures and each tet's figures it gives without, whichever tet goes first,
// on every collapse of a grid with a node pressed toward another.
TEST(CollapseQualities, TheTetMeasuredFirstChangesNoAnswer) {
  Mesh m = test::tet_grid(3, 3, 3);
  m.coords[3 * 21 + 0] += 0.3;
  m.coords[3 * 21 + 2] -= 0.2;
  const simplex::TetComplex c = simplex::TetComplex::from_mesh(m);
  const CavityFigures mesh = figures(1.2, 40, 1);
  int passed = 0, failed = 0;
  for (const QualityBounds b : {QualityBounds{2.5, 10}, QualityBounds{1.5, 30}})
    for (Index t = 0; t < c.tet_slots(); ++t)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          if (i == j) continue;
          TetCollapse col;
          ASSERT_TRUE(tet_collapse(c, c.tet(t)[i], c.tet(t)[j], col));
          if (!filling_positive(c, col)) continue;
          const CavityFigures limits = admits_limits(figures_before(c, col), b, mesh);
          CavityFigures plain;
          std::vector<TetFiguresCache::Figures> plain_each;
          const bool answer = figures_after_within(c, col, limits, plain, &plain_each);
          for (std::size_t first = 0; first < col.filling.size(); ++first) {
            CavityFigures hinted;
            std::vector<TetFiguresCache::Figures> each;
            std::size_t refused = 0;
            ASSERT_EQ(figures_after_within(c, col, limits, hinted, &each, &refused, first), answer);
            if (!answer) {
              EXPECT_LE(refused, col.filling.size());
              continue;
            }
            EXPECT_EQ(hinted.worst_radius_edge, plain.worst_radius_edge);
            EXPECT_EQ(hinted.min_dihedral, plain.min_dihedral);
            EXPECT_EQ(hinted.worst_triangle_radius_edge, plain.worst_triangle_radius_edge);
            ASSERT_EQ(each.size(), plain_each.size());
            for (std::size_t k = 0; k < each.size(); ++k) {
              EXPECT_EQ(each[k].radius_edge, plain_each[k].radius_edge);
              EXPECT_EQ(each[k].min_dihedral, plain_each[k].min_dihedral);
            }
          }
          (answer ? passed : failed) += 1;
        }
  EXPECT_GT(passed, 0);
  EXPECT_GT(failed, 0);
}

}  // namespace
}  // namespace pam::coarsen
