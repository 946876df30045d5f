#include "refine/encroachment.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/generated_meshes_test_support.h"

namespace pam::refine {
namespace {

using simplex::SurfaceTriangle;
using simplex::triangle_barycentric;

// A surface triangle of the box's bottom (every node at z <= 0, the
// bottom's nodes moved or not) with a node at the given x, y; the first one.
Index bottom_triangle_at(const TetComplex& c, double x, double y) {
  for (Index i = 0; i < static_cast<Index>(c.triangles.size()); ++i) {
    bool bottom = true, at = false;
    for (Index n : c.triangles[i].nodes) {
      bottom = bottom && c.point(n)[2] <= 0;
      at = at || (c.point(n)[0] == x && c.point(n)[1] == y);
    }
    if (bottom && at) return i;
  }
  return kNoIndex;
}

TEST(LocateOnSurface, LongWalkEndsOnTheTriangleUnderThePoint) {
  // From one corner of the bottom face to near the other: a walk of many
  // steps (past several of the loop check's marks), ending where the point is.
  const TetComplex c = TetComplex::from_mesh(test::tet_grid(12, 12, 2));
  const Index start = bottom_triangle_at(c, 0, 0);
  ASSERT_NE(start, kNoIndex);
  const double p[3] = {10.3, 10.6, -0.5};
  const SurfaceLocation loc = locate_on_surface(c, start, p);
  ASSERT_NE(loc.triangle, kNoIndex);
  EXPECT_EQ(loc.edge, kNoIndex);
  const SurfaceTriangle& s = c.triangles[loc.triangle];
  EXPECT_EQ(s.ref, c.triangles[start].ref);
  const auto l = triangle_barycentric(c.point(s.nodes[0]), c.point(s.nodes[1]), c.point(s.nodes[2]), p);
  for (double li : l) EXPECT_GE(li, -1e-12);
}

TEST(LocateOnSurface, StopsAtTheModelEdgeOnTheWay) {
  const TetComplex c = TetComplex::from_mesh(test::tet_grid(6, 6, 2));
  const Index start = bottom_triangle_at(c, 0, 0);
  ASSERT_NE(start, kNoIndex);
  const double p[3] = {3.2, 8.0, 0};  // beyond the face's side y = 6
  const SurfaceLocation loc = locate_on_surface(c, start, p);
  EXPECT_EQ(loc.triangle, kNoIndex);
  ASSERT_NE(loc.edge, kNoIndex);
  for (Index n : c.edges[loc.edge].nodes) EXPECT_EQ(c.point(n)[1], 6.0);
}

TEST(LocateOnSurface, AWalkThatLoopsFindsNothing) {
  // The bottom face folded along x = 3 (that line of nodes moved down):
  // seen from a point far below the fold, each triangle beside it puts the
  // point past the fold, on the other side, so the walk goes back and forth
  // and no triangle holds the point's projection.
  Mesh m = test::tet_grid(6, 6, 2);
  for (std::size_t v = 0; v < m.node_count(); ++v) {
    double* x = m.point(static_cast<Index>(v));
    if (x[0] == 3 && x[2] == 0 && x[1] > 0 && x[1] < 6) x[2] = -1;
  }
  const TetComplex c = TetComplex::from_mesh(m);
  const Index start = bottom_triangle_at(c, 2, 3);
  ASSERT_NE(start, kNoIndex);
  const double p[3] = {3.0, 3.1, -40};
  const SurfaceLocation loc = locate_on_surface(c, start, p);
  EXPECT_EQ(loc.triangle, kNoIndex);
  EXPECT_EQ(loc.edge, kNoIndex);
}

}  // namespace
}  // namespace pam::refine
