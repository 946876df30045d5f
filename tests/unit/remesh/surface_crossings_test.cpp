#include "remesh/surface_crossings.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "../mesh/generated_meshes_test_support.h"
#include "remesh/tet_faces.h"

namespace pam::remesh {
namespace {

using Tri = std::array<Index, 3>;
using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

Mesh points(const std::vector<std::array<double, 3>>& p) {
  Mesh m;
  m.dimension = 3;
  for (const auto& q : p) m.add_node(q[0], q[1], q[2], 0);
  return m;
}

// The boundary faces of a tet grid: a closed surface that crosses nowhere.
std::vector<Tri> boundary_faces(const Mesh& m) {
  const TetFaces f = tet_faces(m);
  const ElementBlock& tets = m.block(ElementType::Tetrahedron);
  std::vector<Tri> out;
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
      if (f.across(static_cast<Index>(t), k) == kNoIndex) out.push_back(tet_face(tets.element(t), k));
  return out;
}

TEST(SurfaceCrossings, AClosedBoxSurfaceHasNone) {
  const Mesh m = test::tet_grid(3, 2, 2);
  const std::vector<Tri> s = boundary_faces(m);
  ASSERT_FALSE(s.empty());
  EXPECT_TRUE(surface_crossings(m, s).empty());
}

TEST(SurfaceCrossings, ANodePushedThroughTheOppositeSideIsFound) {
  // A 1x1x1 grid's surface with one corner pulled through the box to the
  // far side: the faces at that corner now pierce the opposite ones.
  Mesh m = test::tet_grid(1, 1, 1);
  const std::vector<Tri> s = boundary_faces(m);
  ASSERT_TRUE(surface_crossings(m, s).empty());
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
    double* p = m.point(n);
    if (p[0] == 0 && p[1] == 0 && p[2] == 0) p[0] = 1.5, p[1] = 0.5, p[2] = 0.5;
  }
  EXPECT_FALSE(surface_crossings(m, s).empty());
}

// Coplanar pairs, checked against closed triangles and segments in exact
// integer arithmetic on the plane's own coordinates: random pairs on a
// small grid (collinear points, shared sides' lines, corners on sides, one
// triangle inside the other), in the plane z = 0 and in z = x + 2y, whose
// crossing checks see it with y dropped. Two with no common node cross
// when a side of one meets the other; two with a common corner when the
// side of one opposite it meets the other (the tool's rule, surface_crossings.h).
namespace plane {
using P = std::array<std::int64_t, 2>;
int orient(const P& a, const P& b, const P& c) {
  const std::int64_t d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  return (d > 0) - (d < 0);
}
bool on_segment(const P& p, const P& q, const P& r) {
  for (int k = 0; k < 2; ++k)
    if (r[k] < std::min(p[k], q[k]) || r[k] > std::max(p[k], q[k])) return false;
  return true;
}
bool segments_meet(const P& p, const P& q, const P& r, const P& s) {
  const int a = orient(p, q, r), b = orient(p, q, s), c = orient(r, s, p), d = orient(r, s, q);
  if (a && b && c && d) return a != b && c != d;
  return (!a && on_segment(p, q, r)) || (!b && on_segment(p, q, s)) || (!c && on_segment(r, s, p)) ||
         (!d && on_segment(r, s, q));
}
bool inside(const P& p, const P& a, const P& b, const P& c) {
  const int o = orient(a, b, c);
  for (int s : {orient(a, b, p), orient(b, c, p), orient(c, a, p)})
    if (s != 0 && s != o) return false;
  return true;
}
bool segment_meets_triangle(const P& p, const P& q, const P& a, const P& b, const P& c) {
  return inside(p, a, b, c) || inside(q, a, b, c) || segments_meet(p, q, a, b) || segments_meet(p, q, b, c) ||
         segments_meet(p, q, c, a);
}
}  // namespace plane

TEST(SurfaceCrossings, CoplanarPairsAsClosedTrianglesInThePlane) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coordinate(0, 3);
  int crossing = 0, apart = 0;
  for (int tilted = 0; tilted < 2; ++tilted)
    for (int shared = 0; shared < 2; ++shared)
      for (int it = 0; it < 4000; ++it) {
        std::array<plane::P, 6> q;
        for (auto& x : q) x = {coordinate(rng), coordinate(rng)};
        // t = (0, 1, 2); u = (3, 4, 5), or (0, 4, 5) with a common corner.
        const std::array<int, 3> t{0, 1, 2};
        const std::array<int, 3> u{shared ? 0 : 3, 4, 5};
        const auto distinct = [&](const std::array<int, 3>& v) {
          return plane::orient(q[static_cast<std::size_t>(v[0])], q[static_cast<std::size_t>(v[1])],
                               q[static_cast<std::size_t>(v[2])]) != 0;
        };
        if (!distinct(t) || !distinct(u)) continue;
        bool same_point = false;
        for (int i = 0; i < 6; ++i)
          for (int j = i + 1; j < 6; ++j) same_point = same_point || (q[static_cast<std::size_t>(i)] == q[static_cast<std::size_t>(j)] && !(shared && i == 0 && j == 3));
        if (same_point) continue;  // a node twice, or a common node the triangles do not share
        const auto Q = [&](int i) { return q[static_cast<std::size_t>(i)]; };
        bool expected;
        if (shared) {
          expected = plane::segment_meets_triangle(Q(1), Q(2), Q(0), Q(4), Q(5)) ||
                     plane::segment_meets_triangle(Q(4), Q(5), Q(0), Q(1), Q(2));
        } else {
          expected = false;
          for (int k = 0; k < 3; ++k) {
            expected = expected || plane::segment_meets_triangle(Q(t[k]), Q(t[(k + 1) % 3]), Q(3), Q(4), Q(5)) ||
                       plane::segment_meets_triangle(Q(u[k]), Q(u[(k + 1) % 3]), Q(0), Q(1), Q(2));
          }
        }
        std::vector<std::array<double, 3>> p;
        for (int i = 0; i < 6; ++i) {
          const double x = static_cast<double>(Q(i)[0]), y = static_cast<double>(Q(i)[1]);
          p.push_back({x, y, tilted ? x + 2 * y : 0.0});
        }
        const Mesh m = points(p);
        const std::vector<Tri> s{{t[0], t[1], t[2]}, {u[0], u[1], u[2]}};
        const bool found = !surface_crossings(m, s).empty();
        EXPECT_EQ(found, expected) << "tilted " << tilted << " shared " << shared << " at " << it;
        (expected ? crossing : apart) += 1;
      }
  // Both answers came up often enough to mean something.
  EXPECT_GT(crossing, 1000);
  EXPECT_GT(apart, 1000);
}

