#include "coarsen/coarsen_tets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <set>

#include "coarsen/coarsen_lineage.h"
#include "core/error.h"
#include "geom/predicates.h"
#include "lineage/lineage.h"
#include "mesh/generated_meshes_test_support.h"
#include "simplex/simplex_test_support.h"

namespace pam::coarsen {
namespace {

void scale_z(Mesh& m, double s) {
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 2] *= s;
}

// A box grid squashed to 0.4 along z: its original as the size.
struct Squashed {
  Mesh original = test::tet_grid(4, 4, 5);
  Mesh copy;
  Squashed() {
    copy = original;
    scale_z(copy, 0.4);
  }
};

CoarsenOptions from(const Mesh& original) {
  CoarsenOptions o;
  o.size_from = &original;
  o.radius_edge = 2.5;
  o.min_dihedral = 10;
  return o;
}

// An 8 x 8 x 10 grid with its interior nodes moved off the lattice (a fixed
// pattern, up to 0.12 of a cell), as a mesher's would be: the regular grid
// coarsens into layers with no tet past the bounds.
Mesh jittered_grid() {
  Mesh m = test::tet_grid(8, 8, 10);
  for (std::size_t v = 0; v < m.node_count(); ++v) {
    double* x = m.coords.data() + 3 * v;
    if (x[0] <= 0 || x[0] >= 8 || x[1] <= 0 || x[1] >= 8 || x[2] <= 0 || x[2] >= 10) continue;
    for (int k = 0; k < 3; ++k) x[k] += 0.12 * std::sin(12.9898 * static_cast<double>(v) + 78.233 * k);
  }
  return m;
}

TEST(CoarsenTets, ASquashedBoxLosesElementsAndKeepsTheInvariants) {
  const Squashed s;
  const CoarsenResult r = coarsen_tets(s.copy, nullptr, from(s.original));
  const CoarsenStats& st = r.stats;
  EXPECT_GT(st.short_before, 0);
  EXPECT_GT(st.collapses(), 0);
  EXPECT_LT(st.short_after, st.short_before);
  EXPECT_LT(r.mesh.block(ElementType::Tetrahedron).size(), s.copy.block(ElementType::Tetrahedron).size() * 3 / 4);
  EXPECT_EQ(static_cast<std::int64_t>(r.mesh.node_count()), st.nodes_after);
  EXPECT_EQ(test::count_not_positive(r.mesh), 0u);
  test::expect_conforming_with_boundary(r.mesh);
  EXPECT_EQ(test::count_inward_triangles(r.mesh), 0u);
  // A box: every boundary face planar, so the volume is kept to rounding.
  const auto before = test::region_volumes(s.copy), after = test::region_volumes(r.mesh);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [ref, v] : before) EXPECT_NEAR(static_cast<double>(after.at(ref)), static_cast<double>(v), 1e-9 * v);
  EXPECT_LT(st.max_relative_region_change, 1e-12);
  // The triangles keep their refs: the six faces, each still covered.
  std::set<Ref> refs;
  for (Ref f : r.mesh.block(ElementType::Triangle).refs) refs.insert(f);
  EXPECT_EQ(refs, (std::set<Ref>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(r.mesh.block(ElementType::Edge).refs.size() > 0, true);
}

TEST(CoarsenTets, CornersStayAndBoundaryNodesStayOnTheirEntities) {
  const Squashed s;
  const CoarsenResult r = coarsen_tets(s.copy, nullptr, from(s.original));
  const double L[3] = {4, 4, 5 * 0.4};
  int corners = 0;
  for (Index c : s.copy.corners) {
    ASSERT_NE(r.old_to_new[c], kNoIndex) << "corner " << c << " was removed";
    EXPECT_EQ(std::memcmp(r.mesh.point(r.old_to_new[c]), s.copy.point(c), 3 * sizeof(double)), 0);
    ++corners;
  }
  EXPECT_EQ(corners, 8);
  EXPECT_EQ(r.mesh.corners.size(), 8u);
  // Each surviving node is on as many box sides as it was.
  for (std::size_t n = 0; n < s.copy.node_count(); ++n) {
    const Index o = r.old_to_new[n];
    if (o == kNoIndex) continue;
    int before = 0, after = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = s.copy.point(static_cast<Index>(n))[k], b = r.mesh.point(o)[k];
      before += a == 0 || a == L[k];
      after += b == 0 || b == L[k];
    }
    EXPECT_EQ(before, after) << "node " << n;
  }
  // Removed nodes merged into a survivor.
  for (std::size_t n = 0; n < s.copy.node_count(); ++n)
    if (r.old_to_new[n] == kNoIndex) {
      ASSERT_NE(r.merged_into[n], kNoIndex);
      EXPECT_NE(r.old_to_new[static_cast<std::size_t>(r.merged_into[n])], kNoIndex);
    }
}

TEST(CoarsenTets, NoCollapseMakesATetWorseThanTheBoundsWhereTheCopyMetThem) {
  // Squashed to 0.8 only, every copied tet is within radius-edge 2.5 and
  // dihedral 10; the output must be too.
  Mesh original = test::tet_grid(4, 4, 5);
  Mesh copy = original;
  scale_z(copy, 0.6);
  CoarsenOptions o = from(original);
  const CoarsenResult r = coarsen_tets(copy, nullptr, o);
  ASSERT_LE(r.stats.quality_before.worst_radius_edge, 2.5);
  ASSERT_GE(r.stats.quality_before.min_dihedral, 10);
  EXPECT_GT(r.stats.collapses(), 0);
  EXPECT_LE(r.stats.quality_after.worst_radius_edge, 2.5);
  EXPECT_GE(r.stats.quality_after.min_dihedral, 10 - 1e-9);
  EXPECT_LE(r.stats.quality_after.worst_triangle_radius_edge, 2.5);
}

TEST(CoarsenTets, TheQualityPassCollapsesTetsPastTheBoundsThatTheShortEdgesLeft) {
  // Squashed to 0.2 the box's tets are flat; the short edges' passes leave
  // some past the bounds, and the quality pass takes collapses away from
  // them, each making its cavity better: fewer elements past the bounds.
  const Mesh original = jittered_grid();
  Mesh copy = original;
  scale_z(copy, 0.2);
  CoarsenOptions o = from(original);
  o.relocate = false;  // the collapses onto the midpoint take most of these tets first
  o.quality_pass = false;
  const CoarsenResult without = coarsen_tets(copy, nullptr, o);
  o.quality_pass = true;
  const CoarsenResult with = coarsen_tets(copy, nullptr, o);
  EXPECT_EQ(without.stats.quality_collapses, 0);
  ASSERT_GT(with.stats.quality_collapses, 0);
  const auto past = [](const CoarsenQuality& q) { return q.over_radius_edge + q.under_min_dihedral; };
  EXPECT_LT(past(with.stats.quality_after), past(without.stats.quality_after));
  EXPECT_LT(with.mesh.block(ElementType::Tetrahedron).size(), without.mesh.block(ElementType::Tetrahedron).size());
  EXPECT_EQ(test::count_not_positive(with.mesh), 0u);
  test::expect_conforming_with_boundary(with.mesh);
  const auto before = test::region_volumes(copy), after = test::region_volumes(with.mesh);
  for (const auto& [ref, v] : before) EXPECT_NEAR(static_cast<double>(after.at(ref)), static_cast<double>(v), 1e-9 * v);
}

// The jittered grid squashed to 0.2: interior nodes (the
// only ones that can move without a model to place them on) that no end
// of a short edge can take, because either end would turn a tet over or
// past the bounds, collapse onto the edge's midpoint.
TEST(CoarsenTets, ACollapseThatFailsAtEitherEndMayGoToTheMidpoint) {
  const Mesh original = jittered_grid();
  Mesh copy = original;
  scale_z(copy, 0.2);
  CoarsenOptions o = from(original);
  o.relocate = false;
  const CoarsenResult ends = coarsen_tets(copy, nullptr, o);
  o.relocate = true;
  const CoarsenResult mid = coarsen_tets(copy, nullptr, o);
  EXPECT_EQ(ends.stats.relocated_collapses, 0);
  ASSERT_GT(mid.stats.relocated_collapses, 0);
  EXPECT_LT(mid.stats.short_after, ends.stats.short_after);
  EXPECT_LT(mid.mesh.block(ElementType::Tetrahedron).size(), ends.mesh.block(ElementType::Tetrahedron).size());
  EXPECT_EQ(test::count_not_positive(mid.mesh), 0u);
  test::expect_conforming_with_boundary(mid.mesh);
  EXPECT_EQ(test::count_inward_triangles(mid.mesh), 0u);
  // Only interior nodes moved: the boundary nodes that are left are where
  // they were, and the box's volume is kept to rounding.
  const auto before = test::region_volumes(copy), after = test::region_volumes(mid.mesh);
  for (const auto& [ref, v] : before) EXPECT_NEAR(static_cast<double>(after.at(ref)), static_cast<double>(v), 1e-9 * v);
  std::set<std::array<double, 3>> boundary_before;
  const ElementBlock& tris = copy.block(ElementType::Triangle);
  for (Index n : tris.nodes) boundary_before.insert({copy.point(n)[0], copy.point(n)[1], copy.point(n)[2]});
  for (Index n : mid.mesh.block(ElementType::Triangle).nodes)
    EXPECT_TRUE(boundary_before.count({mid.mesh.point(n)[0], mid.mesh.point(n)[1], mid.mesh.point(n)[2]}))
        << "boundary node " << n << " moved";
}

TEST(CoarsenTets, TheOriginalItselfIsGivenBackUnchanged) {
  const Mesh original = test::tet_grid(3, 3, 3);
  const CoarsenResult r = coarsen_tets(original, nullptr, from(original));
  EXPECT_EQ(r.stats.short_before, 0);
  EXPECT_EQ(r.stats.collapses(), 0);
  EXPECT_EQ(r.mesh.coords, original.coords);
  EXPECT_EQ(r.mesh.block(ElementType::Tetrahedron).nodes, original.block(ElementType::Tetrahedron).nodes);
  EXPECT_TRUE(r.stats.target_met);
}

TEST(CoarsenTets, EveryElementOutsideTheShrunkPartIsKept) {
  // A box of 6 layers whose top three are squashed to 0.4 (z > 3 maps to
  // 3 + 0.4 (z - 3)): only what shrank is coarsened. A tet of the bottom
  // two layers has no node a collapse removes (its edges did not shrink,
  // and a node at z = 3 merges into one above or beside it), so it comes out
  // with the same nodes; the nodes of the bottom layer stay where they were.
  const Mesh original = test::tet_grid(4, 4, 6);
  Mesh copy = original;
  for (std::size_t v = 0; v < copy.node_count(); ++v) {
    double& z = copy.coords[3 * v + 2];
    if (z > 3) z = 3 + 0.4 * (z - 3);
  }
  const CoarsenResult r = coarsen_tets(copy, nullptr, from(original));
  ASSERT_GT(r.stats.collapses(), 0);
  std::set<std::array<Index, 4>> out;
  const ElementBlock& t = r.mesh.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    std::array<Index, 4> k{t.element(e)[0], t.element(e)[1], t.element(e)[2], t.element(e)[3]};
    std::sort(k.begin(), k.end());
    out.insert(k);
  }
  const ElementBlock& in = copy.block(ElementType::Tetrahedron);
  std::size_t below = 0;
  for (std::size_t e = 0; e < in.size(); ++e) {
    const Index* v = in.element(e);
    bool low = true;
    for (int k = 0; k < 4; ++k) low = low && copy.point(v[k])[2] <= 2;
    if (!low) continue;
    ++below;
    std::array<Index, 4> k{};
    for (int i = 0; i < 4; ++i) {
      ASSERT_NE(r.old_to_new[v[i]], kNoIndex);
      k[i] = r.old_to_new[v[i]];
    }
    std::sort(k.begin(), k.end());
    EXPECT_TRUE(out.count(k)) << "input tet " << e << " below the shrunk part was changed";
  }
  EXPECT_EQ(below, 4u * 4u * 2u * 6u);
  for (std::size_t n = 0; n < copy.node_count(); ++n) {
    if (copy.point(static_cast<Index>(n))[2] > 1) continue;
    EXPECT_EQ(std::memcmp(r.mesh.point(r.old_to_new[n]), copy.point(static_cast<Index>(n)), 3 * sizeof(double)), 0);
  }
}

