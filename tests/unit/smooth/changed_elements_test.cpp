#include "smooth/changed_elements.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

std::size_t count(const std::vector<std::uint8_t>& flags) {
  return static_cast<std::size_t>(std::count(flags.begin(), flags.end(), 1));
}

// Splits tet `e` at its centroid into four, as a refinement insertion does:
// the new node is appended, tet e becomes the first part, the other three
// are appended to the block. Returns the new tets' positions.
std::vector<std::size_t> split_tet(Mesh& m, std::size_t e) {
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  const std::array<Index, 4> t = {tets.element(e)[0], tets.element(e)[1], tets.element(e)[2], tets.element(e)[3]};
  double c[3] = {0, 0, 0};
  for (Index n : t)
    for (int k = 0; k < 3; ++k) c[k] += 0.25 * m.point(n)[k];
  const Index mid = m.add_node(c[0], c[1], c[2]);
  // Replacing one corner at a time by the centroid keeps the orientation.
  std::vector<std::size_t> made = {e};
  for (int k = 0; k < 4; ++k) {
    std::array<Index, 4> part = t;
    part[k] = mid;
    if (k == 0) {
      std::copy(part.begin(), part.end(), tets.element(e));
    } else {
      made.push_back(tets.size());
      tets.add(part.data(), tets.refs[e]);
    }
  }
  return made;
}

TEST(SmoothChangedElements, AMeshAgainstItselfHasNoneChanged) {
  const Mesh m = testing::cube_grid(3, ElementType::Tetrahedron);
  const std::vector<std::uint8_t> changed = changed_cells(m, m);
  EXPECT_EQ(changed.size(), m.element_count());
  EXPECT_EQ(count(changed), 0u);
}

TEST(SmoothChangedElements, ASplitTetGivesExactlyItsParts) {
  const Mesh reference = testing::cube_grid(3, ElementType::Tetrahedron);
  Mesh m = reference;
  const std::vector<std::size_t> made = split_tet(m, 17);
  ASSERT_EQ(m.block(ElementType::Tetrahedron).size(), reference.block(ElementType::Tetrahedron).size() + 3);
  const std::vector<std::uint8_t> changed = changed_cells(m, reference);
  ASSERT_EQ(changed.size(), m.element_count());
  EXPECT_EQ(count(changed), 4u);
  const std::size_t offset = m.cell_offset(ElementType::Tetrahedron);
  for (std::size_t e : made) EXPECT_EQ(changed[offset + e], 1) << "tet " << e;
}

TEST(SmoothChangedElements, NodeOrderAndElementOrderDoNotMatter) {
  const Mesh reference = testing::cube_grid(2, ElementType::Hexahedron);
  Mesh m = reference;
  ElementBlock& hexes = m.block(ElementType::Hexahedron);
  std::reverse(hexes.element(0), hexes.element(0) + 8);  // same node set, other order
  std::vector<Index> swapped(hexes.nodes);
  std::rotate(swapped.begin(), swapped.begin() + 8, swapped.end());  // element order rotated
  hexes.nodes = swapped;
  EXPECT_EQ(count(changed_cells(m, reference)), 0u);
}

TEST(SmoothChangedElements, AMovedNodeChangesTheElementsAroundIt) {
  const Mesh reference = testing::cube_grid(2, ElementType::Tetrahedron);
  Mesh m = reference;
  const Index centre = testing::grid_node(2, 1, 1, 1);
  m.point(centre)[0] += 0.01;
  const std::vector<std::uint8_t> changed = changed_cells(m, reference);
  const ElementBlock& tets = m.block(ElementType::Tetrahedron);
  std::size_t around = 0;
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const bool has = std::count(tets.element(e), tets.element(e) + 4, centre) == 1;
    around += has;
    EXPECT_EQ(changed[m.cell_offset(ElementType::Tetrahedron) + e], has ? 1 : 0) << "tet " << e;
  }
  EXPECT_EQ(around, 24u);  // Kuhn's split: 6 tets in each cube where it is corner 0 or 7, 2 in the six others
  EXPECT_EQ(count(changed), around);
}

