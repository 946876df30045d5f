#include "simplex/flips.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "geom/predicates.h"
#include "mesh/mesh.h"
#include "quality/simplex_metrics.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {
namespace {

// Three positive tets around the edge a b (nodes 0, 1), their ring x y z
// (nodes 2-4) at height ring_z. The segment a b, from z = 0 to 1, crosses
// the ring's plane when 0 < ring_z < 1.
Mesh edge_star(double ring_z) {
  Mesh m;
  m.coords = {0, 0, 0, 0, 0, 1};
  m.node_refs.assign(5, 0);
  for (int k = 0; k < 3; ++k) {
    const double angle = 2 * M_PI * k / 3;
    m.coords.insert(m.coords.end(), {std::cos(angle), std::sin(angle), ring_z});
  }
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (int k = 0; k < 3; ++k) {
    std::array<Index, 4> t{0, 1, static_cast<Index>(2 + k), static_cast<Index>(2 + (k + 1) % 3)};
    if (orient3d(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3])) != Sign::Positive) std::swap(t[2], t[3]);
    tets.add(t.data(), 1);
  }
  return m;
}

bool flip_edge_ab(TetComplex& c) {
  FlipContext ctx;
  ctx.rule = FlipRule::Delaunay;  // no quality test: only the geometry decides
  const Index* v = c.tet(0);
  int i = -1, j = -1;
  for (int k = 0; k < 4; ++k) {
    if (v[k] == 0) i = k;
    if (v[k] == 1) j = k;
  }
  return try_flip32(c, 0, i, j, ctx);
}

TEST(Flip32, ReplacesTheStarWhenTheEdgeCrossesTheRing) {
  TetComplex c = TetComplex::from_mesh(edge_star(0.5));
  ASSERT_TRUE(flip_edge_ab(c));
  EXPECT_EQ(c.live_tet_count(), 2);
  for (Index t = 0; t < c.tet_slots(); ++t) {
    if (!c.alive(t)) continue;
    const Index* v = c.tet(t);
    EXPECT_EQ(orient3d(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])), Sign::Positive);
  }
}

TEST(Flip32, RefusesWhenBothEndsLieOnOneSideOfTheRing) {
  // The ring above both a and b: each of the two new tets could be made
  // positive, but they would overlap (both below the ring's triangle).
  for (double ring_z : {1.5, -0.5}) {
    TetComplex c = TetComplex::from_mesh(edge_star(ring_z));
    ASSERT_EQ(c.live_tet_count(), 3);
    EXPECT_FALSE(flip_edge_ab(c)) << ring_z;
    EXPECT_EQ(c.live_tet_count(), 3) << ring_z;
  }
}

TEST(Flip32, IsRefusedWhenTheCallerRefusesOneOfItsNewTets) {
  // The flip of the test above, with a rule that refuses a tet with both
  // ring nodes 2 and 3: one of the two new tets has them, so nothing changes.
  TetComplex c = TetComplex::from_mesh(edge_star(0.5));
  FlipContext ctx;
  ctx.rule = FlipRule::Delaunay;
  int asked = 0;
  ctx.allows_tet = [&asked](const std::array<Index, 4>& v) {
    ++asked;
    return std::find(v.begin(), v.end(), 2) == v.end() || std::find(v.begin(), v.end(), 3) == v.end();
  };
  const Index* v = c.tet(0);
  int i = -1, j = -1;
  for (int k = 0; k < 4; ++k) {
    if (v[k] == 0) i = k;
    if (v[k] == 1) j = k;
  }
  EXPECT_FALSE(try_flip32(c, 0, i, j, ctx));
  EXPECT_GT(asked, 0);
  EXPECT_EQ(c.live_tet_count(), 3);
  ctx.allows_tet = nullptr;
  EXPECT_TRUE(try_flip32(c, 0, i, j, ctx));
}