TEST(CoarsenTets, TheLineageAccountsForEveryNodeAndElement) {
  const Squashed s;
  const CoarsenResult r = coarsen_tets(s.copy, nullptr, from(s.original));
  const lineage::Lineage l = coarsen_lineage(s.copy, r);
  EXPECT_EQ(lineage::inconsistency(l), "");
  EXPECT_EQ(lineage::mismatch(l, s.copy, r.mesh), "");
  const lineage::LineageCounts n = lineage::counts(l);
  EXPECT_EQ(n.nodes[static_cast<int>(lineage::NodeFate::Merged)], r.stats.collapses());
  EXPECT_EQ(n.nodes[static_cast<int>(lineage::NodeFate::Inserted)], 0);
  EXPECT_EQ(n.nodes[static_cast<int>(lineage::NodeFate::Deleted)], 0);
  EXPECT_GT(n.elements_kept, 0);
  EXPECT_GT(n.elements_created, 0);
  // Kept elements are the input's, renumbered.
  const std::size_t out_tets = r.mesh.cell_offset(ElementType::Tetrahedron), in_tets = s.copy.cell_offset(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < r.mesh.block(ElementType::Tetrahedron).size(); ++e) {
    const Index src = r.element_source[out_tets + e];
    if (src == kNoIndex) continue;
    const Index* a = r.mesh.block(ElementType::Tetrahedron).element(e);
    const Index* b = s.copy.block(ElementType::Tetrahedron).element(static_cast<std::size_t>(src) - in_tets);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(a[k], r.old_to_new[static_cast<std::size_t>(b[k])]);
  }
}

