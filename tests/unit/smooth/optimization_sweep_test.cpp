#include "smooth/optimization_sweep.h"

#include <gtest/gtest.h>

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::BoxConstraints;

struct GridCase {
  ElementType type;
  int n;
};

Mesh grid(const GridCase& c) {
  return element_dimension(c.type) == 3 ? testing::cube_grid(c.n, c.type) : testing::square_grid(c.n, c.type);
}

class SmoothOptimizationSweep : public ::testing::TestWithParam<GridCase> {};

TEST_P(SmoothOptimizationSweep, ImprovesTheWorstMeanRatioOfAPerturbedGrid) {
  Mesh m = grid(GetParam());
  const BoxConstraints box(m);
  testing::perturb(m, box, 1.0 / GetParam().n, 0.35, 2024);
  const SmoothingDomain d(m, box);
  const std::vector<double> start = m.coords;
  const double before = testing::worst_mean_ratio(m, d);
  ActiveNodes movable(std::vector<std::uint8_t>(m.node_count(), 1));
  const NodeColouring colouring = colour_nodes(m, d, std::vector<std::uint8_t>(m.node_count(), 1));
  for (int i = 0; i < 6; ++i) {
    const double worst = testing::worst_mean_ratio(m, d);
    optimization_sweep(m, d, box, movable, colouring);
    EXPECT_GE(testing::worst_mean_ratio(m, d), worst);  // monotone
  }
  const double after = testing::worst_mean_ratio(m, d);
  EXPECT_GT(after, before + 0.05) << element_type_name(GetParam().type);
  EXPECT_EQ(testing::inverted_count(m, d), 0u);
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
    EXPECT_TRUE(box.holds(n, m.point(n)));
    if (box.motion(n) == NodeMotion::Fixed) {
      for (int k = 0; k < 3; ++k) EXPECT_EQ(m.point(n)[k], start[3 * n + k]);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SmoothGrids, SmoothOptimizationSweep,
                         ::testing::Values(GridCase{ElementType::Tetrahedron, 4}, GridCase{ElementType::Hexahedron, 4},
                                           GridCase{ElementType::Triangle, 6},
                                           GridCase{ElementType::Quadrilateral, 6}));

TEST(SmoothOptimizationSweepSphere, SurfaceNodesStayOnTheSphere) {
  Mesh m = testing::sphere_mesh(4);
  const testing::SphereConstraints sphere({0});
  testing::perturb(m, sphere, 0.3, 0.3, 5);
  const SmoothingDomain d(m, sphere);
  const double before = testing::worst_mean_ratio(m, d);
  const Vec3 pinned = to_vec3(m.point(0));
  ActiveNodes movable(std::vector<std::uint8_t>(m.node_count(), 1));
  const NodeColouring colouring = colour_nodes(m, d, std::vector<std::uint8_t>(m.node_count(), 1));
  for (int i = 0; i < 5; ++i) optimization_sweep(m, d, sphere, movable, colouring);
  EXPECT_GT(testing::worst_mean_ratio(m, d), before);
  EXPECT_EQ(testing::inverted_count(m, d), 0u);
  EXPECT_EQ(to_vec3(m.point(0)), pinned);
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) EXPECT_NEAR(norm(to_vec3(m.point(n))), 1.0, 1e-14);
}

TEST(SmoothOptimizationSweepSphere, DistortionIsInfiniteForAnInvertedPatch) {
  Mesh m = testing::square_grid(2, ElementType::Quadrilateral);
  const FreeExceptListed free({});
  const SmoothingDomain d(m, free);
  const Index centre = testing::grid_node(2, 1, 1);
  EXPECT_NEAR(patch_distortion(m, d, centre), 4.0, 1e-12);  // four ideal squares, eta = 1 each
  m.point(centre)[0] = 1.5;
  EXPECT_TRUE(std::isinf(patch_distortion(m, d, centre)));
}

}  // namespace
}  // namespace pam::smooth

namespace pam::smooth {
namespace {

TEST(SmoothOptimizationSweepGradient, MatchesCentralDifferencesOfThePatch) {
  for (ElementType type : {ElementType::Tetrahedron, ElementType::Hexahedron}) {
    Mesh m = testing::cube_grid(2, type);
    const testing::BoxConstraints box(m);
    testing::perturb(m, box, 0.5, 0.25, 11);
    const SmoothingDomain d(m, box);
    const Index centre = testing::grid_node(2, 1, 1, 1);
    const Vec3 g = patch_distortion_gradient(m, d, centre);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const double keep = m.point(centre)[k];
      m.point(centre)[k] = keep + h;
      const double fp = patch_distortion(m, d, centre);
      m.point(centre)[k] = keep - h;
      const double fm = patch_distortion(m, d, centre);
      m.point(centre)[k] = keep;
      const double numeric = (fp - fm) / (2 * h);
      EXPECT_NEAR(g[k], numeric, 1e-5 * (1 + std::abs(numeric))) << element_type_name(type) << " axis " << k;
    }
  }
}

// The coloured sweep gives the same mesh on one thread and on four: the
// nodes of a colour share no element, so the order they move in, and the
// thread that moves them, cannot matter.
TEST(SmoothOptimizationSweepThreads, OneThreadOrFourGiveTheSameMesh) {
  // 17^3 nodes: the colours hold over a hundred active nodes each, enough
  // for the sweep to split them between threads (64 per thread at least).
  Mesh a = testing::cube_grid(16, ElementType::Tetrahedron);
  const BoxConstraints box(a);
  testing::perturb(a, box, 1.0 / 16, 0.35, 77);
  Mesh b = a;
  const SmoothingDomain da(a, box), db(b, box);
  const std::vector<std::uint8_t> all(a.node_count(), 1);
  const NodeColouring colouring = colour_nodes(a, da, all);
  ActiveNodes active_a(all), active_b(all);
  std::size_t moved = 0;
  for (int i = 0; i < 3; ++i) {
    moved += optimization_sweep(a, da, box, active_a, colouring, 1).nodes_moved;
    optimization_sweep(b, db, box, active_b, colouring, 4);
  }
  EXPECT_GT(moved, 100u);
  EXPECT_EQ(a.coords, b.coords);
}

}  // namespace
}  // namespace pam::smooth