TEST(SurfaceCrossings, TrianglesThatTouchOnlyAsASurfaceShouldAreNoCrossing) {
  // Two triangles with a common side at an angle, two with a common corner
  // only, two apart: none crosses.
  const Mesh m = points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, -1, 0}, {-1, 0, -1}, {5, 5, 5}, {6, 5, 5}, {5, 6, 5}});
  EXPECT_TRUE(surface_crossings(m, std::vector<Tri>{{0, 1, 2}, {0, 1, 3}}).empty());
  EXPECT_TRUE(surface_crossings(m, std::vector<Tri>{{0, 1, 2}, {0, 4, 5}}).empty());
  EXPECT_TRUE(surface_crossings(m, std::vector<Tri>{{0, 1, 2}, {6, 7, 8}}).empty());
}

TEST(SurfaceCrossings, TwoTrianglesFoldedFlatOntoTheirCommonSideCross) {
  // (0, 1, 2) and (0, 1, 3) with 3 in the plane of the first, on its side
  // of the common side 0-1: they overlap.
  const Mesh m = points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.5, 0}, {0.5, -0.5, 0}});
  EXPECT_EQ(surface_crossings(m, std::vector<Tri>{{0, 1, 2}, {1, 0, 3}}), (Pairs{{0, 1}}));
  // On the other side of it they only meet there (a flat surface).
  EXPECT_TRUE(surface_crossings(m, std::vector<Tri>{{0, 1, 2}, {1, 0, 4}}).empty());
}