// n tets around the edge from a = (0, 0, -h) (node 0) to b = (0, 0, h)
// (node 1), their ring (nodes 2..n+1) in the plane z = 0 at the given
// angles (degrees, increasing) and radii.
Mesh ring_star(const std::vector<std::array<double, 2>>& ring, double h) {
  Mesh m;
  m.coords = {0, 0, -h, 0, 0, h};
  for (const auto& [degrees, radius] : ring) {
    const double angle = degrees * M_PI / 180;
    m.coords.insert(m.coords.end(), {radius * std::cos(angle), radius * std::sin(angle), 0.0});
  }
  const int n = static_cast<int>(ring.size());
  m.node_refs.assign(static_cast<std::size_t>(n + 2), 0);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (int k = 0; k < n; ++k) {
    std::array<Index, 4> t{0, 1, static_cast<Index>(2 + k), static_cast<Index>(2 + (k + 1) % n)};
    if (orient3d(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3])) != Sign::Positive) std::swap(t[2], t[3]);
    tets.add(t.data(), 1);
  }
  return m;
}

// Every triangulation of the convex polygon 0..n-1, as lists of triangles.
std::vector<std::vector<std::array<int, 3>>> triangulations(int first, int last) {
  if (last - first < 2) return {{}};
  std::vector<std::vector<std::array<int, 3>>> out;
  for (int q = first + 1; q < last; ++q)
    for (const auto& left : triangulations(first, q))
      for (const auto& right : triangulations(q, last)) {
        std::vector<std::array<int, 3>> t = left;
        t.insert(t.end(), right.begin(), right.end());
        t.push_back({first, q, last});
        out.push_back(t);
      }
  return out;
}

// The best worst min dihedral over every triangulation of the ring whose
// tets over it (apex b) and under it (apex a) are all positive: what edge
// removal must find, by brute force; -1 when none is valid.
double best_by_brute_force(const Mesh& m, int n) {
  double best = -1;
  for (const auto& tris : triangulations(0, n - 1)) {
    double worst = 180;
    for (const auto& [p, q, r] : tris) {
      const double *x = m.point(2 + p), *y = m.point(2 + q), *z = m.point(2 + r);
      if (orient3d(x, y, z, m.point(1)) != Sign::Positive || orient3d(y, x, z, m.point(0)) != Sign::Positive) {
        worst = -1;
        break;
      }
      worst = std::min({worst, tet_metrics(x, y, z, m.point(1)).min_dihedral,
                        tet_metrics(y, x, z, m.point(0)).min_dihedral});
    }
    best = std::max(best, worst);
  }
  return best;
}

bool remove_edge_ab(TetComplex& c, FlipContext& ctx) {
  const Index* v = c.tet(0);
  int i = -1, j = -1;
  for (int k = 0; k < 4; ++k) {
    if (v[k] == 0) i = k;
    if (v[k] == 1) j = k;
  }
  return try_edge_removal(c, 0, i, j, ctx);
}

double total_volume(const TetComplex& c) {
  double v = 0;
  for (Index t = 0; t < c.tet_slots(); ++t)
    if (c.alive(t)) {
      const Index* x = c.tet(t);
      v += tet_metrics(c.point(x[0]), c.point(x[1]), c.point(x[2]), c.point(x[3])).volume;
    }
  return v;
}

