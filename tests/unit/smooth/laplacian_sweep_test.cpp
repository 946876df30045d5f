#include "smooth/laplacian_sweep.h"

#include <gtest/gtest.h>

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::BoxConstraints;

ActiveNodes all(const Mesh& m) { return ActiveNodes(std::vector<std::uint8_t>(m.node_count(), 1)); }

TEST(SmoothLaplacianSweep, RestoresAPerturbedQuadGridTowardsSquares) {
  Mesh m = testing::square_grid(6, ElementType::Quadrilateral);
  const BoxConstraints box(m);
  testing::perturb(m, box, 1.0 / 6, 0.4, 7);
  const SmoothingDomain d(m, box);
  const double before = testing::worst_mean_ratio(m, d);
  ActiveNodes active = all(m);
  for (int i = 0; i < 20; ++i) laplacian_sweep(m, d, box, active, 1.0, LaplacianAcceptance::KeepValid);
  EXPECT_GT(testing::worst_mean_ratio(m, d), before);
  EXPECT_GT(testing::worst_mean_ratio(m, d), 0.9);
  EXPECT_EQ(testing::inverted_count(m, d), 0u);
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) EXPECT_TRUE(box.holds(n, m.point(n)));
}

TEST(SmoothLaplacianSweep, SmartLaplacianNeverLowersAPatchWorst) {
  Mesh m = testing::cube_grid(4, ElementType::Tetrahedron);
  const BoxConstraints box(m);
  testing::perturb(m, box, 0.25, 0.3, 11);
  const SmoothingDomain d(m, box);
  double worst = testing::worst_mean_ratio(m, d);
  ActiveNodes active = all(m);
  for (int i = 0; i < 5; ++i) {
    const SweepResult r = laplacian_sweep(m, d, box, active, 0.5, LaplacianAcceptance::ImproveWorst);
    const double now = testing::worst_mean_ratio(m, d);
    EXPECT_GE(now, worst);
    worst = now;
    if (r.nodes_moved == 0) break;
  }
  EXPECT_EQ(testing::inverted_count(m, d), 0u);
}

TEST(SmoothLaplacianSweep, RefusesAMoveThatWouldInvert) {
  // A dart-shaped (non-convex) ring of triangles around node 0: the
  // centroid of its neighbours lies outside the kernel, so moving there
  // would invert an element; plain Laplacian must leave the node.
  Mesh m;
  m.dimension = 2;
  m.add_node(0.1, 0, 0);   // 0: the node
  m.add_node(-1, -1, 0);   // 1
  m.add_node(1, 0, 0);     // 2: tip of the dart
  m.add_node(-1, 1, 0);    // 3
  m.add_node(0, 0, 0);     // 4: the notch
  for (const auto& t : {std::array<Index, 3>{0, 2, 3}, std::array<Index, 3>{0, 3, 4}, std::array<Index, 3>{0, 4, 1},
                        std::array<Index, 3>{0, 1, 2}})
    m.block(ElementType::Triangle).add(t.data(), 1);
  std::vector<std::uint8_t> fixed = {0, 1, 1, 1, 1};
  const FreeExceptListed c(fixed);
  const SmoothingDomain d(m, c);
  ASSERT_EQ(testing::inverted_count(m, d), 0u);
  ActiveNodes active({1, 0, 0, 0, 0});
  const SweepResult r = laplacian_sweep(m, d, c, active, 1.0, LaplacianAcceptance::KeepValid);
  EXPECT_EQ(r.nodes_moved, 0u);
  EXPECT_EQ(m.point(0)[0], 0.1);
  EXPECT_EQ(testing::inverted_count(m, d), 0u);
}

TEST(SmoothLaplacianSweep, OnlyFlaggedNodesMove) {
  Mesh m = testing::square_grid(4, ElementType::Triangle);
  const BoxConstraints box(m);
  testing::perturb(m, box, 0.25, 0.3, 3);
  const std::vector<double> before = m.coords;
  std::vector<std::uint8_t> movable(m.node_count(), 0);
  movable[testing::grid_node(4, 2, 2)] = 1;
  const SmoothingDomain d(m, box);
  ActiveNodes active(movable);
  laplacian_sweep(m, d, box, active, 1.0, LaplacianAcceptance::KeepValid);
  for (std::size_t n = 0; n < m.node_count(); ++n)
    if (!movable[n]) {
      for (int k = 0; k < 3; ++k) EXPECT_EQ(m.coords[3 * n + k], before[3 * n + k]);
    }
}

}  // namespace
}  // namespace pam::smooth
