#include "smooth/active_nodes.h"

#include <gtest/gtest.h>

#include "smooth/laplacian_sweep.h"
#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::grid_node;

TEST(SmoothActiveNodes, MovesWakeThePatchOfMovableNodesOnly) {
  const Mesh m = testing::square_grid(4, ElementType::Quadrilateral);
  const SmoothingDomain d(m, FreeExceptListed({}));
  std::vector<std::uint8_t> movable(m.node_count(), 1);
  movable[grid_node(4, 3, 3)] = 0;
  ActiveNodes a(movable);
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) a.settle(n);
  EXPECT_FALSE(a.any());
  a.wake_patch(m, d, grid_node(4, 2, 2));
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) {
      const bool in_patch = i >= 1 && i <= 3 && j >= 1 && j <= 3;  // includes the quads' diagonal nodes
      EXPECT_EQ(a.is_active(grid_node(4, i, j)), in_patch && !(i == 3 && j == 3)) << i << "," << j;
    }
  a.wake_all();
  EXPECT_TRUE(a.is_active(0));
  EXPECT_FALSE(a.is_active(grid_node(4, 3, 3)));
}

// Skipping settled nodes must not change what a sweep does: compare with
// sweeps that visit every node every time.
TEST(SmoothActiveNodes, SkippingSettledNodesChangesNothing) {
  Mesh a = testing::cube_grid(5, ElementType::Hexahedron);
  const testing::BoxConstraints box(a);
  testing::perturb(a, box, 0.2, 0.45, 1);
  Mesh b = a;
  const SmoothingDomain d(a, box);
  const std::vector<std::uint8_t> movable(a.node_count(), 1);
  ActiveNodes kept(movable);
  for (int s = 0; s < 12; ++s) {
    ActiveNodes everyone(movable);
    laplacian_sweep(a, d, box, everyone, 0.5, LaplacianAcceptance::ImproveWorst);
    laplacian_sweep(b, d, box, kept, 0.5, LaplacianAcceptance::ImproveWorst);
    ASSERT_EQ(a.coords, b.coords) << "sweep " << s;
  }
}

}  // namespace
}  // namespace pam::smooth
