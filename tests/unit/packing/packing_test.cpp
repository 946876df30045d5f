#include "packing/packing.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "geom/predicates.h"
#include "lineage/lineage.h"
#include "mesh/generated_meshes_test_support.h"
#include "simplex/simplex_test_support.h"

namespace pam::packing {
namespace {

PackingOptions from(const Mesh& original) {
  PackingOptions o;
  o.spacing.size_from = &original;
  return o;
}

// y -> f(y) on every node.
template <class F>
Mesh mapped_y(const Mesh& m, F f) {
  Mesh out = m;
  for (std::size_t n = 0; n < out.node_count(); ++n) out.coords[3 * n + 1] = f(out.coords[3 * n + 1]);
  return out;
}

// Output nodes that are input nodes of an id the output has, not at that id.
std::size_t kept_nodes_renumbered(const PackingResult& r) {
  std::size_t wrong = 0;
  for (std::size_t o = 0; o < r.lineage.node_source.size(); ++o) {
    const Index s = r.lineage.node_source[o];
    if (s != kNoIndex && static_cast<std::size_t>(s) < r.mesh.node_count() && s != static_cast<Index>(o)) ++wrong;
  }
  return wrong;
}

TEST(Packing, TheOriginalItselfIsAPackingAndIsLeftAsItIs) {
  const Mesh original = test::triangle_grid(6, 6);
  const PackingResult r = pack(original, nullptr, from(original));
  EXPECT_EQ(r.stats.before.gaps, 0);
  EXPECT_EQ(r.stats.before.overlaps, 0);
  EXPECT_EQ(r.stats.insertions(), 0);
  EXPECT_EQ(r.stats.removals(), 0);
  EXPECT_EQ(r.mesh.coords, original.coords);
  EXPECT_EQ(r.mesh.block(ElementType::Triangle).nodes, original.block(ElementType::Triangle).nodes);
  EXPECT_EQ(r.stats.kept, 72);
  EXPECT_TRUE(r.stats.target_met);
}

TEST(Packing, AStretchedGridGetsItsGapsFilledWithGoodTriangles) {
  const Mesh original = test::triangle_grid(6, 6);
  const Mesh copy = mapped_y(original, [](double y) { return 2 * y; });
  // The grid's side as the spacing (its own mean edge length is larger:
  // the diagonals count).
  PackingOptions o;
  o.spacing.size = 1;
  const PackingResult r = pack(copy, nullptr, o);
  const PackingStats& s = r.stats;
  EXPECT_EQ(s.before.gaps, 72);
  EXPECT_EQ(s.after.gaps, 0);
  EXPECT_EQ(s.after.overlaps, 0);
  EXPECT_LE(s.after.beta_reached, 1.0);
  EXPECT_GT(s.insertions(), 0);
  EXPECT_GT(s.insertions_by_dim[1], 0) << "the long sides are split on the boundary";
  EXPECT_EQ(s.quality_after.over_radius_edge, 0);
  EXPECT_LE(s.quality_after.worst_radius_edge, s.quality_before.worst_radius_edge);
  EXPECT_EQ(test::count_not_counter_clockwise(r.mesh), 0u);
  EXPECT_TRUE(s.target_met);
  // The lineage goes from the copy to the output.
  EXPECT_EQ(r.lineage.input_nodes, static_cast<Index>(copy.node_count()));
  EXPECT_EQ(r.lineage.output_nodes(), static_cast<Index>(r.mesh.node_count()));
  EXPECT_EQ(lineage::inconsistency(r.lineage), "");
  EXPECT_EQ(lineage::mismatch(r.lineage, copy, r.mesh), "");
  EXPECT_EQ(r.spacing.size(), r.mesh.node_count());
}

TEST(Packing, OnePassFillsWhereTheModelStretchedAndThinsWhereItWasPressed) {
  // The lower half pressed to a third, the upper half stretched 2x.
  const Mesh original = test::triangle_grid(8, 8);
  const Mesh copy = mapped_y(original, [](double y) { return y <= 4 ? y / 3 : 4.0 / 3 + 2 * (y - 4); });
  const PackingResult r = pack(copy, nullptr, from(original));
  const PackingStats& s = r.stats;
  EXPECT_GT(s.before.gaps, 0);
  EXPECT_GT(s.before.overlaps, 0);
  EXPECT_GT(s.insertions(), 0);
  EXPECT_GT(s.removals(), 0);
  EXPECT_EQ(s.after.gaps, 0);
  EXPECT_LT(s.after.overlaps, s.before.overlaps);
  EXPECT_EQ(s.quality_after.over_radius_edge, 0);
  EXPECT_EQ(test::count_not_counter_clockwise(r.mesh), 0u);
  EXPECT_EQ(lineage::inconsistency(r.lineage), "");
  EXPECT_EQ(lineage::mismatch(r.lineage, copy, r.mesh), "");
  // Removals and insertions both ran; the kept nodes keep their ids.
  EXPECT_EQ(kept_nodes_renumbered(r), 0u);
}

TEST(Packing, WithoutTheRemovalStepThePressedPartKeepsItsOverlaps) {
  const Mesh original = test::triangle_grid(6, 6);
  const Mesh copy = mapped_y(original, [](double y) { return y / 3; });
  PackingOptions o = from(original);
  o.remove = false;
  const PackingResult kept = pack(copy, nullptr, o);
  EXPECT_EQ(kept.stats.after.overlaps, kept.stats.before.overlaps);
  const PackingResult thinned = pack(copy, nullptr, from(original));
  EXPECT_GT(thinned.stats.removals(), 0);
  EXPECT_LT(thinned.stats.after.overlaps, kept.stats.after.overlaps);
  EXPECT_LT(thinned.mesh.node_count(), copy.node_count());
}

// z -> f(z) on every node.
template <class F>
Mesh mapped_z(const Mesh& m, F f) {
  Mesh out = m;
  for (std::size_t n = 0; n < out.node_count(); ++n) out.coords[3 * n + 2] = f(out.coords[3 * n + 2]);
  return out;
}

TEST(Packing, TetsTheGapsOfAStretchedBoxAreFilled) {
  const Mesh original = test::tet_grid(3, 3, 3);
  const Mesh copy = mapped_z(original, [](double z) { return 2.5 * z; });
  PackingOptions o;
  o.spacing.size = 1;
  o.radius_edge = 2.5;
  const PackingResult r = pack(copy, nullptr, o);
  const PackingStats& s = r.stats;
  EXPECT_TRUE(s.tets);
  EXPECT_GT(s.before.gaps, 0);
  EXPECT_EQ(s.after.gaps, 0);
  EXPECT_GT(s.insertions(), 0);
  EXPECT_EQ(test::count_not_positive(r.mesh), 0u);
  EXPECT_EQ(s.quality_after.over_radius_edge, 0);
  EXPECT_EQ(lineage::inconsistency(r.lineage), "");
  EXPECT_EQ(lineage::mismatch(r.lineage, copy, r.mesh), "");
}

TEST(Packing, TetsOnePassFillsTheStretchedHalfAndThinsThePressedHalf) {
  const Mesh original = test::tet_grid(3, 3, 6);
  const Mesh copy = mapped_z(original, [](double z) { return z <= 3 ? z / 3 : 1 + 2.5 * (z - 3); });
  const PackingResult r = pack(copy, nullptr, from(original));
  const PackingStats& s = r.stats;
  EXPECT_GT(s.before.gaps, 0);
  EXPECT_GT(s.before.overlaps, 0);
  EXPECT_GT(s.insertions(), 0);
  EXPECT_GT(s.removals(), 0);
  EXPECT_LT(s.after.gaps, s.before.gaps);
  EXPECT_LT(s.after.overlaps, s.before.overlaps);
  EXPECT_EQ(test::count_not_positive(r.mesh), 0u);
  EXPECT_EQ(lineage::inconsistency(r.lineage), "");
  EXPECT_EQ(lineage::mismatch(r.lineage, copy, r.mesh), "");
  EXPECT_EQ(kept_nodes_renumbered(r), 0u);
}

TEST(Packing, TetsTheSameMeshForAnyThreadCount) {
  const Mesh original = test::tet_grid(3, 3, 6);
  const Mesh copy = mapped_z(original, [](double z) { return z <= 3 ? z / 3 : 1 + 2.5 * (z - 3); });
  PackingOptions one = from(original);
  PackingOptions three = one;
  three.threads = 3;
  const PackingResult a = pack(copy, nullptr, one), b = pack(copy, nullptr, three);
  EXPECT_EQ(a.mesh.coords, b.mesh.coords);
  EXPECT_EQ(a.mesh.block(ElementType::Tetrahedron).nodes, b.mesh.block(ElementType::Tetrahedron).nodes);
  EXPECT_EQ(a.lineage.element_source, b.lineage.element_source);
}

TEST(Packing, RefusesWhatItCannotWorkOn) {
  const Mesh grid = test::triangle_grid(2, 2);
  PackingOptions none;
  EXPECT_THROW(pack(grid, nullptr, none), Error);  // no spacing
  PackingOptions bad = from(grid);
  bad.bounds.beta = 0;
  EXPECT_THROW(pack(grid, nullptr, bad), Error);
  bad = from(grid);
  bad.bounds.overlap = 1.5;
  EXPECT_THROW(pack(grid, nullptr, bad), Error);
  EXPECT_THROW(pack(test::quad_grid(2, 2), nullptr, from(test::quad_grid(2, 2))), Error);
}

}  // namespace
}  // namespace pam::packing
