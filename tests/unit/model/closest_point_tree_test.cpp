#include "model/closest_point_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "geom/vec3.h"
#include "model/local_projection.h"

namespace pam {
namespace {

struct Soup {
  std::vector<std::array<Vec3, 3>> triangles;
  std::vector<PieceBox> boxes;
};

// Small random triangles scattered in the unit cube: overlapping boxes,
// sizes that vary tenfold.
Soup random_soup(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> where(0, 1), size(0.002, 0.02);
  Soup s;
  for (int i = 0; i < n; ++i) {
    const Vec3 c{where(rng), where(rng), where(rng)};
    std::array<Vec3, 3> t;
    for (auto& v : t) v = c + size(rng) * Vec3{where(rng) - 0.5, where(rng) - 0.5, where(rng) - 0.5};
    s.triangles.push_back(t);
    PieceBox b{t[0], t[0]};
    for (const Vec3& v : t)
      for (int k = 0; k < 3; ++k) {
        b.lo[k] = std::min(b.lo[k], v[k]);
        b.hi[k] = std::max(b.hi[k], v[k]);
      }
    s.boxes.push_back(b);
  }
  return s;
}

double d2_to(const Soup& s, Index t, const Vec3& p) {
  TriangleRegion region;
  const auto& tri = s.triangles[static_cast<std::size_t>(t)];
  const Vec3 q = closest_on_triangle(p, tri[0], tri[1], tri[2], &region);
  return dot(p - q, p - q);
}

// The first piece of least distance, as a linear scan finds it.
Index brute_force(const Soup& s, const Vec3& p, double* best_d2) {
  Index best = kNoIndex;
  for (Index t = 0; t < static_cast<Index>(s.triangles.size()); ++t) {
    const double d2 = d2_to(s, t, p);
    if (d2 < *best_d2) {
      *best_d2 = d2;
      best = t;
    }
  }
  return best;
}

TEST(ClosestPointTree, EmptyTreeFindsNothing) {
  const ClosestPointTree tree(std::vector<PieceBox>{});
  EXPECT_TRUE(tree.empty());
  double d2 = INFINITY;
  EXPECT_EQ(tree.closest({0, 0, 0}, &d2, [](Index) { return 0.0; }), kNoIndex);
  EXPECT_EQ(d2, INFINITY);
}

TEST(ClosestPointTree, SinglePiece) {
  const Soup s = random_soup(1, 3);
  const ClosestPointTree tree(s.boxes);
  double d2 = INFINITY;
  const Vec3 p{2, 2, 2};
  EXPECT_EQ(tree.closest(p, &d2, [&](Index t) { return d2_to(s, t, p); }), 0);
  EXPECT_DOUBLE_EQ(d2, d2_to(s, 0, p));
}

TEST(ClosestPointTree, SameDistanceAsALinearScanInsideAndOutsideTheCloud) {
  for (int n : {2, 5, 17, 1000, 20000}) {
    const Soup s = random_soup(n, 11u + static_cast<unsigned>(n));
    const ClosestPointTree tree(s.boxes);
    EXPECT_LE(tree.node_count(), static_cast<std::size_t>(n));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> where(-0.5, 1.5);
    for (int q = 0; q < 200; ++q) {
      const Vec3 p{where(rng), where(rng), where(rng)};
      double expected = INFINITY, got = INFINITY;
      const Index want = brute_force(s, p, &expected);
      const Index found = tree.closest(p, &got, [&](Index t) { return d2_to(s, t, p); });
      ASSERT_NE(found, kNoIndex);
      EXPECT_EQ(got, expected) << "n " << n << " query " << q;
      EXPECT_EQ(d2_to(s, found, p), d2_to(s, want, p));
    }
  }
}

TEST(ClosestPointTree, ABoundKeepsOnlyStrictlyCloserPieces) {
  const Soup s = random_soup(5000, 7);
  const ClosestPointTree tree(s.boxes);
  const Vec3 p{0.5, 0.5, 0.5};
  double exact = INFINITY;
  const Index want = brute_force(s, p, &exact);
  // A bound just over the answer finds it; the answer's own distance finds
  // nothing, since nothing is strictly closer.
  double d2 = exact * 1.0001;
  EXPECT_EQ(tree.closest(p, &d2, [&](Index t) { return d2_to(s, t, p); }), want);
  EXPECT_EQ(d2, exact);
  d2 = exact;
  EXPECT_EQ(tree.closest(p, &d2, [&](Index t) { return d2_to(s, t, p); }), kNoIndex);
  EXPECT_EQ(d2, exact);
}

TEST(ClosestPointTree, EqualDistancesGoTheSameWayEveryTime) {
  // Every piece at the same distance: the answer is one of them, the same
  // on every tree built from the same boxes.
  std::vector<PieceBox> boxes;
  for (int i = 0; i < 100; ++i) boxes.push_back({{1, 1, 1}, {2, 2, 2}});
  const ClosestPointTree a(boxes), b(boxes);
  double da = INFINITY, db = INFINITY;
  const Index ia = a.closest({0, 0, 0}, &da, [](Index) { return 3.0; });
  const Index ib = b.closest({0, 0, 0}, &db, [](Index) { return 3.0; });
  EXPECT_NE(ia, kNoIndex);
  EXPECT_EQ(ia, ib);
  EXPECT_EQ(da, 3.0);
}

TEST(ClosestPointTree, ClosestOnADegenerateTriangleIsOnItsSides) {
  // Collinear corners: the point returned lies on the segment they span.
  TriangleRegion region;
  const Vec3 q = closest_on_triangle({0.5, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, &region);
  EXPECT_TRUE(std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]));
  EXPECT_NEAR(q[0], 0.5, 1e-15);
  EXPECT_EQ(q[1], 0);
  EXPECT_NE(region, TriangleRegion::Inside);
  // Two corners at one point: the triangle is the segment to the third.
  const Vec3 r = closest_on_triangle({0.5, 1, 0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}, &region);
  EXPECT_EQ(r[0], 0.5);
  EXPECT_EQ(r[1], 0);
  EXPECT_EQ(r[2], 0);
  // All three at one point.
  const Vec3 s = closest_on_triangle({3, 4, 5}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, &region);
  EXPECT_EQ(s, (Vec3{1, 1, 1}));
}

TEST(ClosestPointTree, CurveOrderIsAPermutationThatKeepsNeighboursTogether) {
  // A 4x4x4 grid in scrambled order: along the Z-order curve each run of 8
  // is one 2x2x2 cell of the grid.
  std::vector<Vec3> points;
  for (int i = 0; i < 64; ++i) {
    const int j = (i * 37) % 64;  // 37 is prime to 64: a scrambled permutation
    points.push_back({static_cast<double>(j % 4), static_cast<double>(j / 4 % 4), static_cast<double>(j / 16)});
  }
  const std::vector<Index> order = curve_order(points);
  ASSERT_EQ(order.size(), points.size());
  std::vector<int> seen(points.size(), 0);
  for (Index i : order) ++seen[static_cast<std::size_t>(i)];
  for (int n : seen) EXPECT_EQ(n, 1);
  for (std::size_t run = 0; run < 8; ++run) {
    const Vec3& first = points[static_cast<std::size_t>(order[8 * run])];
    for (std::size_t k = 1; k < 8; ++k) {
      const Vec3& p = points[static_cast<std::size_t>(order[8 * run + k])];
      for (int d = 0; d < 3; ++d) EXPECT_EQ(std::floor(p[d] / 2), std::floor(first[d] / 2)) << "run " << run;
    }
  }
  EXPECT_EQ(curve_order(points), order);
  EXPECT_TRUE(curve_order({}).empty());
}

}  // namespace
}  // namespace pam
