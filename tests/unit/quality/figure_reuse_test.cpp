#include "quality/figure_reuse.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "../smooth/smoothing_fixtures.h"

namespace pam {
namespace {

using smooth::testing::cube_grid;

TEST(QualityFigureReuse, NodesInPlaceAreThoseAtTheSameCoordinates) {
  Mesh a = cube_grid(1, ElementType::Tetrahedron);
  Mesh b = a;
  b.point(3)[1] += 1e-12;
  b.add_node(2, 2, 2);
  const std::vector<std::uint8_t> in_place = nodes_in_place(b, a);
  ASSERT_EQ(in_place.size(), b.node_count());
  for (std::size_t n = 0; n < in_place.size(); ++n) EXPECT_EQ(in_place[n], n == 3 || n == 8 ? 0 : 1) << n;
  const std::vector<std::size_t> sources = figure_sources(b, a, ElementType::Tetrahedron, in_place);
  const ElementBlock& tets = b.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const bool touches = std::count(tets.element(e), tets.element(e) + 4, 3) > 0;
    EXPECT_EQ(sources[e], touches ? kNotReused : e) << e;
  }
}

}  // namespace
}  // namespace pam
