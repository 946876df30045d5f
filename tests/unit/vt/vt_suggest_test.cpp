#include "vt/vt_suggest.h"

#include <gtest/gtest.h>

#include "model/box_geometry.h"
#include "vt/mesh_model.h"

namespace pam {
namespace {

// A 4 x 2 x 1 box whose top carries a strip 0.25 wide at x in [2, 2.25]
// (face 8) between two top faces 6 and 7: a sliver face.
int strip_top(int axis, int side, double u, double) {
  if (axis == 2 && side == 1) return u < 0.5 ? 6 : u < 0.5625 ? 8 : 7;
  return 1 + 2 * axis + side;
}

TEST(VtSuggest, NarrowStripMergesWithBothNeighboursAndTheEdgesChain) {
  DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 16, strip_top), "strip");
  ASSERT_NEAR(m.face_width(8), 0.25, 1e-12);
  Suggestion s = suggest_virtual_topology(m, 1.0);
  ASSERT_EQ(s.vt.suppressed.size() >= 1, true);
  EXPECT_EQ(s.vt.suppressed[0].dim, 2);
  EXPECT_EQ(s.vt.suppressed[0].id, 8);
  EXPECT_NEAR(s.vt.suppressed[0].size, 0.25, 1e-12);
  ASSERT_FALSE(s.vt.entities.empty());
  EXPECT_EQ(s.vt.entities[0].dim, 2);
  EXPECT_EQ(s.vt.entities[0].of, (std::vector<int>{6, 7, 8}));
  // The result is the plain box again: 8 vertices, 12 edges, 6 faces.
  MeshModel mm(m, s.vt, "suggested");
  EXPECT_EQ(mm.ids(0).size(), 8u);
  EXPECT_EQ(mm.ids(1).size(), 12u);
  EXPECT_EQ(mm.ids(2).size(), 6u);
  EXPECT_TRUE(s.short_edges_left.empty());
  // The strip's two short sides (0.25 < 1) were chained into composite edges.
  int short_edges = 0;
  for (const auto& sf : s.vt.suppressed) short_edges += sf.dim == 1;
  EXPECT_EQ(short_edges, 2);
}

TEST(VtSuggest, NothingBelowTheMeshSizeMeansNoEntities) {
  DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "box");
  Suggestion s = suggest_virtual_topology(m, 0.5);
  EXPECT_TRUE(s.vt.entities.empty());
  EXPECT_TRUE(s.vt.suppressed.empty());
  EXPECT_DOUBLE_EQ(s.vt.mesh_size, 0.5);
}

}  // namespace
}  // namespace pam
