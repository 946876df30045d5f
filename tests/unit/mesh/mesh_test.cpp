#include "mesh/mesh.h"

#include <gtest/gtest.h>

#include "mesh/generated_meshes_test_support.h"

namespace pam {
namespace {

TEST(Mesh, ElementTypeNamesRoundTrip) {
  for (ElementType t : kAllElementTypes) {
    EXPECT_EQ(element_type_from_name(element_type_name(t)), t);
    EXPECT_EQ(element_type_from_name(element_type_plural(t)), t);
  }
  EXPECT_STREQ(element_type_name(ElementType::Hexahedron), "hexahedron");
  EXPECT_STREQ(element_type_plural(ElementType::Quadrilateral), "quadrilaterals");
  EXPECT_FALSE(element_type_from_name("pyramid").has_value());
  EXPECT_FALSE(element_type_from_name("").has_value());
}

TEST(Mesh, NodesAndDimensionPerType) {
  EXPECT_EQ(nodes_per_element(ElementType::Edge), 2);
  EXPECT_EQ(nodes_per_element(ElementType::Triangle), 3);
  EXPECT_EQ(nodes_per_element(ElementType::Quadrilateral), 4);
  EXPECT_EQ(nodes_per_element(ElementType::Tetrahedron), 4);
  EXPECT_EQ(nodes_per_element(ElementType::Hexahedron), 8);
  EXPECT_EQ(element_dimension(ElementType::Edge), 1);
  EXPECT_EQ(element_dimension(ElementType::Quadrilateral), 2);
  EXPECT_EQ(element_dimension(ElementType::Hexahedron), 3);
}

TEST(Mesh, BlocksStoreFlatConnectivityAndRefs) {
  Mesh m;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m.add_node(i, 2 * i, 3 * i, 10 + i), i);
  EXPECT_EQ(m.node_count(), 5u);
  EXPECT_EQ(m.point(3)[1], 6.0);
  EXPECT_EQ(m.node_refs[4], 14);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  EXPECT_EQ(tets.type, ElementType::Tetrahedron);
  const Index a[4] = {0, 1, 2, 3}, b[4] = {1, 2, 3, 4};
  tets.add(a, 7);
  tets.add(b, 8);
  EXPECT_EQ(tets.size(), 2u);
  EXPECT_EQ(tets.stride(), 4);
  EXPECT_EQ(tets.nodes.size(), 8u);
  EXPECT_EQ(tets.element(1)[0], 1);
  EXPECT_EQ(tets.refs[1], 8);
  tets.element(1)[0] = 0;
  EXPECT_EQ(tets.nodes[4], 0);
  tets.clear();
  EXPECT_TRUE(tets.empty());
  EXPECT_TRUE(tets.nodes.empty());
}

TEST(Mesh, CellOffsetsFollowBlockOrder) {
  const Mesh m = test::tet_grid(1, 1, 1);  // 12 edges, 12 triangles, 6 tets
  EXPECT_EQ(m.element_count(), 12u + 12u + 6u);
  EXPECT_EQ(m.cell_offset(ElementType::Edge), 0u);
  EXPECT_EQ(m.cell_offset(ElementType::Triangle), 12u);
  EXPECT_EQ(m.cell_offset(ElementType::Quadrilateral), 24u);
  EXPECT_EQ(m.cell_offset(ElementType::Tetrahedron), 24u);
  EXPECT_EQ(m.cell_offset(ElementType::Hexahedron), 30u);
}

TEST(Mesh, TopDimensionIsTheLargestNonEmptyBlock) {
  Mesh m;
  EXPECT_EQ(m.top_dimension(), 0);
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(0, 1, 0);
  const Index e[2] = {0, 1}, t[3] = {0, 1, 2};
  m.block(ElementType::Edge).add(e, 1);
  EXPECT_EQ(m.top_dimension(), 1);
  m.block(ElementType::Triangle).add(t, 1);
  EXPECT_EQ(m.top_dimension(), 2);
  EXPECT_EQ(test::hex_grid(1, 1, 1).top_dimension(), 3);
}

TEST(Mesh, DataArraysAreFoundAndReplacedByName) {
  Mesh m;
  EXPECT_EQ(m.find_point_data("size"), nullptr);
  m.set_point_data(DataArray{"size", 1, false, {1.0, 2.0}});
  m.set_point_data(DataArray{"other", 3, false, {}});
  m.set_point_data(DataArray{"size", 1, false, {5.0}});
  ASSERT_NE(m.find_point_data("size"), nullptr);
  EXPECT_EQ(m.point_data.size(), 2u);
  EXPECT_EQ(m.find_point_data("size")->values, (std::vector<double>{5.0}));
  m.set_cell_data(DataArray{"lineage", 1, true, {0, 1}});
  ASSERT_NE(m.find_cell_data("lineage"), nullptr);
  EXPECT_TRUE(m.find_cell_data("lineage")->integer);
  EXPECT_EQ(m.find_cell_data("size"), nullptr);
}

}  // namespace
}  // namespace pam
