#include "hex/sheet_auto.h"

#include <gtest/gtest.h>

#include "hex/hex_validity.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

HexMesh block_scaled_in_x(double sx) {
  Mesh m = test::hex_grid(3, 3, 3);
  for (std::size_t n = 0; n < m.node_count(); ++n) m.coords[3 * n] *= sx;
  return hex_mesh_from(m, "block");
}

TEST(SheetAuto, SplitPartsBringTheLayersNearOne) {
  const AutoOptions o;  // [0.6, 2]
  EXPECT_EQ(split_parts(0.55, o), 2);
  EXPECT_EQ(split_parts(0.4, o), 3);  // 2.5 rounds up
  EXPECT_EQ(split_parts(0.2, o), 5);
  EXPECT_EQ(split_parts(0.59, AutoOptions{1.1, 0.6, 10}), 2);  // never fewer than two
  EXPECT_EQ(split_parts(0.3, AutoOptions{1.0, 0.6, 10}), 3);
  EXPECT_EQ(split_parts(0.3, AutoOptions{0.8, 0.5, 10}), 2);   // three would pass max_ar
  EXPECT_EQ(split_parts(0.001, o), 64);  // at most 64 parts
  EXPECT_EQ(split_parts(0.0, o), 64);
}

TEST(SheetAuto, AStretchedBlockHasItsLongLayersSplit) {
  HexMesh h = block_scaled_in_x(3);  // x sheets at AR 1/3
  const AutoResult r = auto_sheets(h, nullptr, AutoOptions{});
  ASSERT_EQ(r.operations.size(), 3u);
  for (const SheetOperation& op : r.operations) {
    EXPECT_EQ(op.kind, "split");
    EXPECT_EQ(op.parts, 3);
    EXPECT_EQ(op.refusal, Refusal::None);
    EXPECT_NEAR(op.aspect_ratio_after, 1.0, 1e-12);
  }
  EXPECT_TRUE(r.within_bounds());
  EXPECT_EQ(h.hexes.size(), 81u);
}

TEST(SheetAuto, APressedBlockLosesLayersUntilTheLastIsTheWholeThickness) {
  HexMesh h = block_scaled_in_x(0.3);  // x sheets at AR 10/3
  const AutoResult r = auto_sheets(h, nullptr, AutoOptions{});
  ASSERT_EQ(r.operations.size(), 2u);
  EXPECT_EQ(r.operations[0].kind, "remove");
  EXPECT_EQ(r.operations[1].kind, "remove");
  EXPECT_TRUE(r.within_bounds());
  EXPECT_EQ(h.hexes.size(), 9u);
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  // Tighter bounds: the last layer cannot go, and the driver says why.
  const AutoResult tight = auto_sheets(h, nullptr, AutoOptions{1.05, 0.6, 10});
  ASSERT_EQ(tight.operations.size(), 1u);
  EXPECT_EQ(tight.operations[0].refusal, Refusal::OppositeBoundaryFaces);
  ASSERT_EQ(tight.left.size(), 1u);
  EXPECT_EQ(tight.left[0].why, tight.operations[0].reason);
}

TEST(SheetAuto, ChangedHexesAreTheNewOnesAndThoseWithMovedNodes) {
  HexMesh h = block_scaled_in_x(3);
  std::vector<double> input;
  for (const Vec3& p : h.points) input.insert(input.end(), p.begin(), p.end());
  EXPECT_EQ(changed_hexes(h, input), std::vector<std::uint8_t>(27, 0));
  h.points[21][1] += 0.01;  // node (1, 1, 1): eight hexes
  const std::vector<std::uint8_t> c = changed_hexes(h, input);
  EXPECT_EQ(std::count(c.begin(), c.end(), 1), 8);
}

}  // namespace
}  // namespace pam::hex
