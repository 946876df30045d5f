#include "simplex/tri_locate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "geom/predicates.h"
#include "mesh/mesh.h"
#include "simplex/simplex_geometry.h"

namespace pam::simplex {
namespace {

// The walk as it was before the cycle check: every step of the budget
// taken, the last one's triangle reported when it ends Lost. locate() must
// answer exactly as this does.
TriLocated walk_the_budget(const TriComplex& c, Index start, const Vec3& p) {
  TriLocated out;
  Index t = start, previous = kNoIndex;
  const Index max_steps = 4 * c.slots() + 16;
  for (Index step = 0; step < max_steps; ++step) {
    const auto& v = c.tri(t).nodes;
    out.tri = t;
    out.barycentric = triangle_barycentric(c.vec(v[0]), c.vec(v[1]), c.vec(v[2]), p);
    int sign[3];
    for (int k = 0; k < 3; ++k) {
      const double b = out.barycentric[k];
      sign[k] = b > 1e-9 ? 1 : b < -1e-9 ? -1 : 0;
    }
    int cross = -1;
    for (int k = 0; k < 3; ++k)
      if (sign[k] < 0 && (cross < 0 || out.barycentric[k] < out.barycentric[cross])) cross = k;
    if (cross >= 0 && previous != kNoIndex && c.tri(t).neighbours[cross] == previous)
      for (int k = 0; k < 3; ++k)
        if (k != cross && sign[k] < 0) {
          cross = k;
          break;
        }
    if (cross < 0) {
      out.where = TriLocation::Inside;  // (or on a side or node: the tests below only compare Lost walks)
      return out;
    }
    const Index u = c.tri(t).neighbours[cross];
    if (u == kNoIndex || c.constrained(t, cross)) {
      out.where = TriLocation::Blocked;
      out.side = cross;
      return out;
    }
    previous = t;
    t = u;
  }
  out.where = TriLocation::Lost;
  return out;
}

// A closed surface, an octahedron with each face split in four: a walk
// toward a point off it has no border to stop at.
Mesh split_octahedron() {
  Mesh m;
  m.dimension = 3;
  const double r[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& p : r) m.add_node(p[0], p[1], p[2], 0);
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  ElementBlock& tris = m.block(ElementType::Triangle);
  std::map<std::pair<Index, Index>, Index> midpoint;
  const auto mid = [&](Index a, Index b) {
    const auto key = std::minmax(a, b);
    if (const auto it = midpoint.find(key); it != midpoint.end()) return it->second;
    const double* p = m.point(a);
    const double* q = m.point(b);
    m.add_node(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]), 0);
    return midpoint[key] = static_cast<Index>(m.node_count() - 1);
  };
  for (const auto& f : faces) {
    const Index a = f[0], b = f[1], c = f[2], ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    for (const std::array<Index, 3> t : {std::array<Index, 3>{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}})
      tris.add(t.data(), 1);
  }
  return m;
}

TEST(TriLocate, AWalkRoundACycleEndsLostWhereTheWholeBudgetWouldHaveEnded) {
  const TriComplex c = TriComplex::from_mesh(split_octahedron(), false);
  int lost = 0, compared = 0;
  for (int i = 0; i < 200; ++i) {
    // Points well off the surface, in every direction, from every start.
    const double a = 0.37 * i, b = 0.11 * i;
    const Vec3 p{3 * std::cos(a) * std::cos(b), 3 * std::sin(a) * std::cos(b), 3 * std::sin(b)};
    const Index start = static_cast<Index>(i % c.slots());
    const TriLocated got = locate(c, start, p);
    const TriLocated want = walk_the_budget(c, start, p);
    if (want.where != TriLocation::Lost) {
      EXPECT_NE(got.where, TriLocation::Lost) << "point " << i;
      continue;
    }
    ++lost;
    ++compared;
    EXPECT_EQ(got.where, TriLocation::Lost) << "point " << i;
    EXPECT_EQ(got.tri, want.tri) << "point " << i;
    EXPECT_EQ(got.barycentric, want.barycentric) << "point " << i;
  }
  // The comparison means something only if some walks do go round.
  EXPECT_GT(lost, 10);
  EXPECT_GT(compared, 0);
}

}  // namespace
}  // namespace pam::simplex
