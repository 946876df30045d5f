#include "remesh/fill_hole.h"

#include <gtest/gtest.h>

#include <vector>

#include "../mesh/generated_meshes_test_support.h"
#include "remesh/region.h"
#include "remesh/tet_faces.h"

namespace pam::remesh {
namespace {

// The tets of a 3x3x3 grid whose centroid lies in cube (1, 1, 1).
std::vector<std::uint8_t> all_but_the_centre_cube(const Mesh& m) {
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  std::vector<std::uint8_t> in(t.size(), 1);
  for (std::size_t e = 0; e < t.size(); ++e) {
    double c[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) c[d] += m.point(t.element(e)[k])[d] / 4;
    if (c[0] > 1 && c[0] < 2 && c[1] > 1 && c[1] < 2 && c[2] > 1 && c[2] < 2) in[e] = 0;
  }
  return in;
}

std::vector<double> unit_sizes(const Mesh& m) { return std::vector<double>(m.node_count(), 1.0); }

TEST(FillHole, AWholeBoxIsFilledWithItsSurfaceKept) {
  const Mesh m = test::tet_grid(3, 3, 3);
  const TetFaces f = tet_faces(m);
  const Region r = manifold_region(f, m, std::vector<std::uint8_t>(m.block(ElementType::Tetrahedron).size(), 1));
  ASSERT_EQ(r.parts.size(), 1u);
  EXPECT_EQ(r.parts[0].surface.size(), 2u * 9u * 6u);
  const HoleFilling h = fill_hole(m, r.parts[0], unit_sizes(m), {}, static_cast<Index>(m.node_count()));
  EXPECT_EQ(h.failure, "");
  EXPECT_GT(h.tets.size(), 0u);
  EXPECT_EQ(h.switches, "pYq2.5mQ");
}

TEST(FillHole, AShellAroundKeptTetsIsRefused) {
  // The region is the box without its centre cube: one part whose surface
  // has two pieces, the box's and the cube's. TetGen meshes the cube too;
  // the check finds the filling's volume larger than the hole's.
  const Mesh m = test::tet_grid(3, 3, 3);
  const TetFaces f = tet_faces(m);
  const Region r = manifold_region(f, m, all_but_the_centre_cube(m));
  ASSERT_EQ(r.parts.size(), 1u);
  EXPECT_EQ(r.pinched_edges + r.pinched_vertices, 0);
  const HoleFilling h = fill_hole(m, r.parts[0], unit_sizes(m), {.radius_edge = 2.5, .min_dihedral = 10},
                                  static_cast<Index>(m.node_count()));
  EXPECT_NE(h.failure, "");
  EXPECT_EQ(h.switches, "pYq2.5/10mQ");
}

}  // namespace
}  // namespace pam::remesh
