#include "hex/hex_lineage.h"

#include <gtest/gtest.h>

#include "hex/sheet_removal.h"
#include "hex/sheet_split.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

TEST(HexLineage, ARemovalThenASplitAccountForEveryNodeAndElement) {
  const Mesh input = test::hex_grid(3, 3, 3);
  HexMesh h = hex_mesh_from(input, "block");
  SheetSet s = whisker_sheets(h);
  ASSERT_EQ(remove_sheet(h, s, 3, nullptr).refusal, Refusal::None);  // the middle x layer
  s = whisker_sheets(h);
  ASSERT_EQ(split_sheet(h, s, s.sheet_of_hex[0][2], 2, nullptr).refusal, Refusal::None);
  std::vector<Index> old_to_new;
  const Mesh output = to_mesh(h, &old_to_new);
  const lineage::Lineage l = sheet_lineage(input, h, old_to_new, nullptr);
  EXPECT_EQ(lineage::inconsistency(l), "");
  EXPECT_EQ(lineage::mismatch(l, input, output), "");
  const lineage::LineageCounts c = lineage::counts(l);
  EXPECT_EQ(c.nodes[static_cast<int>(lineage::NodeFate::Merged)], 16);
  EXPECT_EQ(c.nodes[static_cast<int>(lineage::NodeFate::Inserted)], 12);
  EXPECT_EQ(c.nodes[static_cast<int>(lineage::NodeFate::Moved)], 16);  // the survivors, at the midpoints
  // Each merged pair keeps its lower id, the node at x = 1: the layer x in
  // [0, 1] keeps its nodes (moved), the layer x in [2, 3] has the merged ones
  // renamed (created); of the first layer's 9 hexes, the 3 of the split
  // bottom layer are new.
  std::size_t hexes_kept = 0;
  const std::size_t offset = output.cell_offset(ElementType::Hexahedron);
  for (std::size_t e = offset; e < l.element_source.size(); ++e) hexes_kept += l.element_source[e] != kNoIndex;
  EXPECT_EQ(hexes_kept, 6u);
  // An inserted node is the midpoint mix of its edge's two input nodes.
  for (const lineage::InsertedNode& n : l.inserted) {
    ASSERT_EQ(n.from.size(), 2u);
    EXPECT_DOUBLE_EQ(n.weights[0], 0.5);
  }
}

}  // namespace
}  // namespace pam::hex
