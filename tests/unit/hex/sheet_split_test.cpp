#include "hex/sheet_split.h"

#include <gtest/gtest.h>

#include <set>

#include "hex/hex_validity.h"
#include "hex/sheet_aspect_ratio.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

TEST(SheetSplit, AStretchedLayerCutInThreeHasThreeTimesItsAspectRatio) {
  Mesh m = test::hex_grid(3, 3, 3);
  for (std::size_t n = 0; n < m.node_count(); ++n) m.coords[3 * n] *= 3;  // hexes 3 x 1 x 1
  HexMesh h = hex_mesh_from(m, "block");
  SheetSet s = whisker_sheets(h);
  const int sheet = s.sheet_of_hex[0][0];
  EXPECT_NEAR(s.sheets[sheet].aspect_ratio, 1.0 / 3.0, 1e-15);
  const SplitResult r = split_sheet(h, s, sheet, 3, nullptr);
  ASSERT_EQ(r.refusal, Refusal::None) << r.reason;
  EXPECT_NEAR(r.aspect_ratio_after, 1.0, 1e-12);
  EXPECT_EQ(h.hexes.size(), 27u + 18u);
  EXPECT_EQ(r.nodes_added, 32u);  // two on each of the 16 axis edges
  EXPECT_EQ(h.quads.size(), 54u + 2u * 12u);
  EXPECT_EQ(h.edges.size(), 36u + 2u * 4u);
  s = whisker_sheets(h);
  EXPECT_EQ(s.sheets.size(), 11u);
  // The new nodes lie on the entity of their edge: on a box edge along x, on a
  // face along y or z, or inside.
  std::set<int> dims;
  for (std::size_t n = 64; n < h.node_count(); ++n) dims.insert(h.entities[n].dim);
  EXPECT_EQ(dims, (std::set<int>{1, 2, 3}));
  for (std::size_t n = 64; n < h.node_count(); ++n) {
    if (h.entities[n].dim == 1) {  // the box edges along x: refs 1 + (y > 0) + 2 (z > 0)
      EXPECT_EQ(h.entities[n].id, 1 + (h.points[n][1] > 0) + 2 * (h.points[n][2] > 0));
    }
    // Inserted nodes are the mix of their edge's two ends.
    EXPECT_EQ(h.origins[n].nodes.size(), 2u);
    EXPECT_NEAR(h.origins[n].weights[0] + h.origins[n].weights[1], 1.0, 1e-15);
  }
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  EXPECT_GT(min_scaled_jacobian(h), 0.99);
}

TEST(SheetSplit, EverySheetOfABlockCanBeSplit) {
  const HexMesh base = hex_mesh_from(test::hex_grid(3, 2, 1), "block");
  const SheetSet s = whisker_sheets(base);
  for (const Sheet& sh : s.sheets) {
    HexMesh h = base;
    const SplitResult r = split_sheet(h, s, sh.id, 2, nullptr);
    ASSERT_EQ(r.refusal, Refusal::None) << sh.id << ": " << r.reason;
    EXPECT_EQ(h.hexes.size(), base.hexes.size() + sh.hexes.size());
    EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  }
}

}  // namespace
}  // namespace pam::hex
