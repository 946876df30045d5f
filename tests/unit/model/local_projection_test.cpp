// Projection by walking from a known piece (local_projection.h) and the
// DesignModel::project overloads that use it: on the regions of a triangle,
// on a flat grid (where the walk must agree with brute force), and on the
// test cylinder, where small tangent steps from a projected point must land
// where the tree search lands.

#include <gtest/gtest.h>

#include <cmath>

#include "model/design_model.h"
#include "model/local_projection.h"

namespace pam {
namespace {

double dist(const Vec3& a, const Vec3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

TEST(LocalProjection, TriangleRegions) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  TriangleRegion r;
  Vec3 q = closest_on_triangle({0.2, 0.2, 0.5}, a, b, c, &r);
  EXPECT_EQ(r, TriangleRegion::Inside);
  EXPECT_NEAR(dist(q, {0.2, 0.2, 0}), 0, 1e-15);
  q = closest_on_triangle({0.5, -1, 0}, a, b, c, &r);  // below edge ab, opposite c
  EXPECT_EQ(r, TriangleRegion::EdgeOpposite2);
  EXPECT_NEAR(dist(q, {0.5, 0, 0}), 0, 1e-15);
  q = closest_on_triangle({1, 1, 0}, a, b, c, &r);  // beyond bc, opposite a
  EXPECT_EQ(r, TriangleRegion::EdgeOpposite0);
  EXPECT_NEAR(dist(q, {0.5, 0.5, 0}), 0, 1e-15);
  q = closest_on_triangle({-1, 0.5, 0}, a, b, c, &r);
  EXPECT_EQ(r, TriangleRegion::EdgeOpposite1);
  q = closest_on_triangle({-1, -1, 3}, a, b, c, &r);
  EXPECT_EQ(r, TriangleRegion::Corner0);
  EXPECT_NEAR(dist(q, a), 0, 0);
  q = closest_on_triangle({2, -0.5, 0}, a, b, c, &r);
  EXPECT_EQ(r, TriangleRegion::Corner1);
  q = closest_on_triangle({-0.5, 2, 0}, a, b, c, &r);
  EXPECT_EQ(r, TriangleRegion::Corner2);
}

// An n x n grid of unit squares, each split in two, bent along x = n/2 into
// a roof so that the walk has a crease to cross.
struct Grid {
  Mesh mesh;
  std::vector<std::array<Index, 3>> triangles;
};

Grid roof(int n) {
  Grid g;
  g.mesh.dimension = 3;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) g.mesh.add_node(double(i), double(j), 0.3 * std::min(i, n - i));
  auto id = [&](int i, int j) { return static_cast<Index>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      g.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      g.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return g;
}

Vec3 brute_force(const Grid& g, const Vec3& p, Index* piece) {
  double best = INFINITY;
  Vec3 out{0, 0, 0};
  for (std::size_t t = 0; t < g.triangles.size(); ++t) {
    TriangleRegion r;
    auto at = [&](Index k) {
      const double* x = g.mesh.point(k);
      return Vec3{x[0], x[1], x[2]};
    };
    const Vec3 q = closest_on_triangle(p, at(g.triangles[t][0]), at(g.triangles[t][1]), at(g.triangles[t][2]), &r);
    if (dist(p, q) < best) {
      best = dist(p, q);
      out = q;
      *piece = static_cast<Index>(t);
    }
  }
  return out;
}

TEST(LocalProjection, NeighboursAcrossEveryInnerEdge) {
  const Grid g = roof(4);
  const auto nbrs = triangle_neighbours(g.triangles);
  int inner = 0, border = 0;
  for (std::size_t t = 0; t < nbrs.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      if (nbrs[t][k] == kNoIndex) {
        ++border;
        continue;
      }
      ++inner;
      // Symmetric: t is a neighbour of its neighbour.
      const auto& back = nbrs[static_cast<std::size_t>(nbrs[t][k])];
      EXPECT_TRUE(back[0] == Index(t) || back[1] == Index(t) || back[2] == Index(t));
    }
  EXPECT_EQ(border, 4 * 4);           // the outline: 16 unit edges
  EXPECT_EQ(inner, 2 * (56 - 16));    // 56 edges in all, each inner one seen from both sides
}

TEST(LocalProjection, WalkAgreesWithBruteForceNearTheSurface) {
  const Grid g = roof(8);
  const auto nbrs = triangle_neighbours(g.triangles);
  int walked = 0, gave_up = 0;
  for (int k = 0; k < 200; ++k) {
    // A point just above the roof, and a start triangle a step or two away.
    const double x = 0.5 + 7.0 * ((k * 37) % 100) / 100.0, y = 0.5 + 7.0 * ((k * 61) % 100) / 100.0;
    const Vec3 p{x, y, 0.3 * std::min(x, 8 - x) + 0.01 * ((k % 7) - 3)};
    Index truth_piece = kNoIndex;
    const Vec3 truth = brute_force(g, p, &truth_piece);
    const int si = std::clamp(int(x) + (k % 3) - 1, 0, 7), sj = std::clamp(int(y) + ((k / 3) % 3) - 1, 0, 7);
    const Index start = static_cast<Index>(2 * (sj * 8 + si));
    const WalkResult w = walk_to_closest_on_triangles(g.mesh.coords, g.triangles, nbrs, start, p);
    if (!w.found) {
      ++gave_up;
      continue;
    }
    ++walked;
    EXPECT_NEAR(dist(p, w.point), dist(p, truth), 1e-12) << "point " << k;
  }
  EXPECT_GT(walked, 190);
  EXPECT_LT(gave_up, 10);
}

TEST(LocalProjection, WalkGivesUpAtTheBorder) {
  const Grid g = roof(2);
  const auto nbrs = triangle_neighbours(g.triangles);
  // Beyond the grid's edge y = 0: the closest point is on the border.
  const WalkResult w = walk_to_closest_on_triangles(g.mesh.coords, g.triangles, nbrs, 0, {0.5, -1, 0});
  EXPECT_FALSE(w.found);
}

TEST(LocalProjection, PolylineWalkOpenAndClosed) {
  Mesh m;
  m.dimension = 3;
  for (int i = 0; i < 8; ++i) m.add_node(std::cos(i * M_PI / 4), std::sin(i * M_PI / 4), 0);
  std::vector<Index> open{0, 1, 2, 3, 4};
  std::vector<Index> closed{0, 1, 2, 3, 4, 5, 6, 7, 0};
  // From segment 0 to a point near node 3: walks two segments along.
  WalkResult w = walk_to_closest_on_polyline(m.coords, open, 0, {1.1 * std::cos(2.9 * M_PI / 4), 1.1 * std::sin(2.9 * M_PI / 4), 0});
  ASSERT_TRUE(w.found);
  EXPECT_EQ(w.piece, 2);
  // Past the open end: the end node.
  w = walk_to_closest_on_polyline(m.coords, open, 3, {-2, -0.1, 0});
  ASSERT_TRUE(w.found);
  EXPECT_NEAR(dist(w.point, {-1, 0, 0}), 0, 1e-12);
  // A closed polyline wraps from its last segment to its first.
  w = walk_to_closest_on_polyline(m.coords, closed, 7, {1.2 * std::cos(0.5 * M_PI / 4), 1.2 * std::sin(0.5 * M_PI / 4), 0});
  ASSERT_TRUE(w.found);
  EXPECT_EQ(w.piece, 0);
}

TEST(LocalProjection, NearProjectionMatchesTheTreeOnTheCylinder) {
  const DesignModel m = DesignModel::load(std::string(PAM_TEST_DATA) + "/model/cylinder.msh");
  // The largest face: the curved side.
  int side = 0;
  for (int f : m.ids(2))
    if (!side || m.face_area(f) > m.face_area(side)) side = f;
  int worse = 0;
  for (int k = 0; k < 300; ++k) {
    const double a = 2 * M_PI * k / 300.0, z = 0.2 + 1.6 * ((k * 61) % 100) / 100.0;
    const Projection foot = m.project({2, side}, {std::cos(a), std::sin(a), z});
    // A tangent step of about a tenth of the radius, as smoothing makes.
    const Vec3 step{-0.1 * std::sin(a), 0.1 * std::cos(a), 0.05 * ((k % 5) - 2)};
    const Vec3 p{foot.point[0] + step[0], foot.point[1] + step[1], foot.point[2] + step[2]};
    const Projection tree = m.project({2, side}, p);
    const Projection walked = m.project({2, side}, p, foot);
    EXPECT_EQ(walked.on, tree.on);
    EXPECT_LE(walked.distance, tree.distance + 1e-9) << "point " << k;
    if (walked.distance > tree.distance + 1e-12) ++worse;
    // Only a point near the position: without a piece the bounded search is exact.
    Projection only_point;
    only_point.point = foot.point;
    EXPECT_NEAR(m.project({2, side}, p, only_point).distance, tree.distance, 1e-12);
  }
  EXPECT_EQ(worse, 0);
}

}  // namespace
}  // namespace pam
