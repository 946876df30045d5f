#include "hex/sheet_removal.h"

#include <gtest/gtest.h>

#include "hex/hex_validity.h"
#include "hex/sheet_split.h"
#include "mesh/generated_meshes_test_support.h"
#include "quality/hex_quad_metrics.h"

namespace pam::hex {
namespace {

double total_volume(const HexMesh& h) {
  double v = 0;
  for (const auto& hex : h.hexes) {
    const double* p[8];
    for (int i = 0; i < 8; ++i) p[i] = h.points[hex[i]].data();
    v += hex_metrics(p).volume;
  }
  return v;
}

std::size_t live_nodes(const HexMesh& h) { return std::count(h.alive.begin(), h.alive.end(), 1); }

TEST(SheetRemoval, TheMiddleLayerOfABlockGoesAndTheBlockStaysWhole) {
  HexMesh h = hex_mesh_from(test::hex_grid(3, 3, 3), "block");
  const SheetSet s = whisker_sheets(h);
  const int middle_x = s.sheet_of_hex[1][0];  // hex 1 is (1, 0, 0)
  const RemovalResult r = remove_sheet(h, s, middle_x, nullptr);
  ASSERT_EQ(r.refusal, Refusal::None) << r.reason;
  EXPECT_EQ(h.hexes.size(), 18u);
  EXPECT_EQ(live_nodes(h), 48u);
  EXPECT_EQ(h.quads.size(), 54u - 12u);  // the layer's boundary quads along the axis
  EXPECT_EQ(h.edges.size(), 36u - 4u);   // the four box edges' segments along the axis
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  EXPECT_GT(min_scaled_jacobian(h), 0.99);  // the merged nodes at the midpoints: boxes 1.5 x 1 x 1
  EXPECT_NEAR(total_volume(h), 27.0, 1e-12);
  EXPECT_EQ(whisker_sheets(h).sheets.size(), 8u);
}

TEST(SheetRemoval, AnOuterLayerMergesOntoTheBoundary) {
  HexMesh h = hex_mesh_from(test::hex_grid(3, 3, 3), "block");
  const SheetSet s = whisker_sheets(h);
  const RemovalResult r = remove_sheet(h, s, s.sheet_of_hex[0][0], nullptr);
  ASSERT_EQ(r.refusal, Refusal::None) << r.reason;
  // The x- face nodes stay where they were: the node at x = 1 merged onto them.
  for (std::size_t n = 0; n < h.node_count(); ++n)
    if (h.alive[n] && h.entities[n].dim < 3) {
      EXPECT_NE(h.points[n][0], 1.0) << n;
    }
  EXPECT_NEAR(total_volume(h), 27.0, 1e-12);
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
}

TEST(SheetRemoval, ALayerAsThickAsTheModelIsRefused) {
  // One hex thick in x: each hex of the x sheet has both x faces on the boundary.
  HexMesh h = hex_mesh_from(test::hex_grid(1, 3, 3), "slab");
  const SheetSet s = whisker_sheets(h);
  const HexMesh before = h;
  const RemovalResult r = remove_sheet(h, s, s.sheet_of_hex[0][0], nullptr);
  EXPECT_EQ(r.refusal, Refusal::OppositeBoundaryFaces);
  EXPECT_NE(r.reason.find("both faces across the sheet's axis on the boundary"), std::string::npos);
  EXPECT_EQ(h.hexes, before.hexes);  // unchanged
}

TEST(SheetRemoval, ASheetThatDoesNotExistIsRefused) {
  HexMesh h = hex_mesh_from(test::hex_grid(3, 3, 3), "block");
  const SheetSet s = whisker_sheets(h);
  EXPECT_EQ(remove_sheet(h, s, 9, nullptr).refusal, Refusal::NoSuchSheet);
  EXPECT_EQ(remove_sheet(h, s, -1, nullptr).refusal, Refusal::NoSuchSheet);
}

TEST(SheetRemoval, NodesOnTwoFacesNeitherBoundingTheOtherAreNotMerged) {
  // Volume 2 for the hexes with x >= 1, and interface quads (face 7) at x = 1:
  // the x sheet in [0, 1] joins face x- (1) to face 7.
  Mesh m = test::hex_grid(3, 3, 3);
  ElementBlock& hexes = m.block(ElementType::Hexahedron);
  for (std::size_t e = 0; e < hexes.size(); ++e)
    if (e % 3 != 0) hexes.refs[e] = 2;
  for (std::size_t e = 0; e < hexes.size(); e += 3) {
    const Index* v = hexes.element(e);
    const Index q[4] = {v[1], v[2], v[6], v[5]};
    m.block(ElementType::Quadrilateral).add(q, 7);
  }
  HexMesh h = hex_mesh_from(m, "two volumes");
  const SheetSet s = whisker_sheets(h);
  const RemovalResult r = remove_sheet(h, s, s.sheet_of_hex[0][0], nullptr);
  EXPECT_EQ(r.refusal, Refusal::DifferentEntities);
  EXPECT_NE(r.reason.find("face 7"), std::string::npos) << r.reason;
  // The next layer, from face 7 into volume 2, may go.
  EXPECT_EQ(remove_sheet(h, s, s.sheet_of_hex[1][0], nullptr).refusal, Refusal::None);
}

// Figure 14 on the 3x3x3 block: (a) to (b) one sheet removed, (a) to (c) one split.
TEST(SheetOperations, FigureFourteenOnAThreeByThreeByThreeBlock) {
  HexMesh h = hex_mesh_from(test::hex_grid(3, 3, 3), "block");
  SheetSet s = whisker_sheets(h);
  ASSERT_EQ(remove_sheet(h, s, s.sheet_of_hex[13][1], nullptr).refusal, Refusal::None);  // the middle y layer
  EXPECT_EQ(h.hexes.size(), 18u);
  s = whisker_sheets(h);
  const int z_sheet = s.sheet_of_hex[0][2];
  EXPECT_EQ(s.sheets[z_sheet].hexes.size(), 6u);  // 3 x 2 hexes after the removal
  const SplitResult r = split_sheet(h, s, z_sheet, 2, nullptr);
  ASSERT_EQ(r.refusal, Refusal::None) << r.reason;
  EXPECT_EQ(h.hexes.size(), 24u);
  EXPECT_EQ(live_nodes(h), 48u + 12u);  // one node on each of the 4 x 3 axis edges
  EXPECT_EQ(whisker_sheets(h).sheets.size(), 9u);
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  EXPECT_GT(min_scaled_jacobian(h), 0.99);
  EXPECT_NEAR(total_volume(h), 27.0, 1e-12);
}

}  // namespace
}  // namespace pam::hex
