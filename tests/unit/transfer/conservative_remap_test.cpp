#include "transfer/conservative_remap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "hex/hex_lineage.h"
#include "hex/sheet_removal.h"
#include "hex/sheet_split.h"
#include "lineage/compose.h"
#include "mesh/generated_meshes_test_support.h"
#include "refine/refine_tets.h"
#include "simplex/simplex_test_support.h"
#include "transfer/lineage_mixes.h"
#include "transfer/cell_tets.h"
#include "transfer/region_integrals.h"
#include "transfer/tet_intersection.h"
#include "transfer/transfer.h"

namespace pam::transfer {
namespace {

Tet tet_of(const double* coords, const Index* n) {
  Tet t;
  for (int k = 0; k < 4; ++k) t[static_cast<std::size_t>(k)] = to_vec3(coords + 3 * static_cast<std::size_t>(n[k]));
  return t;
}

// A stretched, refined box with two regions (x below and above the middle).
struct Refined {
  Mesh original, out;
  lineage::Lineage l;
  Refined() {
    original = test::displaced_box(3, 0.2, 4);
    ElementBlock& tets = original.block(ElementType::Tetrahedron);
    for (std::size_t e = 0; e < tets.size(); ++e) {
      double x = 0;
      for (int k = 0; k < 4; ++k) x += original.point(tets.element(e)[k])[0] / 4;
      tets.refs[e] = x < 1.5 ? 1 : 2;
    }
    Mesh moved = original;
    for (std::size_t k = 0; k < moved.coords.size(); k += 3) moved.coords[k] *= 1.5;
    refine::RefineOptions o;
    o.radius_edge = 1.2;
    const refine::RefineResult r = refine::refine_tets(moved, nullptr, o);
    out = r.mesh;
    l = lineage::compose(lineage::same_connectivity("reassign", original, moved),
                         lineage::with_insertions("refine", moved, r.mesh, r.insertions, r.element_source));
  }
};

TEST(ConservativeRemap, EveryRemovedTetFallsInOneCavityOfItsRegion) {
  const Refined c;
  const std::vector<double> material = mixed_coordinates(c.original, lineage_mixes(c.l, MergedNodes::Keep));
  const RemapPlan plan = conservative_plan(c.original, c.out, c.l.element_source, material, 1);
  ASSERT_GT(plan.cavities.size(), 1u);
  EXPECT_EQ(plan.old_cells_without_cavity, 0);
  const ElementBlock& old_tets = c.original.block(ElementType::Tetrahedron);
  std::vector<int> seen(old_tets.size(), 0);
  for (const RemapPlan::Cavity& cav : plan.cavities)
    for (Index o : cav.old_cells) {
      ++seen[static_cast<std::size_t>(o)];
      EXPECT_EQ(old_tets.refs[static_cast<std::size_t>(o)], cav.ref);
    }
  std::vector<std::uint8_t> kept(old_tets.size(), 0);
  const std::size_t off = c.out.cell_offset(ElementType::Tetrahedron), old_off = c.original.cell_offset(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < c.out.block(ElementType::Tetrahedron).size(); ++e)
    if (c.l.element_source[off + e] != kNoIndex) kept[static_cast<std::size_t>(c.l.element_source[off + e]) - old_off] = 1;
  for (std::size_t o = 0; o < old_tets.size(); ++o) EXPECT_EQ(seen[o], kept[o] ? 0 : 1) << o;
  // The shared volumes of a created tet never exceed its volume by more than rounding.
  for (std::size_t i = 0; i < plan.new_cells.size(); ++i) {
    double shared = 0;
    for (std::int64_t k = plan.offsets[i]; k < plan.offsets[i + 1]; ++k) shared += plan.shared[static_cast<std::size_t>(k)];
    EXPECT_LE(shared, plan.volume[i] * (1 + 1e-9) + 1e-15) << i;
  }
}

TEST(ConservativeRemap, PreservesTheIntegralOverEachCavityAndEachRegion) {
  const Refined c;
  DataArray f;
  f.name = "density";
  f.components = 2;
  for (std::size_t e = 0; e < c.original.element_count(); ++e) {
    f.values.push_back(1.0 + std::sin(static_cast<double>(e)));
    f.values.push_back(static_cast<double>(e % 7));
  }
  TransferOptions o;
  o.cells = CellRule::Conservative;
  const TransferResult r = transfer_fields(c.original, c.out, &c.l, {}, {f}, o);
  ASSERT_EQ(r.fields.size(), 1u);
  EXPECT_GT(r.cells_remapped, 0);
  EXPECT_EQ(r.cavities_without_old_cells, 0);
  EXPECT_LE(r.fields[0].remap.largest_error, 1e-12);
  // Each region, recomputed here: old tets at their positions, new tets at their material points.
  const std::vector<double> material = mixed_coordinates(c.original, lineage_mixes(c.l, MergedNodes::Keep));
  Mesh in_material = c.out;
  in_material.coords = material;
  const RegionIntegrals before = cell_field_integrals(c.original, f);
  const RegionIntegrals after = cell_field_integrals(in_material, r.fields[0].field);
  ASSERT_EQ(before.size(), 2u);
  for (const auto& [ref, v] : before)
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(after.at(ref)[static_cast<std::size_t>(k)], v[static_cast<std::size_t>(k)], 1e-12 * std::abs(v[static_cast<std::size_t>(k)])) << ref;
  // Each cavity, recomputed from the plan.
  const RemapPlan plan = conservative_plan(c.original, c.out, c.l.element_source, material, 1);
  std::vector<double> old_sum(plan.cavities.size(), 0), new_sum(plan.cavities.size(), 0), scale(plan.cavities.size(), 0);
  const ElementBlock& old_tets = c.original.block(ElementType::Tetrahedron);
  const std::size_t old_off = c.original.cell_offset(ElementType::Tetrahedron), off = c.out.cell_offset(ElementType::Tetrahedron);
  for (std::size_t k = 0; k < plan.cavities.size(); ++k)
    for (Index t : plan.cavities[k].old_cells) {
      const double v = f.values[2 * (old_off + static_cast<std::size_t>(t))];
      old_sum[k] += tet_volume(tet_of(c.original.coords.data(), old_tets.element(static_cast<std::size_t>(t)))) * v;
      scale[k] += tet_volume(tet_of(c.original.coords.data(), old_tets.element(static_cast<std::size_t>(t)))) * std::abs(v);
    }
  for (std::size_t i = 0; i < plan.new_cells.size(); ++i)
    new_sum[static_cast<std::size_t>(plan.cavity_of[i])] +=
        plan.volume[i] * r.fields[0].field.values[2 * (off + static_cast<std::size_t>(plan.new_cells[i]))];
  for (std::size_t k = 0; k < plan.cavities.size(); ++k) EXPECT_NEAR(new_sum[k], old_sum[k], 1e-12 * scale[k]) << k;
}

// A 4 x 3 x 3 hex block with two regions (x below and above 2), stretched
// 1.5x in x, a sheet across x removed and another split in three: cavities
// of created hexes where the removal merged nodes and where the split cut.
struct Sheeted {
  Mesh original, out;
  lineage::Lineage l;
  Sheeted() {
    original = test::hex_grid(4, 3, 3);
    ElementBlock& hexes = original.block(ElementType::Hexahedron);
    for (std::size_t e = 0; e < hexes.size(); ++e) {
      double x = 0;
      for (int k = 0; k < 8; ++k) x += original.point(hexes.element(e)[k])[0] / 8;
      hexes.refs[e] = x < 2 ? 1 : 2;
    }
    Mesh moved = original;
    for (std::size_t k = 0; k < moved.coords.size(); k += 3) moved.coords[k] *= 1.5;
    hex::HexMesh h = hex::hex_mesh_from(moved, "block");
    hex::SheetSet s = hex::whisker_sheets(h);
    // The middle layer across y (hex 4 is i 0, j 1, k 0), then the first hex's layer across z.
    if (hex::remove_sheet(h, s, s.sheet_of_hex[4][1], nullptr).refusal != hex::Refusal::None) throw_internal("removal refused");
    s = hex::whisker_sheets(h);
    if (hex::split_sheet(h, s, s.sheet_of_hex[0][2], 3, nullptr).refusal != hex::Refusal::None) throw_internal("split refused");
    std::vector<Index> old_to_new;
    out = hex::to_mesh(h, &old_to_new);
    l = lineage::compose(lineage::same_connectivity("reassign", original, moved),
                         hex::sheet_lineage(moved, h, old_to_new, nullptr));
  }
};

TEST(ConservativeRemap, HexCellsFormCavitiesAndKeepEachRegionsIntegral) {
  const Sheeted c;
  const std::vector<double> material = mixed_coordinates(c.original, lineage_mixes(c.l, MergedNodes::Keep));
  const RemapPlan plan = conservative_plan(c.original, c.out, c.l.element_source, material, 1);
  EXPECT_EQ(plan.type, ElementType::Hexahedron);
  ASSERT_GT(plan.cavities.size(), 1u);
  EXPECT_EQ(plan.old_cells_without_cavity, 0);
  EXPECT_EQ(plan.cavities_without_old_cells(), 0);
  // Every removed old hex in exactly one cavity, of its own region.
  const ElementBlock& old_hexes = c.original.block(ElementType::Hexahedron);
  std::vector<int> seen(old_hexes.size(), 0);
  for (const RemapPlan::Cavity& cav : plan.cavities)
    for (Index o : cav.old_cells) {
      ++seen[static_cast<std::size_t>(o)];
      EXPECT_EQ(old_hexes.refs[static_cast<std::size_t>(o)], cav.ref);
    }
  std::vector<std::uint8_t> kept(old_hexes.size(), 0);
  const std::size_t off = c.out.cell_offset(ElementType::Hexahedron), old_off = c.original.cell_offset(ElementType::Hexahedron);
  for (std::size_t e = 0; e < c.out.block(ElementType::Hexahedron).size(); ++e)
    if (c.l.element_source[off + e] != kNoIndex) kept[static_cast<std::size_t>(c.l.element_source[off + e]) - old_off] = 1;
  for (std::size_t o = 0; o < old_hexes.size(); ++o) EXPECT_EQ(seen[o], kept[o] ? 0 : 1) << o;
  // In the material frame the created hexes tile their cavity's old hexes
  // (planar faces here): the shared volumes add up to each one's volume.
  for (std::size_t i = 0; i < plan.new_cells.size(); ++i) {
    double shared = 0;
    for (std::int64_t k = plan.offsets[i]; k < plan.offsets[i + 1]; ++k) shared += plan.shared[static_cast<std::size_t>(k)];
    EXPECT_NEAR(shared, plan.volume[i], 1e-12) << i;
  }
  for (const RemapPlan::Cavity& cav : plan.cavities) EXPECT_NEAR(cav.new_volume, cav.old_volume, 1e-12);

  DataArray f;
  f.name = "density";
  f.components = 1;
  for (std::size_t e = 0; e < c.original.element_count(); ++e) f.values.push_back(1.0 + std::sin(static_cast<double>(e)));
  TransferOptions o;
  o.cells = CellRule::Conservative;
  const TransferResult r = transfer_fields(c.original, c.out, &c.l, {}, {f}, o);
  EXPECT_EQ(r.remapped_type, ElementType::Hexahedron);
  EXPECT_EQ(r.cells_remapped, static_cast<std::int64_t>(plan.new_cells.size()));
  EXPECT_LE(r.fields[0].remap.largest_error, 1e-12);
  // Tiling exactly, the remap needs no constant.
  EXPECT_LE(r.fields[0].remap.largest_correction, 1e-12);
  Mesh in_material = c.out;
  in_material.coords = material;
  const RegionIntegrals before = cell_field_integrals(c.original, f);
  const RegionIntegrals after = cell_field_integrals(in_material, r.fields[0].field);
  ASSERT_EQ(before.size(), 2u);
  for (const auto& [ref, v] : before) EXPECT_NEAR(after.at(ref)[0], v[0], 1e-12 * std::abs(v[0])) << ref;
  // A created hex of the split takes the value of the old hex it lies in.
  for (std::size_t i = 0; i < plan.new_cells.size(); ++i) {
    if (plan.offsets[i + 1] - plan.offsets[i] != 1) continue;
    EXPECT_NEAR(r.fields[0].field.values[off + static_cast<std::size_t>(plan.new_cells[i])],
                f.values[old_off + static_cast<std::size_t>(plan.old_cells[static_cast<std::size_t>(plan.offsets[i])])], 1e-12);
  }
}

TEST(CellTets, AHexIsMeasuredByItsSixTetsAroundADiagonal) {
  // A parallelepiped: its volume is the determinant of its edge vectors.
  Mesh m = test::hex_grid(1, 1, 1);
  for (std::size_t k = 0; k < m.node_count(); ++k) {
    double* p = &m.coords[3 * k];
    const double x = p[0], y = p[1], z = p[2];
    p[0] = 2 * x + 0.5 * y;
    p[1] = 1.5 * y + 0.25 * z;
    p[2] = 0.75 * z + 0.1 * x;
  }
  const Index* n = m.block(ElementType::Hexahedron).element(0);
  EXPECT_EQ(cell_tet_split(ElementType::Hexahedron).size(), 6u);
  EXPECT_NEAR(cell_volume(ElementType::Hexahedron, m.coords.data(), n), std::abs(det3({2, 0, 0.1}, {0.5, 1.5, 0}, {0, 0.25, 0.75})), 1e-14);
  EXPECT_FALSE(is_volume_cell(ElementType::Quadrilateral));
}

TEST(ConservativeRemap, NeedsALineage) {
  const Refined c;
  DataArray f;
  f.values.assign(c.original.element_count(), 1.0);
  TransferOptions o;
  o.cells = CellRule::Conservative;
  EXPECT_THROW(transfer_fields(c.original, c.out, nullptr, {}, {f}, o), Error);
}

}  // namespace
}  // namespace pam::transfer
