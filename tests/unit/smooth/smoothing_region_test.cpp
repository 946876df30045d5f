#include "smooth/smoothing_region.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

std::size_t count(const std::vector<std::uint8_t>& f) { return static_cast<std::size_t>(std::count(f.begin(), f.end(), 1)); }

TEST(SmoothSmoothingRegion, OneQuadGrowsByRings) {
  const Mesh m = testing::square_grid(7, ElementType::Quadrilateral);
  const SmoothingDomain d(m, FreeExceptListed({}));
  std::vector<std::uint8_t> seed(d.element_count(), 0);
  seed[3 * 7 + 3] = 1;  // the centre quad
  EXPECT_EQ(count(grow_by_layers(m, d, seed, 0)), 1u);
  EXPECT_EQ(count(grow_by_layers(m, d, seed, 1)), 9u);
  EXPECT_EQ(count(grow_by_layers(m, d, seed, 2)), 25u);
  EXPECT_EQ(count(grow_by_layers(m, d, seed, 9)), 49u);
  EXPECT_EQ(count(nodes_of_elements(m, d, seed)), 4u);
}

TEST(SmoothSmoothingRegion, BelowThresholdPicksTheElementsAroundADistortedNode) {
  Mesh m = testing::square_grid(7, ElementType::Quadrilateral);
  const SmoothingDomain d(m, FreeExceptListed({}));
  EXPECT_EQ(count(elements_below_mean_ratio(m, d, 0.999)), 0u);
  EXPECT_EQ(count(elements_below_mean_ratio(m, d, 1.001)), 49u);
  const Index moved = testing::grid_node(7, 4, 4);
  m.point(moved)[0] -= 0.05;
  m.point(moved)[1] -= 0.04;
  const std::vector<std::uint8_t> poor = elements_below_mean_ratio(m, d, 0.999);
  EXPECT_EQ(count(poor), 4u);
  for (std::size_t e = 0; e < poor.size(); ++e) {
    if (!poor[e]) continue;
    const ElementView v = d.view(m, e);
    EXPECT_TRUE(std::find(v.nodes, v.nodes + 4, moved) != v.nodes + 4);
  }
}

TEST(SmoothSmoothingRegion, InvertedElementsAreAlwaysPoor) {
  Mesh m = testing::square_grid(3, ElementType::Triangle);
  const FreeExceptListed free({});
  m.point(testing::grid_node(3, 1, 1))[0] = 2.5 / 3;  // past node (2, 1)
  const SmoothingDomain d(m, free);
  const std::vector<std::uint8_t> poor = elements_below_mean_ratio(m, d, -1.0);
  EXPECT_EQ(count(poor), testing::inverted_count(m, d));
  EXPECT_GT(count(poor), 0u);
}

TEST(SmoothSmoothingRegion, CellFlagsSkipLowerDimensionalCells) {
  Mesh m = testing::cube_grid(1, ElementType::Tetrahedron);
  const Index edge[2] = {0, 1};
  m.block(ElementType::Edge).add(edge, 1);
  const SmoothingDomain d(m, FreeExceptListed({}));
  std::vector<std::uint8_t> cells(m.element_count(), 0);
  cells[0] = 1;  // the edge
  cells[3] = 1;  // the third tet
  const std::vector<std::uint8_t> flags = domain_elements_from_cells(m, d, cells);
  EXPECT_EQ(count(flags), 1u);
  EXPECT_EQ(flags[2], 1);
  EXPECT_THROW(domain_elements_from_cells(m, d, std::vector<std::uint8_t>(3, 0)), pam::Error);
}

}  // namespace
}  // namespace pam::smooth
