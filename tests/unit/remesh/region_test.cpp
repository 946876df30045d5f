#include "remesh/region.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "../mesh/generated_meshes_test_support.h"
#include "remesh/tet_faces.h"

namespace pam::remesh {
namespace {

Index grid_node(int nx, int ny, int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); }

// The tets of a grid that have node n.
std::vector<Index> tets_at(const Mesh& m, Index n) {
  std::vector<Index> out;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e)
    if (std::find(t.element(e), t.element(e) + 4, n) != t.element(e) + 4) out.push_back(static_cast<Index>(e));
  return out;
}

TEST(TetFaces, WallsAreTheBoundaryTheTrianglesAndTheRefChanges) {
  Mesh m = test::tet_grid(2, 1, 1);
  const TetFaces plain = tet_faces(m);
  std::size_t walls = 0, boundary = 0;
  for (std::size_t s = 0; s < plain.wall.size(); ++s) {
    walls += plain.wall[s];
    boundary += plain.neighbor[s] == kNoIndex;
  }
  EXPECT_EQ(walls, boundary);  // one volume, triangles only on the boundary
  EXPECT_EQ(boundary, 2u * 10u);  // 10 unit squares, two triangles each
  // The second cube in volume 2: its six tets meet the first's across two faces.
  ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 6; e < 12; ++e) t.refs[e] = 2;
  const TetFaces two = tet_faces(m);
  walls = 0;
  for (std::uint8_t w : two.wall) walls += w;
  EXPECT_EQ(walls, boundary + 4);  // both sides of the two interface faces
}

TEST(Region, RingsTakeEveryTetAtTheRegionsNodes) {
  const Mesh m = test::tet_grid(4, 4, 4);
  const TetFaces f = tet_faces(m);
  std::vector<std::uint8_t> in(m.block(ElementType::Tetrahedron).size(), 0);
  const Index centre = grid_node(4, 4, 2, 2, 2);
  const auto star = tets_at(m, centre);
  in[static_cast<std::size_t>(star.front())] = 1;
  add_node_rings(f, m, in, 1);
  // Every tet of the first one's four nodes, the centre's star among them.
  for (Index t : star) EXPECT_EQ(in[static_cast<std::size_t>(t)], 1);
}

TEST(Region, TwoTetsTouchingAtANodeAreGrownToOneFan) {
  const Mesh m = test::tet_grid(4, 4, 4);
  const TetFaces f = tet_faces(m);
  const ElementBlock& tets = m.block(ElementType::Tetrahedron);
  const Index centre = grid_node(4, 4, 2, 2, 2);
  // Two tets of the centre's star that share only the centre.
  const auto star = tets_at(m, centre);
  Index a = star.front(), b = kNoIndex;
  for (Index t : star) {
    int shared = 0;
    for (int i = 0; i < 4; ++i)
      shared += std::find(tets.element(static_cast<std::size_t>(a)), tets.element(static_cast<std::size_t>(a)) + 4,
                          tets.element(static_cast<std::size_t>(t))[i]) != tets.element(static_cast<std::size_t>(a)) + 4;
    if (shared == 1) {
      b = t;
      break;
    }
  }
  ASSERT_NE(b, kNoIndex);
  std::vector<std::uint8_t> in(tets.size(), 0);
  in[static_cast<std::size_t>(a)] = in[static_cast<std::size_t>(b)] = 1;
  const Region r = manifold_region(f, m, in);
  EXPECT_GT(r.pinched_vertices, 0);
  // The pinch at the centre went inside: the region is its whole star, one part.
  for (Index t : star) EXPECT_EQ(r.in_region[static_cast<std::size_t>(t)], 1);
  ASSERT_EQ(r.parts.size(), 1u);
  EXPECT_EQ(r.parts[0].tets.size(), star.size());
  EXPECT_EQ(r.parts[0].surface.size(), star.size());  // a star's boundary: one outer face per tet
}

TEST(Region, TwoTetsSharingAnEdgeOnlyAreGrown) {
  const Mesh m = test::tet_grid(4, 4, 4);
  const TetFaces f = tet_faces(m);
  const ElementBlock& tets = m.block(ElementType::Tetrahedron);
  // Two tets sharing exactly two nodes.
  Index a = 0, b = kNoIndex;
  a = tets_at(m, grid_node(4, 4, 2, 2, 2)).front();
  for (std::size_t t = 0; t < tets.size() && b == kNoIndex; ++t) {
    int shared = 0;
    for (int i = 0; i < 4; ++i)
      shared += std::find(tets.element(static_cast<std::size_t>(a)), tets.element(static_cast<std::size_t>(a)) + 4,
                          tets.element(t)[i]) != tets.element(static_cast<std::size_t>(a)) + 4;
    if (shared == 2) b = static_cast<Index>(t);
  }
  ASSERT_NE(b, kNoIndex);
  std::vector<std::uint8_t> in(tets.size(), 0);
  in[static_cast<std::size_t>(a)] = in[static_cast<std::size_t>(b)] = 1;
  const Region r = manifold_region(f, m, in);
  EXPECT_GT(r.pinched_edges + r.pinched_vertices, 0);
  EXPECT_GT(r.tets(), 2);
}

}  // namespace
}  // namespace pam::remesh
