#include "smooth/node_entities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/error.h"

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::grid_node;
using testing::unit_square_model;

TEST(SmoothNodeEntities, FileClassificationIsKept) {
  const DesignModel design = unit_square_model();
  const MeshModel model(design);
  Mesh m = testing::square_grid(2, ElementType::Quadrilateral);
  m.corners = {grid_node(2, 0, 0), grid_node(2, 2, 0), grid_node(2, 2, 2), grid_node(2, 0, 2)};
  m.node_refs[grid_node(2, 0, 0)] = 1;
  m.node_refs[grid_node(2, 2, 0)] = 2;
  m.node_refs[grid_node(2, 2, 2)] = 3;
  m.node_refs[grid_node(2, 0, 2)] = 4;
  const Index bottom[2][2] = {{grid_node(2, 0, 0), grid_node(2, 1, 0)}, {grid_node(2, 1, 0), grid_node(2, 2, 0)}};
  for (const auto& e : bottom) m.block(ElementType::Edge).add(e, 1);
  const NodeEntities n = node_entities(m, node_classification(m), model);
  EXPECT_EQ(n.entities[grid_node(2, 0, 0)], (EntityKey{0, 1}));
  EXPECT_EQ(n.entities[grid_node(2, 1, 0)], (EntityKey{1, 1}));
  EXPECT_EQ(n.entities[grid_node(2, 1, 1)], (EntityKey{2, 1}));
  // The other sides have no edge elements: their middle nodes are on the
  // border but classified on the face, so they are pinned.
  EXPECT_EQ(n.entities[grid_node(2, 2, 1)].dim, -1);
  EXPECT_EQ(n.pinned_boundary, 3u);
  EXPECT_EQ(n.matched_derived, 0u);
}

TEST(SmoothNodeEntities, DerivedEdgesAreMatchedToTheNearestModelEdge) {
  const DesignModel design = unit_square_model();
  const MeshModel model(design);
  Mesh m = testing::square_grid(2, ElementType::Quadrilateral);
  const Classification c = node_classification(m);
  ASSERT_TRUE(c.edges_derived);
  const NodeEntities n = node_entities(m, c, model);
  EXPECT_EQ(n.entities[grid_node(2, 1, 0)], (EntityKey{1, 1}));
  EXPECT_EQ(n.entities[grid_node(2, 2, 1)], (EntityKey{1, 2}));
  EXPECT_EQ(n.entities[grid_node(2, 1, 2)], (EntityKey{1, 3}));
  EXPECT_EQ(n.entities[grid_node(2, 0, 1)], (EntityKey{1, 4}));
  EXPECT_EQ(n.entities[grid_node(2, 1, 1)], (EntityKey{2, 1}));
  EXPECT_GE(n.matched_derived, 4u);
}

TEST(SmoothNodeEntities, VolumeMeshWithoutBoundaryTrianglesPinsItsBoundary) {
  const DesignModel design = unit_square_model();
  const MeshModel model(design);
  const Mesh m = testing::cube_grid(2, ElementType::Tetrahedron);
  const NodeEntities n = node_entities(m, node_classification(m), model);
  EXPECT_EQ(n.pinned_boundary, 26u);
  EXPECT_EQ(n.entities[grid_node(2, 1, 1, 1)], (EntityKey{3, 1}));
}

TEST(SmoothNodeEntities, InterfaceBetweenVolumesIsPinnedWithoutTriangles) {
  const DesignModel design = unit_square_model();
  const MeshModel model(design);
  Mesh m = testing::cube_grid(4, ElementType::Hexahedron);
  // Volume 2 is the upper half: the nodes of the plane z = 0.5 are on the interface.
  ElementBlock& hexes = m.block(ElementType::Hexahedron);
  for (std::size_t e = 0; e < hexes.size(); ++e)
    if (m.point(hexes.element(e)[0])[2] >= 0.5) hexes.refs[e] = 2;
  const NodeEntities n = node_entities(m, node_classification(m), model);
  EXPECT_EQ(n.entities[grid_node(4, 2, 2, 2)].dim, -1);  // interface node
  EXPECT_EQ(n.entities[grid_node(4, 2, 2, 1)].dim, 3);   // inside volume 1
  // The classification puts the 25 nodes of the plane z = 0.5 on both
  // volumes (conflicts); the other 5^3 - 3^3 - 16 outer nodes are boundary.
  EXPECT_EQ(n.pinned_conflicts, 25u);
  EXPECT_EQ(n.pinned_boundary, 98u - 16u);
}

TEST(SmoothNodeEntities, InterfaceBetweenTetVolumesIsPinnedLikeTheHexOne) {
  // The same split as above in Kuhn tets: the interface and the boundary
  // are made of triangle sides, met under their lowest node.
  const DesignModel design = unit_square_model();
  const MeshModel model(design);
  Mesh m = testing::cube_grid(4, ElementType::Tetrahedron);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    double z = 0;
    for (int k = 0; k < 4; ++k) z += 0.25 * m.point(tets.element(e)[k])[2];
    if (z >= 0.5) tets.refs[e] = 2;
  }
  const NodeEntities n = node_entities(m, node_classification(m), model);
  EXPECT_EQ(n.entities[grid_node(4, 2, 2, 2)].dim, -1);
  EXPECT_EQ(n.entities[grid_node(4, 2, 2, 1)].dim, 3);
  EXPECT_EQ(n.entities[grid_node(4, 2, 2, 3)].dim, 3);
  EXPECT_EQ(n.pinned_conflicts, 25u);
  EXPECT_EQ(n.pinned_boundary, 98u - 16u);
}

