#include "hex/sweep_detection.h"

#include <gtest/gtest.h>

#include "hex/hex_validity.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

// A 2 x 2 x 4 block stretched 3 times along z; the top two layers are
// volume 2 when `two_parts`.
HexMesh stretched_block(bool two_parts) {
  Mesh m = test::hex_grid(2, 2, 4);
  for (std::size_t n = 0; n < m.node_count(); ++n) m.coords[3 * n + 2] *= 3;
  if (two_parts) {
    ElementBlock& hb = m.block(ElementType::Hexahedron);
    for (std::size_t e = 8; e < hb.size(); ++e) hb.refs[e] = 2;
  }
  return hex_mesh_from(m, "block");
}

TEST(SweepDetection, AStretchedBlockIsASweepAlongItsStretch) {
  const HexMesh h = stretched_block(false);
  const SweepPart s = find_sweep(h, 1);
  ASSERT_TRUE(s.sweep) << s.reason;
  EXPECT_EQ(s.layers, 4);
  EXPECT_EQ(s.columns.size(), 9u);
  EXPECT_EQ(s.hexes.size(), 16u);
  for (const std::vector<Index>& c : s.columns) {
    ASSERT_EQ(c.size(), 5u);
    EXPECT_DOUBLE_EQ(h.points[c.back()][2] - h.points[c.front()][2], 12.0);  // source at z 0 or 12, all alike
    EXPECT_DOUBLE_EQ(h.points[c.front()][2], h.points[s.columns.front().front()][2]);
  }
  // The box's faces: z- 5, z+ 6, the sides 1 to 4; which of z- and z+ is
  // the source follows the first hex's orientation.
  std::vector<Ref> ends{s.source_faces.front(), s.target_faces.front()};
  std::sort(ends.begin(), ends.end());
  EXPECT_EQ(ends, (std::vector<Ref>{5, 6}));
  EXPECT_EQ(s.source_faces.size(), 1u);
  EXPECT_EQ(s.linking_faces, (std::vector<Ref>{1, 2, 3, 4}));
  EXPECT_TRUE(s.source_neighbours.empty());
  EXPECT_TRUE(s.linking_neighbours.empty());
  ASSERT_EQ(s.distribution.size(), 5u);
  for (int l = 0; l <= 4; ++l) EXPECT_NEAR(s.distribution[l], l / 4.0, 1e-12);
  EXPECT_NEAR(s.length, 12.0, 1e-12);
  EXPECT_NEAR(s.layer_thickness(), 3.0, 1e-12);
  EXPECT_NEAR(s.source_edge_length, 1.0, 1e-12);
  for (Index e : s.hexes) EXPECT_EQ(s.hex_direction[e], 2);
  // The same columns and source quads measured at other positions (the
  // mesh the part was copied from): here the block twice as large.
  EXPECT_EQ(s.source_quads.size(), 4u);
  std::vector<double> twice;
  for (const Vec3& p : h.points)
    for (double x : p) twice.push_back(2 * x);
  EXPECT_NEAR(columns_length(s, twice), 24.0, 1e-12);
  EXPECT_NEAR(source_edge_length(s, twice), 2.0, 1e-12);
}

TEST(SweepDetection, APartOfTheMeshIsFoundByItsRefWithItsNeighbour) {
  const HexMesh h = stretched_block(true);
  EXPECT_EQ(hex_volumes(h), (std::vector<Ref>{1, 2}));
  const SweepPart s = find_sweep(h, 2);
  ASSERT_TRUE(s.sweep) << s.reason;
  EXPECT_EQ(s.layers, 2);
  EXPECT_EQ(s.hexes.size(), 8u);
  // The face it shares with volume 1 has no quad: one end has volume 1
  // across it, the other is the box's z+ (6).
  const bool source_shared = !s.source_neighbours.empty();
  EXPECT_EQ(source_shared ? s.source_neighbours : s.target_neighbours, (std::vector<Ref>{1}));
  EXPECT_EQ(source_shared ? s.target_faces : s.source_faces, (std::vector<Ref>{6}));
  EXPECT_TRUE(s.linking_neighbours.empty());
  const SweepPart none = find_sweep(h, 7);
  EXPECT_FALSE(none.sweep);
  EXPECT_NE(none.reason.find("no hexahedron has ref 7"), std::string::npos) << none.reason;
}

// A cube meshed as a cube inside a cube: the inner hex and one hex between
// each of its faces and the outer cube's. The layers around the inner hex
// turn at every edge of it, so no direction sweeps the whole.
Mesh cube_in_cube() {
  Mesh m;
  m.dimension = 3;
  for (int inner = 1; inner >= 0; --inner)
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const double lo = inner ? 1 : 0, hi = inner ? 2 : 3;
          m.add_node(i ? hi : lo, j ? hi : lo, k ? hi : lo);
        }
  // Node (i, j, k) of the inner cube is i + 2j + 4k, of the outer 8 + that.
  const auto corner = [](int i, int j, int k) { return static_cast<Index>(i + 2 * j + 4 * k); };
  const auto add = [&m](std::array<Index, 8> v) {
    m.block(ElementType::Hexahedron).add(v.data(), 1);
  };
  add({corner(0, 0, 0), corner(1, 0, 0), corner(1, 1, 0), corner(0, 1, 0), corner(0, 0, 1), corner(1, 0, 1),
       corner(1, 1, 1), corner(0, 1, 1)});
  // Per face of the inner cube (axis, side): its quad seen from outside,
  // then the outer cube's quad over it.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::array<Index, 4> q{};
      const int steps[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int c = 0; c < 4; ++c) {
        int p[3];
        p[axis] = side;
        p[u] = steps[c][0];
        p[v] = steps[c][1];
        q[c] = corner(p[0], p[1], p[2]);
      }
      // (u, v, axis) is right-handed, so q's normal points along +axis:
      // on side 0 reverse it so the inner quad's normal points outward.
      if (side == 0) std::swap(q[1], q[3]);
      add({q[0], q[1], q[2], q[3], q[0] + 8, q[1] + 8, q[2] + 8, q[3] + 8});
      const Index outer[4] = {q[0] + 8, q[1] + 8, q[2] + 8, q[3] + 8};
      m.block(ElementType::Quadrilateral).add(outer, 2 * axis + side + 1);
    }
  return m;
}

TEST(SweepDetection, ACubeInACubeIsRefusedWhereItsLayersTurn) {
  const HexMesh h = hex_mesh_from(cube_in_cube(), "cube in cube");
  ASSERT_EQ(h.hexes.size(), 7u);
  EXPECT_GT(min_scaled_jacobian(h), 0.0);  // a valid mesh, only not a sweep
  const SweepPart s = find_sweep(h, 1);
  EXPECT_FALSE(s.sweep);
  EXPECT_NE(s.reason.find("not a sweep"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("the layers turn"), std::string::npos) << s.reason;
}

}  // namespace
}  // namespace pam::hex
