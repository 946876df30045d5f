#include "hex/resweep.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hex/hex_lineage.h"
#include "hex/hex_validity.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

// A 2 x 2 x 4 block stretched 3 times along z; hexes from layer `from` up
// are volume 2.
Mesh two_part_block(int from) {
  Mesh m = test::hex_grid(2, 2, 4);
  for (std::size_t n = 0; n < m.node_count(); ++n) m.coords[3 * n + 2] *= 3;
  ElementBlock& hb = m.block(ElementType::Hexahedron);
  for (std::size_t e = 4 * static_cast<std::size_t>(from); e < hb.size(); ++e) hb.refs[e] = 2;
  return m;
}

TEST(Resweep, TheUpperPartSweptAgainWithCubesKeepsTheLowerOne) {
  const Mesh input = two_part_block(2);
  HexMesh h = hex_mesh_from(input, "block");
  const SweepPart part = find_sweep(h, 2);
  ASSERT_TRUE(part.sweep) << part.reason;
  ASSERT_EQ(part.layers, 2);
  EXPECT_EQ(resweep_layers(part.length, 1.0), 6);
  const ResweepResult r = resweep(h, part, 6, nullptr);
  ASSERT_TRUE(r.applied) << r.reason;
  EXPECT_EQ(r.hexes_removed, 8u);
  EXPECT_EQ(r.hexes_added, 24u);
  EXPECT_EQ(r.nodes_removed, 9u);  // the one inner level of 3 x 3 columns
  EXPECT_EQ(r.nodes_added, 45u);   // five inner levels
  EXPECT_EQ(h.hexes.size(), 32u);
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  EXPECT_NEAR(r.min_scaled_jacobian_after, 1.0, 1e-12);
  // Every hex of volume 1 is where it was, with its nodes.
  std::size_t kept = 0;
  for (std::size_t e = 0; e < h.hexes.size(); ++e) {
    if (h.hex_refs[e] != 1) continue;
    ++kept;
    ASSERT_NE(h.hex_source[e], kNoIndex);
    const Index source = h.hex_source[e] - static_cast<Index>(input.cell_offset(ElementType::Hexahedron));
    for (int c = 0; c < 8; ++c) {
      EXPECT_EQ(h.hexes[e][c], input.block(ElementType::Hexahedron).element(source)[c]);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(h.points[h.hexes[e][c]][k], input.point(h.hexes[e][c])[k]);
    }
  }
  EXPECT_EQ(kept, 8u);
  // The new layers are cubes: each new node one unit above the last, on the
  // entity of its column (box edges, faces, inside).
  for (std::size_t n = input.node_count(); n < h.node_count(); ++n) {
    const double z = h.points[n][2];
    EXPECT_NEAR(z - std::round(z), 0.0, 1e-12);
    EXPECT_GT(z, 6.0);
    EXPECT_LT(z, 12.0);
    const bool x_side = h.points[n][0] == 0 || h.points[n][0] == 2, y_side = h.points[n][1] == 0 || h.points[n][1] == 2;
    EXPECT_EQ(h.entities[n].dim, 3 - x_side - y_side);
    // Made of the old nodes of its column around it (one where it falls on
    // an old level: z 9), weights summing to 1.
    ASSERT_EQ(h.origins[n].nodes.size(), z == 9.0 ? 1u : 2u);
    double sum = 0;
    for (double w : h.origins[n].weights) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-15);
  }
  // The boundary quads along the sweep come back per new layer: 8 side
  // quads a layer, refs kept.
  std::size_t side_quads = 0;
  for (std::size_t q = 0; q < h.quads.size(); ++q) side_quads += h.quad_refs[q] <= 4;
  EXPECT_EQ(side_quads, 4u * 2u * (2u + 6u));
  // The lineage: the old inner nodes deleted, the new ones inserted.
  std::vector<Index> old_to_new;
  const Mesh out = to_mesh(h, &old_to_new);
  const lineage::Lineage l = sheet_lineage(input, h, old_to_new, nullptr);
  ASSERT_EQ(l.removed_nodes.size(), 9u);
  for (const lineage::RemovedNode& x : l.removed_nodes) EXPECT_EQ(x.fate, lineage::NodeFate::Deleted);
  EXPECT_EQ(out.node_count(), input.node_count() - 9 + 45);
}

TEST(Resweep, TheUnsmoothedCopyPutsThePartsEndsBackSoTheRestIsAsCopied) {
  const Mesh input = two_part_block(2);
  HexMesh h = hex_mesh_from(input, "block");
  // A smoothing moved the middle node of the face the parts share (z 6)
  // and one of volume 1's own.
  const Index shared = 4 + 9 * 2, own = 4 + 9 * 1;
  h.points[shared][0] += 0.1;
  h.points[own][0] += 0.1;
  const SweepPart part = find_sweep(h, 2);
  ASSERT_TRUE(part.sweep) << part.reason;
  const ResweepResult r = resweep(h, part, 4, nullptr, &input.coords);
  ASSERT_TRUE(r.applied) << r.reason;
  EXPECT_EQ(h.points[shared][0], input.point(shared)[0]);  // back where the copy had it
  EXPECT_EQ(h.points[own][0], input.point(own)[0] + 0.1);  // not the part's: left as it was
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
}

TEST(Resweep, ASingleLayerPartGetsItsColumnsEntitiesFromTheElementsAlongIt) {
  const Mesh input = two_part_block(3);
  HexMesh h = hex_mesh_from(input, "block");
  const SweepPart part = find_sweep(h, 2);
  ASSERT_TRUE(part.sweep) << part.reason;
  ASSERT_EQ(part.layers, 1);
  const ResweepResult r = resweep(h, part, 3, nullptr);
  ASSERT_TRUE(r.applied) << r.reason;
  EXPECT_EQ(h.hexes.size(), 12u + 12u);
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  std::size_t on_edges = 0, on_faces = 0, inside = 0;
  for (std::size_t n = input.node_count(); n < h.node_count(); ++n) {
    on_edges += h.entities[n].dim == 1;
    on_faces += h.entities[n].dim == 2;
    inside += h.entities[n].dim == 3;
  }
  EXPECT_EQ(on_edges, 4u * 2u);
  EXPECT_EQ(on_faces, 4u * 2u);
  EXPECT_EQ(inside, 2u);
  EXPECT_EQ(h.edges.size(), 32u - 4u + 12u);  // each of the four vertical box edges: its top segment -> 3
}

TEST(Resweep, APartWhoseLinkingFacesTheRestSharesIsRefused) {
  Mesh m = test::hex_grid(2, 2, 4);
  for (std::size_t n = 0; n < m.node_count(); ++n) m.coords[3 * n + 2] *= 3;
  ElementBlock& hb = m.block(ElementType::Hexahedron);
  for (std::size_t e = 0; e < hb.size(); ++e)
    if (e % 2 == 0) hb.refs[e] = 2;  // the x < 1 half: a column of 2 x 4 hexes beside volume 1
  HexMesh h = hex_mesh_from(m, "block");
  const HexMesh before = h;
  const SweepPart part = find_sweep(h, 2);
  ASSERT_TRUE(part.sweep) << part.reason;
  EXPECT_EQ(part.layers, 4);
  EXPECT_EQ(part.linking_neighbours, (std::vector<Ref>{1}));
  const ResweepResult r = resweep(h, part, 12, nullptr);
  EXPECT_FALSE(r.applied);
  EXPECT_NE(r.reason.find("linking faces meet hexes of volume 1"), std::string::npos) << r.reason;
  EXPECT_EQ(h.hexes, before.hexes);
}

}  // namespace
}  // namespace pam::hex
