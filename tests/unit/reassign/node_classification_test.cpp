#include "reassign/node_classification.h"

#include <gtest/gtest.h>

#include "mesh/generated_meshes_test_support.h"

namespace pam {
namespace {

TEST(ReassignNodeClassification, LowestDimensionalEntityWins) {
  const Mesh m = test::tet_grid(2, 2, 2);
  const std::vector<EntityKey> e = node_entities(m);
  ASSERT_EQ(e.size(), m.node_count());
  std::array<int, 4> count{};
  for (const EntityKey& k : e) ++count[static_cast<std::size_t>(k.dim)];
  EXPECT_EQ(count[0], 8);       // corners
  EXPECT_EQ(count[1], 12);      // one node inside each box edge
  EXPECT_EQ(count[2], 6);       // one inside each face
  EXPECT_EQ(count[3], 1);       // the centre
  EXPECT_EQ(e[0], (EntityKey{0, 1}));
  EXPECT_EQ(e[13], (EntityKey{3, 1}));  // centre of the 3 x 3 x 3 lattice
}

TEST(ReassignNodeClassification, WithoutEdgeElementsTheLowerFaceIdWins) {
  const Mesh m = test::tet_grid(2, 2, 2, {.edges = false, .corners = false});
  const std::vector<EntityKey> e = node_entities(m);
  EXPECT_EQ(e[1], (EntityKey{2, 3}));  // (1, 0, 0): on faces y- (3) and z- (5)
  EXPECT_EQ(e[0], (EntityKey{2, 1}));  // the origin: faces 1, 3, 5
}

TEST(ReassignNodeClassification, ANodeOfNoElementIsUnclassified) {
  Mesh m = test::tet_grid(1, 1, 1);
  m.add_node(5, 5, 5);
  EXPECT_EQ(node_entities(m).back().dim, -1);
}

}  // namespace
}  // namespace pam
