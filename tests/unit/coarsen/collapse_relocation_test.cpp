#include "coarsen/collapse_relocation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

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

// tets_after_within's figures for each tet, the filling's then kept.tets',
// are those the cache measures once the collapse is applied and the
// survivor moved to the midpoint (coarsen remembers them for those tets).
TEST(CollapseRelocation, EachTetsFiguresAreWhatTheCacheMeasuresAfterTheMove) {
  const simplex::TetComplex grid = simplex::TetComplex::from_mesh(test::tet_grid(3, 3, 3));
  CavityFigures limits;
  limits.worst_radius_edge = 1e30;
  limits.min_dihedral = 0;
  limits.worst_triangle_radius_edge = 1e30;
  int applied = 0;
  std::vector<Index> star;
  KeptStar kept;
  for (Index t = 0; t < grid.tet_slots(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        if (i == j) continue;
        simplex::TetComplex c = grid;
        TetCollapse col;
        ASSERT_TRUE(tet_collapse(c, c.tet(t)[i], c.tet(t)[j], col));
        c.node_star(col.kept, star);
        kept_star(c, col, star, kept);
        const double* p = c.point(col.removed);
        const double* q = c.point(col.kept);
        const std::array<double, 3> at{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2};
        CavityFigures out;
        std::vector<TetFiguresCache::Figures> each;
        if (!tets_after_within(c, col, kept, at, limits, out, &each)) continue;
        ASSERT_EQ(each.size(), col.filling.size() + kept.tets.size());
        std::vector<Index> created;
        if (!c.remove_node(col.removed, col.filling, col.new_triangles, col.old_triangles, col.new_edges, &created))
          continue;
        std::copy(at.begin(), at.end(), c.coords.begin() + 3 * static_cast<std::ptrdiff_t>(col.kept));
        std::vector<Index> tets = created;
        tets.insert(tets.end(), kept.tets.begin(), kept.tets.end());
        TetFiguresCache fresh;
        for (std::size_t k = 0; k < tets.size(); ++k) {
          const TetFiguresCache::Figures& m = fresh.of(c, tets[k]);
          EXPECT_EQ(m.positive, each[k].positive);
          EXPECT_EQ(m.radius_edge, each[k].radius_edge);
          EXPECT_EQ(m.min_dihedral, each[k].min_dihedral);
        }
        ++applied;
      }
  EXPECT_GT(applied, 50);
}

// tets_after_within with a tet to test first gives the answer, the figures
// and each tet's figures it gives without, whichever tet goes first, on the
// edges of a grid with a node pressed toward another (cavities that pass,
// fail on an orientation and fail on the limits).
TEST(CollapseRelocation, TheTetTestedFirstChangesNoAnswer) {
  Mesh m = test::tet_grid(3, 3, 3);
  m.coords[3 * 21 + 0] += 0.3;
  m.coords[3 * 21 + 2] -= 0.2;
  const simplex::TetComplex c = simplex::TetComplex::from_mesh(m);
  TetFiguresCache cache;
  CavityFigures mesh;
  mesh.worst_radius_edge = 1.2;
  mesh.min_dihedral = 40;
  int passed = 0, failed = 0;
  std::vector<Index> star;
  for (const QualityBounds b : {QualityBounds{2.5, 10}, QualityBounds{1.5, 30}})
    for (Index t = 0; t < c.tet_slots(); ++t)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          if (i == j) continue;
          TetCollapse col;
          ASSERT_TRUE(tet_collapse(c, c.tet(t)[i], c.tet(t)[j], col));
          c.node_star(col.kept, star);
          KeptStar ks;
          kept_star(c, col, star, ks);
          const CavityFigures limits = admits_limits(figures_before(c, col, ks, cache), b, mesh);
          const double* p = c.point(col.removed);
          const double* q = c.point(col.kept);
          const std::array<double, 3> at{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2};
          CavityFigures plain;
          std::vector<TetFiguresCache::Figures> plain_each;
          const bool answer = tets_after_within(c, col, ks, at, limits, plain, &plain_each);
          for (std::size_t first = 0; first < col.filling.size(); ++first) {
            CavityFigures hinted;
            std::vector<TetFiguresCache::Figures> each;
            ASSERT_EQ(tets_after_within(c, col, ks, at, limits, hinted, &each, first), answer);
            if (!answer) continue;
            EXPECT_EQ(hinted.worst_radius_edge, plain.worst_radius_edge);
            EXPECT_EQ(hinted.min_dihedral, plain.min_dihedral);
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
