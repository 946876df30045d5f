#include "remesh/fill_hole.h"

#include <gtest/gtest.h>

#include <vector>

#include "../mesh/generated_meshes_test_support.h"
#include "remesh/orientation.h"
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

// A part that is the box without its centre cube: its surface has two
// closed shells, the box's and the cube's (the cube's faces turned into
// the cube, the part on their positive side). TetGen would mesh the cube
// too, and the volume check refuse the filling; the cube is given to it as
// a hole, so the part fills around it, conforming to the kept cube's faces.
// (manifold_region never makes such a part from kept tets: it takes an
// enclosed cube in; a volume around another volume's, as a box around a
// sphere filled whole, is one.) This fails without the hole.
TEST(FillHole, AShellAroundACavityIsFilledAroundIt) {
  const Mesh m = test::tet_grid(3, 3, 3);
  const TetFaces f = tet_faces(m);
  const std::vector<std::uint8_t> shell = all_but_the_centre_cube(m);
  const Region r = manifold_region(f, m, shell);
  ASSERT_EQ(r.parts.size(), 1u);
  EXPECT_EQ(r.enclosed_tets, 6);
  EXPECT_EQ(r.tets(), static_cast<std::int64_t>(shell.size()));
  RegionPart part = r.parts[0];
  part.tets.clear();
  const ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (std::size_t t = 0; t < shell.size(); ++t) {
    if (!shell[t]) continue;
    part.tets.push_back(static_cast<Index>(t));
    for (int k = 0; k < 4; ++k) {
      const Index u = f.across(static_cast<Index>(t), k);
      if (u != kNoIndex && !shell[static_cast<std::size_t>(u)]) part.surface.push_back(tet_face(tets.element(t), k));
    }
  }
  const HoleFilling h = fill_hole(m, part, unit_sizes(m), {.radius_edge = 2.5, .min_dihedral = 10},
                                  static_cast<Index>(m.node_count()));
  ASSERT_EQ(h.failure, "");
  EXPECT_EQ(h.switches, "pYq2.5/10mQ");
  const auto point = [&](Index n) {
    return n < static_cast<Index>(m.node_count()) ? m.point(n)
                                                 : h.new_points.data() + 3 * static_cast<std::size_t>(n - static_cast<Index>(m.node_count()));
  };
  double volume = 0;
  for (const auto& t : h.tets) {
    double c[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) c[d] += point(t[k])[d] / 4;
    EXPECT_FALSE(c[0] > 1 && c[0] < 2 && c[1] > 1 && c[1] < 2 && c[2] > 1 && c[2] < 2) << "a new tet in the cavity";
    volume += signed_volume(point(t[0]), point(t[1]), point(t[2]), point(t[3]));
  }
  EXPECT_NEAR(volume, 26.0, 1e-9);
  // The whole box fills as well.
  const HoleFilling whole = fill_hole(m, r.parts[0], unit_sizes(m), {.radius_edge = 2.5, .min_dihedral = 10},
                                      static_cast<Index>(m.node_count()));
  EXPECT_EQ(whole.failure, "");
}

}  // namespace
}  // namespace pam::remesh