TEST(CoarsenTets, TwoRunsGiveTheSameMesh) {
  const Squashed s;
  const CoarsenResult a = coarsen_tets(s.copy, nullptr, from(s.original));
  const CoarsenResult b = coarsen_tets(s.copy, nullptr, from(s.original));
  EXPECT_EQ(a.mesh.coords, b.mesh.coords);
  for (std::size_t k = 0; k < a.mesh.blocks.size(); ++k) EXPECT_EQ(a.mesh.blocks[k].nodes, b.mesh.blocks[k].nodes);
}

TEST(CoarsenTets, OneSizeCoarsensTheWholeGridAndStopsWhereTheRulesDo) {
  // H = 3 on a unit grid: every side is short; corners, edges and faces
  // limit what can go.
  const Mesh m = test::tet_grid(4, 4, 4);
  CoarsenOptions o;
  o.size = 3;
  o.radius_edge = 3;
  o.min_dihedral = 5;
  const CoarsenResult r = coarsen_tets(m, nullptr, o);
  EXPECT_GT(r.stats.collapses_by_dim[3], 0);
  EXPECT_GT(r.stats.collapses_by_dim[2], 0);
  EXPECT_GT(r.stats.collapses_by_dim[1], 0);
  EXPECT_GE(r.mesh.node_count(), 8u);
  EXPECT_EQ(test::count_not_positive(r.mesh), 0u);
  EXPECT_FALSE(r.stats.target_met);
  // The eight corners are all there, where they were.
  EXPECT_EQ(r.mesh.corners.size(), 8u);
  for (Index c : m.corners) EXPECT_NE(r.old_to_new[c], kNoIndex);
}

TEST(CoarsenTets, ASizeFromAMeshOfAnotherNodeCountIsBadInput) {
  const Mesh original = test::tet_grid(3, 3, 3);
  const Mesh other = test::tet_grid(2, 2, 2);
  EXPECT_THROW(coarsen_tets(original, nullptr, from(other)), Error);
  CoarsenOptions none;
  EXPECT_THROW(coarsen_tets(original, nullptr, none), Error);
}

}  // namespace
}  // namespace pam::coarsen
