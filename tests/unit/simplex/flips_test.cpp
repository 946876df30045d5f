#include "simplex/flips.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "geom/predicates.h"
#include "mesh/mesh.h"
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

}  // namespace
}  // namespace pam::simplex
