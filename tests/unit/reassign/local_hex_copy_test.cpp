#include "reassign/local_hex_copy.h"

#include <gtest/gtest.h>

#include "mesh/generated_meshes_test_support.h"
#include "reassign/reassign.h"

namespace pam {
namespace {

// A hex bar [0, 2] x [0, 1] x [0, 1] of 4 x 2 x 2 hexes on a box model, and
// the box made `sx` times as long.
struct HexBar {
  explicit HexBar(double sx)
      : old_design(box(1.0, "bar.mesh")), new_design(box(sx, "changed.mesh")), old_model(old_design),
        new_model(new_design) {}
  static DesignModel box(double sx, const std::string& name) {
    Mesh g = test::tet_grid(2, 1, 1, {.h = 1.0});
    for (std::size_t n = 0; n < g.node_count(); ++n) g.coords[3 * n] *= sx;
    return DesignModel::from_mesh(std::move(g), name);
  }
  DesignModel old_design, new_design;
  MeshModel old_model, new_model;
  Mesh old_mesh = test::hex_grid(4, 2, 2, {.h = 0.5});
};

TEST(LocalHexCopy, WhereTheUsualCopyIsAsGoodItIsKept) {
  // Three times as long, affinely: the usual copy's hexes are boxes, as the
  // local copy's are (its last layer stretched, every other hex in place).
  // Neither has a worse element, so the usual copy stays (its layers keep
  // their proportions; tests/e2e/pipeline.bats has the mapped L, where the
  // usual copy shears the corner and the local one is taken).
  const HexBar bar(3.0);
  ReassignReport usual, local;
  const Mesh spread = reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {}, &usual);
  const Mesh copy = reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {.local_hex = true}, &local);
  ASSERT_TRUE(local.local_copy.tried);
  EXPECT_FALSE(usual.local_copy.tried);
  EXPECT_EQ(local.local_copy.inverted, 0u);
  EXPECT_DOUBLE_EQ(local.local_copy.min_scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(local.local_copy.usual_min_scaled_jacobian, 1.0);
  EXPECT_FALSE(local.local_copy.kept);
  EXPECT_EQ(copy.coords, spread.coords);
  EXPECT_EQ(local.methods, usual.methods);
}

TEST(LocalHexCopy, APartPressedPastALayerKeepsTheUsualCopy) {
  // A fifth as long: the end face (x = 2 -> 0.4) would pass the nodes at
  // x = 0.5 .. 1.5 that the local copy keeps, so it inverts hexes and the
  // usual copy, which spreads the change, is the one given.
  const HexBar bar(0.2);
  ReassignReport usual, local;
  const Mesh spread = reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {}, &usual);
  const Mesh copy = reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {.local_hex = true}, &local);
  ASSERT_TRUE(local.local_copy.tried);
  EXPECT_FALSE(local.local_copy.kept);
  EXPECT_GT(local.local_copy.inverted, 0u);
  EXPECT_EQ(copy.coords, spread.coords);
  EXPECT_EQ(local.methods, usual.methods);
}

TEST(LocalHexCopy, ATetMeshIsNotTried) {
  const HexBar bar(3.0);
  const Mesh tets = test::tet_grid(4, 2, 2, {.h = 0.5});
  ReassignReport usual, local;
  const Mesh a = reassign_mesh(tets, bar.old_model, bar.new_model, DesignIdMap{}, {}, &usual);
  const Mesh b = reassign_mesh(tets, bar.old_model, bar.new_model, DesignIdMap{}, {.local_hex = true}, &local);
  EXPECT_FALSE(local.local_copy.tried);
  EXPECT_EQ(a.coords, b.coords);
  EXPECT_FALSE(reassign_detail::is_hexahedral(tets));
  EXPECT_TRUE(reassign_detail::is_hexahedral(bar.old_mesh));
}

}  // namespace
}  // namespace pam