// Flat stars (a and b near the ring's plane: every star tet a sliver), tall
// ones, and rings with two nodes a few degrees apart (one star tet a sliver
// at the edge), of 4 to 7 nodes: the removal applies exactly when the best
// triangulation beats the star's worst tet, and then gives that
// triangulation's worst: 2n - 4 positive tets filling the star.
TEST(EdgeRemoval, ReplacesTheStarByTheBestTriangulationOfItsRing) {
  const std::vector<std::vector<std::array<double, 2>>> rings = {
      {{0, 1}, {80, 0.7}, {180, 1.2}, {250, 1}},
      {{0, 1}, {72, 1}, {144, 1}, {216, 1}, {288, 1}},
      {{0, 1.3}, {50, 0.8}, {130, 1}, {200, 0.6}, {290, 1.1}},
      {{0, 1}, {60, 1.1}, {120, 0.9}, {180, 1}, {240, 1.2}, {300, 0.8}},
      {{0, 1}, {40, 0.9}, {100, 1.2}, {150, 0.7}, {210, 1}, {260, 1.1}, {320, 0.9}},
      {{0, 1}, {9, 1.1}, {120, 1}, {200, 0.9}, {280, 1}},
      {{0, 1}, {70, 1}, {76, 1}, {180, 1}, {250, 1}, {310, 1}},
      {{0, 1}, {50, 1}, {100, 1}, {106, 1}, {200, 1}, {260, 1}, {310, 1}},
  };
  int removed = 0;
  for (const auto& ring : rings)
    for (double h : {0.08, 0.3, 1.0, 1.5}) {
      const Mesh m = ring_star(ring, h);
      const int n = static_cast<int>(ring.size());
      TetComplex c = TetComplex::from_mesh(m);
      double old_min = 180;
      for (Index t = 0; t < c.tet_slots(); ++t) {
        const Index* x = c.tet(t);
        old_min = std::min(old_min, tet_metrics(c.point(x[0]), c.point(x[1]), c.point(x[2]), c.point(x[3])).min_dihedral);
      }
      const double volume = total_volume(c);
      const double best = best_by_brute_force(m, n);
      FlipContext ctx;
      ctx.rule = FlipRule::Dihedral;
      ctx.radius_edge_bound = 1e9;  // the radius-edge cap out of the way
      const bool done = remove_edge_ab(c, ctx);
      SCOPED_TRACE("n " + std::to_string(n) + " h " + std::to_string(h));
      EXPECT_EQ(done, best > old_min + 1e-9);
      if (!done) {
        EXPECT_EQ(c.live_tet_count(), n);
        continue;
      }
      ++removed;
      EXPECT_EQ(ctx.counts.edge_removal, 1);
      EXPECT_EQ(c.live_tet_count(), 2 * n - 4);
      EXPECT_NEAR(total_volume(c), volume, 1e-12 * volume);
      double new_min = 180;
      for (Index t = 0; t < c.tet_slots(); ++t) {
        if (!c.alive(t)) continue;
        const Index* x = c.tet(t);
        EXPECT_EQ(orient3d(c.point(x[0]), c.point(x[1]), c.point(x[2]), c.point(x[3])), Sign::Positive);
        EXPECT_FALSE(c.slot_of(t, 0) >= 0 && c.slot_of(t, 1) >= 0) << "the edge is gone";
        new_min = std::min(new_min, tet_metrics(c.point(x[0]), c.point(x[1]), c.point(x[2]), c.point(x[3])).min_dihedral);
      }
      EXPECT_NEAR(new_min, best, 1e-9);
    }
  EXPECT_GE(removed, 6);
}

TEST(EdgeRemoval, LeavesAConstrainedEdgeAFaceOfTheRingOrAnotherRuleAlone) {
  const std::vector<std::array<double, 2>> ring = {{0, 1}, {80, 0.7}, {180, 1.2}, {250, 1}};
  FlipContext ctx;
  ctx.rule = FlipRule::Dihedral;
  ctx.radius_edge_bound = 1e9;
  {
    TetComplex c = TetComplex::from_mesh(ring_star(ring, 1.0));
    ASSERT_TRUE(remove_edge_ab(c, ctx));  // the same star, free
  }
  {
    Mesh m = ring_star(ring, 1.0);
    const Index edge[2] = {0, 1};
    m.block(ElementType::Edge).add(edge, 7);
    TetComplex c = TetComplex::from_mesh(m);
    EXPECT_FALSE(remove_edge_ab(c, ctx));
  }
  {
    // A triangle on a face around the edge (an interface there): the ring
    // does not close inside one region.
    Mesh m = ring_star(ring, 1.0);
    const Index tri[3] = {0, 1, 2};
    m.block(ElementType::Triangle).add(tri, 3);
    TetComplex c = TetComplex::from_mesh(m);
    EXPECT_FALSE(remove_edge_ab(c, ctx));
    EXPECT_EQ(c.live_tet_count(), 4);
  }
  {
    TetComplex c = TetComplex::from_mesh(ring_star(ring, 1.0));
    FlipContext quality = ctx;
    quality.rule = FlipRule::Quality;
    EXPECT_FALSE(remove_edge_ab(c, quality));
  }
}

}  // namespace
}  // namespace pam::simplex
