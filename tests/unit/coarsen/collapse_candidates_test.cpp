#include "coarsen/collapse_candidates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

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

TEST(CollapseCandidates, TheTetsShortEdgesAreTheSameForAnyThreadCount) {
  // Nodes moved off the grid so that the ratios differ, and numbered apart
  // from the tets; enough tets and nodes for several workers either way.
  Mesh m = test::shuffled(test::tet_grid(30, 30, 30));
  for (std::size_t v = 0; v < m.node_count(); ++v)
    for (int k = 0; k < 3; ++k) m.coords[3 * v + k] += 0.1 * std::sin(1.7 * static_cast<double>(v) + k);
  const TetComplex c = TetComplex::from_mesh(m);
  ASSERT_GT(c.tet_slots(), 150000);
  const EdgeTargets t(sizing::SizeField(1.5), sizing::SizeField::kDefaultMinLength);
  std::vector<Index> around;
  for (Index n = 0; n < c.node_count(); n += 2) around.push_back(n);
  ASSERT_GT(around.size(), 10000u);
  const std::vector<ShortEdge> all = short_edges(c, t, {}, 1);
  const std::vector<ShortEdge> near = short_edges(c, t, around, 1);
  ASSERT_GT(all.size(), near.size());
  ASSERT_FALSE(near.empty());
  const auto same = [](const std::vector<ShortEdge>& x, const std::vector<ShortEdge>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].ratio != y[i].ratio || x[i].a != y[i].a || x[i].b != y[i].b) return false;
    return true;
  };
  for (int threads : {2, 3, 4}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    EXPECT_TRUE(same(short_edges(c, t, {}, threads), all));
    EXPECT_TRUE(same(short_edges(c, t, around, threads), near));
  }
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
