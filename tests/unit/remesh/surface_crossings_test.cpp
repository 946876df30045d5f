#include "remesh/surface_crossings.h"

#include <gtest/gtest.h>

#include <array>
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

}  // namespace
}  // namespace pam::remesh
