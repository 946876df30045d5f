#include "smooth/node_colouring.h"

#include <gtest/gtest.h>

#include <set>

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

// Every flagged node gets exactly one colour, no element holds two nodes of
// one colour, and the classes are in index order.
void expect_proper(const Mesh& m, const SmoothingDomain& d, const std::vector<std::uint8_t>& flags,
                   const NodeColouring& c) {
  std::vector<int> colour(m.node_count(), -1);
  for (std::size_t k = 0; k < c.classes.size(); ++k) {
    EXPECT_TRUE(std::is_sorted(c.classes[k].begin(), c.classes[k].end()));
    for (Index n : c.classes[k]) {
      ASSERT_TRUE(flags[n]) << n;
      ASSERT_EQ(colour[n], -1) << "node " << n << " coloured twice";
      colour[n] = static_cast<int>(k);
    }
  }
  for (std::size_t n = 0; n < flags.size(); ++n) EXPECT_EQ(colour[n] >= 0, flags[n] != 0) << n;
  for (std::size_t e = 0; e < d.element_count(); ++e) {
    const ElementView v = d.view(m, e);
    std::set<int> seen;
    for (int k = 0; k < nodes_per_element(v.type); ++k) {
      const int col = colour[v.nodes[k]];
      if (col < 0) continue;
      EXPECT_TRUE(seen.insert(col).second) << "element " << e << " has two nodes of colour " << col;
    }
  }
}

TEST(SmoothNodeColouring, NoElementHoldsTwoNodesOfAColour) {
  for (ElementType t : {ElementType::Tetrahedron, ElementType::Hexahedron}) {
    Mesh m = testing::cube_grid(5, t);
    const testing::BoxConstraints box(m);
    const SmoothingDomain d(m, box);
    const std::vector<std::uint8_t> all(m.node_count(), 1);
    const NodeColouring c = colour_nodes(m, d, all);
    expect_proper(m, d, all, c);
    EXPECT_LE(c.classes.size(), 64u);
  }
}

TEST(SmoothNodeColouring, OnlyTheFlaggedNodesAreColoured) {
  Mesh m = testing::sphere_mesh(3);
  const testing::SphereConstraints sphere({0});
  const SmoothingDomain d(m, sphere);
  std::vector<std::uint8_t> some(m.node_count(), 0);
  for (std::size_t n = 0; n < some.size(); n += 3) some[n] = 1;
  expect_proper(m, d, some, colour_nodes(m, d, some));
}

}  // namespace
}  // namespace pam::smooth