TEST(SurfaceCrossings, ACommonCornerWithASideThroughTheOtherCrosses) {
  // (0, 1, 2) in z = 0; (0, 3, 4) through it: its side 3-4 passes under
  // and above the first triangle's interior.
  const Mesh m = points({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, -1}, {0.5, 0.5, 1}});
  EXPECT_EQ(surface_crossings(m, std::vector<Tri>{{0, 1, 2}, {0, 3, 4}}), (Pairs{{0, 1}}));
}

TEST(SurfaceCrossings, PiercingAndCoplanarOverlapWithNoCommonNodeCross) {
  const Mesh m = points({{0, 0, 0}, {2, 0, 0}, {0, 2, 0},       // in z = 0
                         {0.5, 0.5, -1}, {0.5, 0.5, 1}, {3, 3, 1},  // piercing it
                         {0.2, 0.2, 0}, {1, 0.2, 0}, {0.2, 1, 0}}); // inside it, coplanar
  EXPECT_EQ(surface_crossings(m, std::vector<Tri>{{0, 1, 2}, {3, 4, 5}}), (Pairs{{0, 1}}));
  EXPECT_EQ(surface_crossings(m, std::vector<Tri>{{0, 1, 2}, {6, 7, 8}}), (Pairs{{0, 1}}));
}

TEST(SurfaceCrossings, ATriangleWithNoAreaOrTwiceTheSameAreListed) {
  const Mesh m = points({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}});
  EXPECT_EQ(surface_crossings(m, std::vector<Tri>{{0, 1, 2}}), (Pairs{{0, 0}}));
  EXPECT_EQ(surface_crossings(m, std::vector<Tri>{{0, 1, 3}, {1, 0, 3}}), (Pairs{{0, 1}}));
}

TEST(SurfaceCrossings, TwoTrianglesNotLookedAtTogetherAreNotPairedButStillMeetTheRest) {
  // Three triangles piercing (0, 1, 2) in z = 0, the last two each other
  // too. Flagged not_together, a pair of two flagged is not found; every
  // other pair is, as without the flags.
  const Mesh m = points({{0, 0, 0}, {2, 0, 0}, {0, 2, 0},
                         {0.5, 0.5, -1}, {0.5, 0.5, 1}, {3, 3, 1},
                         {0.6, 0.4, -1}, {0.6, 0.4, 1}, {-3, 3, 1},
                         {0.4, 0.6, -1}, {0.4, 0.6, 1}, {3, -3, 1}});
  const std::vector<Tri> s{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {9, 10, 11}};
  const Pairs all = surface_crossings(m, s);
  ASSERT_EQ(all, (Pairs{{0, 1}, {0, 2}, {0, 3}, {2, 3}}));
  for (const std::vector<std::uint8_t>& apart : {std::vector<std::uint8_t>{0, 1, 1, 1}, {1, 0, 1, 1}, {0, 0, 1, 1}}) {
    Pairs want;
    bool dropped = false;
    for (const auto& [i, j] : all) {
      if (apart[i] && apart[j]) {
        dropped = true;
        continue;
      }
      want.push_back({i, j});
    }
    EXPECT_TRUE(dropped) << "a pair of two flagged crosses";
    EXPECT_EQ(surface_crossings(m, s, {}, apart), want);
    EXPECT_EQ(surface_crossings(m, s, std::vector<std::uint8_t>(4, 1), apart), want);
  }
}

}  // namespace
}  // namespace pam::remesh