// The boundary flags on their own (smooth finds them before the model is
// loaded): the 98 outer nodes of a 4^3 cube and the 25 of its interface.
TEST(SmoothNodeEntities, BoundaryNodesNeedOnlyTheMesh) {
  Mesh m = testing::cube_grid(4, ElementType::Tetrahedron);
  const std::vector<std::uint8_t> outer = boundary_nodes(m);
  ASSERT_EQ(outer.size(), m.node_count());
  EXPECT_EQ(std::count(outer.begin(), outer.end(), 1), 98);
  EXPECT_EQ(outer[grid_node(4, 2, 2, 2)], 0);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    double z = 0;
    for (int k = 0; k < 4; ++k) z += 0.25 * m.point(tets.element(e)[k])[2];
    if (z >= 0.5) tets.refs[e] = 2;
  }
  const std::vector<std::uint8_t> split = boundary_nodes(m);
  EXPECT_EQ(std::count(split.begin(), split.end(), 1), 98 + 9);
  EXPECT_EQ(split[grid_node(4, 2, 2, 2)], 1);
  const DesignModel design = unit_square_model();
  const MeshModel model(design);
  const Classification c = node_classification(m);
  EXPECT_EQ(node_entities(m, c, model, split).entities, node_entities(m, c, model).entities);
  EXPECT_THROW(node_entities(m, c, model, std::vector<std::uint8_t>(3, 0)), Error);
}

// The flags against a count of every side's uses in a map: a side used
// other than twice, or by two elements of different refs, flags its nodes.
// Tets and triangles of one ref (the path with 64-bit keys) and of two
// refs, with elements taken out and one side shared by three tets.
std::vector<std::uint8_t> boundary_by_map(const Mesh& m, ElementType type) {
  const ElementBlock& b = m.block(type);
  std::map<std::vector<Index>, std::vector<Ref>> uses;
  const int sides = type == ElementType::Tetrahedron ? 4 : 3;
  for (std::size_t e = 0; e < b.size(); ++e)
    for (int k = 0; k < sides; ++k) {
      std::vector<Index> side;
      for (int j = 0; j < b.stride(); ++j)
        if (j != k) side.push_back(b.element(e)[j]);
      std::sort(side.begin(), side.end());
      uses[side].push_back(b.refs[e]);
    }
  std::vector<std::uint8_t> on(m.node_count(), 0);
  for (const auto& [side, refs] : uses)
    if (refs.size() != 2 || refs[0] != refs[1])
      for (Index n : side) on[static_cast<std::size_t>(n)] = 1;
  return on;
}

TEST(SmoothNodeEntities, BoundaryNodesMatchACountOfSideUses) {
  for (ElementType type : {ElementType::Tetrahedron, ElementType::Triangle})
    for (bool two_refs : {false, true}) {
      Mesh m = type == ElementType::Tetrahedron ? testing::cube_grid(5, type) : testing::square_grid(8, type);
      ElementBlock& b = m.block(type);
      ElementBlock kept;
      kept.type = type;
      for (std::size_t e = 0; e < b.size(); ++e)
        if (e % 13 != 5) kept.add(b.element(e), two_refs && 2 * e < b.size() ? 2 : 1);
      if (type == ElementType::Tetrahedron) {  // a third tet on a face of tet 0
        const Index* t = kept.element(0);
        const Index extra = m.add_node(-1, -1, -1);
        const Index third[4] = {t[0], t[1], t[2], extra};
        kept.add(third, 1);
      }
      b = kept;
      for (ElementBlock& other : m.blocks)
        if (other.type != type) other.clear();
      const std::vector<std::uint8_t> expected = boundary_by_map(m, type);
      EXPECT_GT(std::count(expected.begin(), expected.end(), 0), 0);
      EXPECT_EQ(boundary_nodes(m, 1), expected) << element_type_name(type) << " two refs " << two_refs;
      EXPECT_EQ(boundary_nodes(m, 2), expected) << element_type_name(type) << " two refs " << two_refs;
    }
}

// The flags do not depend on the thread count: a grid big enough for two
// and three workers (48k tets), with an interface.
TEST(SmoothNodeEntities, BoundaryNodesAreTheSameOnAnyThreadCount) {
  Mesh m = testing::cube_grid(20, ElementType::Tetrahedron);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    double z = 0;
    for (int k = 0; k < 4; ++k) z += 0.25 * m.point(tets.element(e)[k])[2];
    if (z >= 0.5) tets.refs[e] = 2;
  }
  const std::vector<std::uint8_t> one = boundary_nodes(m, 1);
  // The 21^3 - 19^3 outer nodes and the 19^2 inner ones of the interface.
  EXPECT_EQ(std::count(one.begin(), one.end(), 1), 21 * 21 * 21 - 19 * 19 * 19 + 19 * 19);
  EXPECT_EQ(boundary_nodes(m, 2), one);
  EXPECT_EQ(boundary_nodes(m, 3), one);
}

}  // namespace
}  // namespace pam::smooth
