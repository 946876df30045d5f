#include "hex/whisker_sheets.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "hex/hex_mesh.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

// The 3x3x3 block with each hex 2 long in x, 1 in y and z.
HexMesh stretched_block() {
  Mesh m = test::hex_grid(3, 3, 3);
  for (std::size_t n = 0; n < m.node_count(); ++n) m.coords[3 * n] *= 2;
  return hex_mesh_from(m, "block");
}

TEST(WhiskerSheets, ABlockOfThreeByThreeByThreeHasNineSheetsOfNineHexes) {
  const HexMesh h = hex_mesh_from(test::hex_grid(3, 3, 3), "block");
  const SheetSet s = whisker_sheets(h);
  ASSERT_EQ(s.sheets.size(), 9u);
  EXPECT_EQ(s.edges.ends.size(), 144u);
  for (const Sheet& sh : s.sheets) {
    EXPECT_EQ(sh.hexes.size(), 9u);
    EXPECT_EQ(sh.axis_edges.size(), 16u);
    EXPECT_FALSE(sh.self_intersecting);
    EXPECT_DOUBLE_EQ(sh.aspect_ratio, 1.0);  // cubes
  }
  // Every hex is in three different sheets, one per direction.
  for (const auto& t : s.sheet_of_hex) {
    EXPECT_NE(t[0], t[1]);
    EXPECT_NE(t[1], t[2]);
    EXPECT_NE(t[0], t[2]);
  }
}

TEST(WhiskerSheets, TheSheetsOfOneDirectionAreTheLayersAcrossIt) {
  const HexMesh h = hex_mesh_from(test::hex_grid(3, 3, 3), "block");
  const SheetSet s = whisker_sheets(h);
  // Hex (i, j, k) is hex i + 3 j + 9 k; its x sheet holds exactly the hexes with the same i.
  for (int e = 0; e < 27; ++e) {
    const Sheet& sh = s.sheets[s.sheet_of_hex[e][0]];
    for (const SheetHex& x : sh.hexes) {
      EXPECT_EQ(x.hex % 3, e % 3);
      EXPECT_EQ(x.direction, 0);
    }
  }
}

TEST(WhiskerSheets, AspectRatioIsEquationThreeOnAStretchedBlock) {
  // Axis x: (4 e_y + 4 e_z) / (2 * 4 e_x) = 8 / 16; axis y or z: (8 + 4) / 8.
  const HexMesh h = stretched_block();
  const SheetSet s = whisker_sheets(h);
  int along_x = 0;
  for (const Sheet& sh : s.sheets) {
    if (sh.hexes.front().direction == 0) {
      EXPECT_DOUBLE_EQ(sh.aspect_ratio, 0.5);
      ++along_x;
    } else {
      EXPECT_DOUBLE_EQ(sh.aspect_ratio, 1.5);
    }
  }
  EXPECT_EQ(along_x, 3);
}

TEST(WhiskerSheets, TouchedEntitiesOfACornerSheetIncludeItsFaceAndVertices) {
  const HexMesh h = hex_mesh_from(test::hex_grid(3, 3, 3), "block");
  const SheetSet s = whisker_sheets(h);
  const Sheet& first_x = s.sheets[s.sheet_of_hex[0][0]];  // the layer at x in [0, 1]
  const auto has = [&](NodeEntity e) {
    return std::find(first_x.entities.begin(), first_x.entities.end(), e) != first_x.entities.end();
  };
  EXPECT_TRUE(has({2, 1}));   // face x-
  EXPECT_TRUE(has({0, 1}));   // the corner at the origin
  EXPECT_FALSE(has({2, 2}));  // face x+ is two layers away
  EXPECT_TRUE(has({3, 1}));
}

TEST(WhiskerChords, ABlockOfThreeByThreeByThreeHasTwentySevenColumns) {
  const HexMesh h = hex_mesh_from(test::hex_grid(3, 3, 3), "block");
  const ChordSet c = whisker_chords(h);
  ASSERT_EQ(c.chords.size(), 27u);
  for (const Chord& ch : c.chords) EXPECT_EQ(ch.hexes.size(), 3u);
  // The column along x through hex 0 is hexes 0, 1, 2.
  EXPECT_EQ(c.chords[c.chord_of_hex[0][0]].hexes, (std::vector<Index>{0, 1, 2}));
}

TEST(HexMesh, AMeshWithTetsIsRefused) {
  const Mesh m = test::tet_grid(1, 1, 1);
  try {
    hex_mesh_from(m, "tets.mesh");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("tetrahedra"), std::string::npos);
  }
}

}  // namespace
}  // namespace pam::hex
