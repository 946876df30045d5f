#include "smooth/untangling_sweep.h"

#include <gtest/gtest.h>

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::BoxConstraints;
using testing::grid_node;

// Pushes interior nodes past a neighbour so that several elements invert.
void tangle(Mesh& m, int n, int dimension) {
  const double h = 1.0 / n;
  if (dimension == 3) {
    m.point(grid_node(n, 1, 1, 1))[0] += 1.6 * h;
    m.point(grid_node(n, 2, 2, 2))[1] -= 1.4 * h;
  } else {
    m.point(grid_node(n, 1, 1))[0] += 1.6 * h;
    m.point(grid_node(n, 3, 2))[1] -= 1.5 * h;
  }
}

class SmoothUntanglingSweep : public ::testing::TestWithParam<ElementType> {};

TEST_P(SmoothUntanglingSweep, UntanglesAGrid) {
  const ElementType type = GetParam();
  const int n = 4;
  Mesh m = element_dimension(type) == 3 ? testing::cube_grid(n, type) : testing::square_grid(n, type);
  const BoxConstraints box(m);
  tangle(m, n, element_dimension(type));
  const SmoothingDomain d(m, box);
  std::size_t inverted = testing::inverted_count(m, d);
  ASSERT_GT(inverted, 0u);
  ActiveNodes movable(std::vector<std::uint8_t>(m.node_count(), 1));
  for (int i = 0; i < 30 && inverted > 0; ++i) {
    untangling_sweep(m, d, box, movable);
    const std::size_t now = testing::inverted_count(m, d);
    EXPECT_LE(now, inverted);  // never rises
    inverted = now;
  }
  EXPECT_EQ(inverted, 0u) << element_type_name(type);
  for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v) EXPECT_TRUE(box.holds(v, m.point(v)));
}

INSTANTIATE_TEST_SUITE_P(SmoothGrids, SmoothUntanglingSweep,
                         ::testing::Values(ElementType::Tetrahedron, ElementType::Hexahedron, ElementType::Triangle,
                                           ElementType::Quadrilateral));

TEST(SmoothUntanglingSweepObjective, ZeroOnlyWhenEveryCornerClearsBeta) {
  Mesh m = testing::square_grid(2, ElementType::Quadrilateral);
  const FreeExceptListed free({});
  const SmoothingDomain d(m, free);
  const Index centre = grid_node(2, 1, 1);
  EXPECT_EQ(patch_tangle(m, d, centre, 0.1), 0.0);   // corner dets are 0.25
  EXPECT_GT(patch_tangle(m, d, centre, 0.3), 0.0);
  m.point(centre)[0] = 1.5;
  EXPECT_GT(patch_tangle(m, d, centre, 0.0), 0.0);
}

TEST(SmoothUntanglingSweepObjective, ValidPatchesAreNotVisited) {
  Mesh m = testing::square_grid(3, ElementType::Triangle);
  const BoxConstraints box(m);
  testing::perturb(m, box, 1.0 / 3, 0.3, 9);
  const std::vector<double> before = m.coords;
  const SmoothingDomain d(m, box);
  ActiveNodes active(std::vector<std::uint8_t>(m.node_count(), 1));
  const SweepResult r = untangling_sweep(m, d, box, active);
  EXPECT_EQ(r.nodes_moved, 0u);
  EXPECT_EQ(m.coords, before);
}

}  // namespace
}  // namespace pam::smooth
