#include "coarsen/collapse_candidates.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/generated_meshes_test_support.h"
#include "size/local_edge_length.h"

namespace pam::coarsen {
namespace {

using simplex::TetComplex;
using simplex::TriComplex;

void scale_y(Mesh& m, double s) {
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 1] *= s;
}

TEST(CollapseCandidates, OneSizeMakesEveryEdgeUnderItsFractionShort) {
  const TriComplex c = TriComplex::from_mesh(test::triangle_grid(3, 3), true);
  // Sides 1, diagonals sqrt 2: against H = 1.5 the sides are short (1 < 1.06).
  const EdgeTargets t(sizing::SizeField(1.5), sizing::SizeField::kDefaultMinLength);
  const std::vector<ShortEdge> s = short_edges(c, t);
  EXPECT_EQ(s.size(), 24u);  // 12 horizontal + 12 vertical sides
  for (const ShortEdge& e : s) {
    EXPECT_LT(e.a, e.b);
    EXPECT_NEAR(e.ratio, 1 / 1.5, 1e-12);
  }
  // Only around one node: its four sides.
  const Index around[1] = {5};
  EXPECT_EQ(short_edges(c, t, around).size(), 4u);
}

TEST(CollapseCandidates, WithTheOriginalAnEdgeThatDidNotShrinkIsNeverShort) {
  const Mesh original = test::triangle_grid(4, 4);
  // Against its own lengths the original has no short edge.
  const sizing::SizeField local(sizing::local_edge_length(original));
  const EdgeTargets t(local, sizing::SizeField::kDefaultMinLength, original);
  EXPECT_TRUE(short_edges(TriComplex::from_mesh(original, true), t).empty());
  // Shrunk to 1/2 along y: the vertical sides (1 -> 0.5) are short; the
  // horizontal ones kept their length and are not; the diagonals (1.41 ->
  // 1.12) are not.
  Mesh copy = original;
  scale_y(copy, 0.5);
  const std::vector<ShortEdge> s = short_edges(TriComplex::from_mesh(copy, true), t);
  EXPECT_EQ(s.size(), 20u);  // 5 columns of 4 vertical sides
  for (const ShortEdge& e : s) EXPECT_EQ(copy.point(e.a)[0], copy.point(e.b)[0]);
}

TEST(CollapseCandidates, TheLongEdgeBoundIsTheOriginalsLongestWhenThatIsMore) {
  const Mesh original = test::triangle_grid(4, 4);
  const sizing::SizeField local(sizing::local_edge_length(original));
  EXPECT_DOUBLE_EQ(EdgeTargets(local, 0.5).max_ratio(), 2.0);
  // The grid's diagonals are sqrt 2 long, against a local mean under that:
  // its longest ratio is over 1/0.9.
  const EdgeTargets with_original(local, 0.9, original);
  EXPECT_GT(with_original.max_ratio(), 1 / 0.9);
}

TEST(CollapseCandidates, ACollapseThatWouldJoinFarNodesMakesALongEdge) {
  const Mesh m = test::triangle_grid(4, 4);
  const TriComplex c = TriComplex::from_mesh(m, true);
  TriCollapse col;
  ASSERT_TRUE(tri_collapse(c, 6, 7, col));  // (1,1) -> (2,1): joins (2,1) to (0,1), 2 away
  EXPECT_TRUE(makes_long_edge(c, col, EdgeTargets(sizing::SizeField(1.0), sizing::SizeField::kDefaultMinLength)));
  EXPECT_FALSE(makes_long_edge(c, col, EdgeTargets(sizing::SizeField(2.0), sizing::SizeField::kDefaultMinLength)));
}

TEST(CollapseCandidates, TetEdgesAreFoundOnceEach) {
  const TetComplex c = TetComplex::from_mesh(test::tet_grid(2, 2, 2));
  const std::vector<ShortEdge> s = short_edges(c, EdgeTargets(sizing::SizeField(100.0), 0.5));
  // Every edge of the grid is short against 100: 3 x 2 x 3 x 3 axis edges,
  // 3 x 2 x 2 x 3 face diagonals, 8 cube diagonals.
  EXPECT_EQ(s.size(), 54u + 36u + 8u);
}

}  // namespace
}  // namespace pam::coarsen