TEST(SmoothChangedElements, TheSameConnectivityAgreesWithTheLookup) {
  // A copy with the reference's own connectivity (no tuple lookup needed)
  // against the same copy compared with a reference whose elements are in
  // another order (found by lookup): the same flags, over tets and their
  // boundary triangles, with nodes moved in and on the boundary.
  Mesh reference = testing::cube_grid(3, ElementType::Tetrahedron);
  const ElementBlock& tets = reference.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tets.size(); e += 5) {
    const Index tri[3] = {tets.element(e)[0], tets.element(e)[1], tets.element(e)[2]};
    reference.block(ElementType::Triangle).add(tri, 2);
  }
  Mesh m = reference;
  for (Index n : {testing::grid_node(3, 1, 1, 1), testing::grid_node(3, 0, 2, 3), testing::grid_node(3, 2, 2, 1)})
    m.point(n)[2] += 0.01;
  const std::vector<std::uint8_t> same = changed_cells(m, reference);
  Mesh shuffled = reference;
  for (ElementType t : {ElementType::Triangle, ElementType::Tetrahedron}) {
    ElementBlock& b = shuffled.block(t);
    std::rotate(b.nodes.begin(), b.nodes.begin() + 3 * b.stride(), b.nodes.end());
  }
  ASSERT_NE(shuffled.block(ElementType::Tetrahedron).nodes, m.block(ElementType::Tetrahedron).nodes);
  EXPECT_EQ(same, changed_cells(m, shuffled));
  std::size_t expected = 0;
  for (ElementType t : {ElementType::Triangle, ElementType::Tetrahedron}) {
    const ElementBlock& b = m.block(t);
    for (std::size_t e = 0; e < b.size(); ++e) {
      bool moved = false;
      for (int k = 0; k < b.stride(); ++k) moved = moved || m.point(b.element(e)[k])[2] != reference.point(b.element(e)[k])[2];
      expected += moved;
      EXPECT_EQ(same[m.cell_offset(t) + e], moved ? 1 : 0) << element_type_name(t) << " " << e;
    }
  }
  EXPECT_GT(expected, 0u);
  EXPECT_EQ(count(same), expected);
}

TEST(SmoothChangedElements, TypesAreComparedApart) {
  // A triangle over three nodes of a tet is not that tet's face "kept":
  // only a triangle of the reference can match a triangle.
  Mesh reference = testing::cube_grid(1, ElementType::Tetrahedron);
  Mesh m = reference;
  const Index* t = m.block(ElementType::Tetrahedron).element(0);
  const Index tri[3] = {t[0], t[1], t[2]};
  m.block(ElementType::Triangle).add(tri, 1);
  std::vector<std::uint8_t> changed = changed_cells(m, reference);
  EXPECT_EQ(count(changed), 1u);
  EXPECT_EQ(changed[m.cell_offset(ElementType::Triangle)], 1);
  reference.block(ElementType::Triangle).add(tri, 1);
  EXPECT_EQ(count(changed_cells(m, reference)), 0u);
}

TEST(SmoothChangedElements, DegenerateElementsCompareAsNodeMultisets) {
  // (a, a, b, c) is neither (a, b, c, c) nor (a, b, c, d), but it is
  // (b, a, c, a): a repeated node counts as often as it appears.
  Mesh reference = testing::cube_grid(1, ElementType::Tetrahedron);
  reference.block(ElementType::Tetrahedron).clear();
  const Index twice_c[4] = {0, 1, 2, 2}, all_four[4] = {0, 1, 2, 3}, twice_a_shuffled[4] = {1, 0, 2, 0};
  reference.block(ElementType::Tetrahedron).add(twice_c, 1);
  reference.block(ElementType::Tetrahedron).add(all_four, 1);
  Mesh m = reference;
  m.block(ElementType::Tetrahedron).clear();
  const Index twice_a[4] = {0, 0, 1, 2};
  m.block(ElementType::Tetrahedron).add(twice_a, 1);
  EXPECT_EQ(changed_cells(m, reference), std::vector<std::uint8_t>{1});
  reference.block(ElementType::Tetrahedron).add(twice_a_shuffled, 1);
  EXPECT_EQ(changed_cells(m, reference), std::vector<std::uint8_t>{0});
}

TEST(SmoothChangedElements, ReferenceNodesBeyondTheMeshMatchNothing) {
  // The reference has a node the mesh lacks; its elements over that node
  // match none of the mesh's, and an element of the mesh that lost a node
  // of the reference is changed whatever its other nodes.
  const Mesh m = testing::cube_grid(1, ElementType::Tetrahedron);
  Mesh reference = m;
  const Index extra = reference.add_node(2, 2, 2);
  const Index* t0 = m.block(ElementType::Tetrahedron).element(0);
  const Index over_extra[4] = {t0[0], t0[1], t0[2], extra};
  reference.block(ElementType::Tetrahedron).add(over_extra, 1);
  EXPECT_EQ(count(changed_cells(m, reference)), 0u);

  Mesh grown = m;
  const Index added = grown.add_node(2, 2, 2);
  ASSERT_EQ(added, extra);
  grown.block(ElementType::Tetrahedron).add(over_extra, 1);
  std::vector<std::uint8_t> changed = changed_cells(grown, m);
  EXPECT_EQ(count(changed), 1u);
  EXPECT_EQ(changed.back(), 1);
  // Standing where the reference had it, the new node keeps the element.
  EXPECT_EQ(count(changed_cells(grown, reference)), 0u);
}

}  // namespace
}  // namespace pam::smooth
