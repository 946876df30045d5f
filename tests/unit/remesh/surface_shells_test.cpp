#include "remesh/surface_shells.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "model/box_geometry.h"

namespace pam::remesh {
namespace {

// The triangles of `box` (box_geometry: outward-turned) appended to
// `mesh`, its nodes shifted by `at`, turned inward when `inward`.
void add_box(Mesh& mesh, std::vector<std::array<Index, 3>>& tris, const Mesh& box, double at, bool inward) {
  const Index first = static_cast<Index>(mesh.node_count());
  for (std::size_t n = 0; n < box.node_count(); ++n) {
    const double* p = box.point(static_cast<Index>(n));
    mesh.add_node(p[0] + at, p[1] + at, p[2] + at);
  }
  const ElementBlock& t = box.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    tris.push_back(inward ? std::array<Index, 3>{first + v[0], first + v[2], first + v[1]}
                          : std::array<Index, 3>{first + v[0], first + v[1], first + v[2]});
  }
}

TEST(SurfaceShells, ABoxWithACavityIsTwoShellsTheOuterEnclosingThePartAndTheCavityNegative) {
  Mesh mesh;
  std::vector<std::array<Index, 3>> tris;
  // A part between a 4-cube and a 2-cube inside it, on the triangles'
  // positive side: the outer box turned inward, the cavity's outward.
  add_box(mesh, tris, test::box_geometry({4, 4, 4}, 2), 0, true);
  add_box(mesh, tris, test::box_geometry({2, 2, 2}, 2), 1, false);
  const SurfaceShells s = surface_shells(mesh, tris);
  ASSERT_EQ(s.volume.size(), 2u);
  EXPECT_EQ(s.outer, 0u);
  EXPECT_NEAR(s.volume[0], 64.0, 1e-9);
  EXPECT_NEAR(s.volume[1], -8.0, 1e-9);
  for (std::size_t t = 0; t < tris.size(); ++t) EXPECT_EQ(s.shell[t], t < tris.size() / 2 ? 0 : 1) << t;
}

TEST(SurfaceShells, TheOuterShellIsTheLargestWhereverItIsListed) {
  Mesh mesh;
  std::vector<std::array<Index, 3>> tris;
  add_box(mesh, tris, test::box_geometry({2, 2, 2}, 1), 1, false);
  add_box(mesh, tris, test::box_geometry({4, 4, 4}, 1), 0, true);
  const SurfaceShells s = surface_shells(mesh, tris);
  ASSERT_EQ(s.volume.size(), 2u);
  EXPECT_EQ(s.outer, 1u);
  EXPECT_NEAR(s.volume[1], 64.0, 1e-9);
}

}  // namespace
}  // namespace pam::remesh
