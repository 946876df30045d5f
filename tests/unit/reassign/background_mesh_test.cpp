#include "reassign/background_mesh.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pam {
namespace {

TEST(ReassignBackgroundMesh, VolumeWeightsReproduceTheInteriorNodes) {
  // The eight corners of a unit cube as boundary, two points inside.
  std::vector<double> coords;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) coords.insert(coords.end(), {double(i), double(j), double(k)});
  coords.insert(coords.end(), {0.3, 0.6, 0.2, 0.9, 0.1, 0.5});
  const VolumeBackground bg = volume_background(coords, {0, 1, 2, 3, 4, 5, 6, 7}, {8, 9});
  EXPECT_GE(bg.tets.size(), 5u);
  ASSERT_EQ(bg.placements.size(), 2u);
  for (const BarycentricPlacement& p : bg.placements) {
    double sum = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_LT(p.of[k], 8);
      EXPECT_GE(p.weights[k], -1e-12);
      sum += p.weights[k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    const auto x = placed_point(p, coords);
    for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(x[d], coords[3 * static_cast<std::size_t>(p.node) + d], 1e-14);
  }
}

TEST(ReassignBackgroundMesh, PlacementsKeepTheGivenOrderWhateverTheWalk) {
  // A 3x3x3 grid of boundary corners and interior nodes in a scattered
  // order: some on facets and edges of the triangulation (the grid's
  // planes), some strictly inside a tet. Each placement is that of its node,
  // in the order given, and reproduces it; a node strictly inside a tet
  // gets the weights it gets when located alone.
  std::vector<double> coords;
  std::vector<Index> boundary;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        boundary.push_back(static_cast<Index>(coords.size() / 3));
        coords.insert(coords.end(), {double(i), double(j), double(k)});
      }
  const std::vector<std::array<double, 3>> inside = {{1.7, 0.2, 1.9}, {0.5, 0.5, 0.5}, {1.31, 1.77, 0.13},
                                                     {0.2, 1.9, 1.6}, {1.5, 1.5, 1.5}, {0.5, 1.0, 1.0},
                                                     {1.93, 0.61, 0.37}, {1.0, 1.5, 0.25}, {0.1, 0.11, 1.85}};
  std::vector<Index> interior;
  for (const auto& p : inside) {
    interior.push_back(static_cast<Index>(coords.size() / 3));
    coords.insert(coords.end(), p.begin(), p.end());
  }
  const VolumeBackground bg = volume_background(coords, boundary, interior);
  ASSERT_EQ(bg.placements.size(), interior.size());
  for (std::size_t k = 0; k < interior.size(); ++k) {
    const BarycentricPlacement& p = bg.placements[k];
    EXPECT_EQ(p.node, interior[k]);
    double sum = 0;
    bool on_boundary = false;
    for (std::size_t c = 0; c < 4; ++c) {
      EXPECT_GE(p.weights[c], -1e-12);
      on_boundary = on_boundary || p.weights[c] == 0;
      sum += p.weights[c];
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    const auto x = placed_point(p, coords);
    for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(x[d], inside[k][d], 1e-14);
    if (on_boundary) continue;
    const BarycentricPlacement alone = volume_background(coords, boundary, {interior[k]}).placements.front();
    EXPECT_EQ(alone.of, p.of) << "node " << k;
    EXPECT_EQ(alone.weights, p.weights) << "node " << k;
  }
}

TEST(ReassignBackgroundMesh, CoplanarBoundaryIsBadInput) {
  const std::vector<double> coords = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0.5, 0.5, 0};
  EXPECT_THROW(volume_background(coords, {0, 1, 2, 3}, {4}), Error);
}

TEST(ReassignBackgroundMesh, TriangleWeightsInsideAndOutsideTheHull) {
  const std::vector<std::array<double, 2>> boundary = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Index> boundary_nodes = {10, 11, 12, 13};
  const std::vector<std::array<double, 2>> inner = {{0.5, 1.5}, {2.5, 1.0}};
  const auto placements = triangle_background(boundary, boundary_nodes, inner, {20, 21});
  ASSERT_EQ(placements.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const BarycentricPlacement& p = placements[i];
    EXPECT_EQ(p.node, 20 + static_cast<Index>(i));
    EXPECT_EQ(p.of[3], kNoIndex);
    double x = 0, y = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t local = static_cast<std::size_t>(p.of[k] - 10);
      x += p.weights[k] * boundary[local][0];
      y += p.weights[k] * boundary[local][1];
    }
    EXPECT_NEAR(x, inner[i][0], 1e-14);
    EXPECT_NEAR(y, inner[i][1], 1e-14);
  }
  // Outside the hull: extrapolated, so one weight is negative.
  const auto& out = placements[1].weights;
  EXPECT_LT(std::min({out[0], out[1], out[2]}), 0.0);
}

TEST(ReassignBackgroundMesh, CollinearFaceBoundaryIsBadInput) {
  EXPECT_THROW(triangle_background({{0, 0}, {1, 0}, {2, 0}}, {0, 1, 2}, {{0.5, 0}}, {3}), Error);
}

}  // namespace
}  // namespace pam
