#include "remesh/remesh_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "../mesh/generated_meshes_test_support.h"
#include "geom/predicates.h"
#include "lineage/lineage.h"
#include "mesh/validate.h"

namespace pam::remesh {
namespace {

double tet_volume(const Mesh& m, const Index* v) {
  const double *a = m.point(v[0]), *b = m.point(v[1]), *c = m.point(v[2]), *d = m.point(v[3]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double x[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (w[1] * x[2] - w[2] * x[1]) - u[1] * (w[0] * x[2] - w[2] * x[0]) + u[2] * (w[0] * x[1] - w[1] * x[0])) / 6;
}

std::map<Ref, double> region_volumes(const Mesh& m) {
  std::map<Ref, double> v;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) v[t.refs[e]] += tet_volume(m, t.element(e));
  return v;
}

// A node's index in a tet grid of nx x ny x nz cells.
Index grid_node(int nx, int ny, int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); }

// The invariants every remesh must keep: a valid conforming mesh (no
// inverted tet, every interior face of two tets, every boundary face under a
// triangle), the triangles and edges of the input as they were (by
// position), every kept tet its input tet at the same positions, the
// lineage consistent with both meshes, and each region's volume.
void expect_invariants(const Mesh& in, const RemeshResult& r) {
  const Mesh& out = r.mesh;
  const Validation v = validate(out);
  EXPECT_TRUE(v.valid()) << "inverted " << v.inverted.count << ", non-manifold faces " << v.nonmanifold_faces.count;
  EXPECT_EQ(v.unreferenced_boundary_faces.count, 0u);
  EXPECT_EQ(v.detached_boundary_elements.count, 0u);
  EXPECT_EQ(lineage::inconsistency(r.lineage), "");
  EXPECT_EQ(lineage::mismatch(r.lineage, in, out), "");
  // Kept elements: the same nodes (through node_source) at the same places.
  const auto source_node = [&](Index n) { return r.lineage.node_source[static_cast<std::size_t>(n)]; };
  for (Index e = 0; e < r.lineage.output_elements(); ++e) {
    const Index src = r.lineage.element_source[static_cast<std::size_t>(e)];
    if (src == kNoIndex) continue;
    // Find the element in both meshes by cell order.
    for (ElementType type : kAllElementTypes) {
      const Index out_off = static_cast<Index>(out.cell_offset(type)), in_off = static_cast<Index>(in.cell_offset(type));
      if (e < out_off || e >= out_off + static_cast<Index>(out.block(type).size())) continue;
      ASSERT_GE(src, in_off);
      ASSERT_LT(src, in_off + static_cast<Index>(in.block(type).size()));
      const Index* a = out.block(type).element(static_cast<std::size_t>(e - out_off));
      const Index* b = in.block(type).element(static_cast<std::size_t>(src - in_off));
      for (int k = 0; k < nodes_per_element(type); ++k) ASSERT_EQ(source_node(a[k]), b[k]);
      EXPECT_EQ(out.block(type).refs[static_cast<std::size_t>(e - out_off)], in.block(type).refs[static_cast<std::size_t>(src - in_off)]);
    }
  }
  EXPECT_EQ(out.block(ElementType::Triangle).size(), in.block(ElementType::Triangle).size());
  EXPECT_EQ(out.block(ElementType::Edge).size(), in.block(ElementType::Edge).size());
  // Volumes: the box's boundary is planar, so each region's volume is kept
  // to rounding (the hole's surface is its old one).
  const auto before = region_volumes(in), after = region_volumes(out);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [ref, vol] : before) EXPECT_NEAR(after.at(ref), vol, 1e-9 * std::abs(vol)) << "region " << ref;
}

TEST(RemeshRegion, InvertedInteriorTetsAreRemeshedAndTheRestKept) {
  Mesh m = test::tet_grid(6, 6, 6);
  // An interior node pushed across its neighbours: its star folds over.
  double* p = m.point(grid_node(6, 6, 3, 3, 3));
  p[0] += 1.6;
  p[1] += 0.3;
  const auto failing = failing_tets(m, 2.5, 10);
  ASSERT_GT(std::count(failing.begin(), failing.end(), std::uint8_t{1}), 0);
  std::int64_t inverted = 0;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    inverted += orient3d(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])) != Sign::Positive;
  }
  ASSERT_GT(inverted, 0);

  const RemeshResult r = remesh_region(m, {});
  EXPECT_TRUE(r.stats.remeshed) << r.stats.failure;
  EXPECT_EQ(r.stats.inverted_before, inverted);
  EXPECT_EQ(r.stats.inverted_after, 0);
  EXPECT_TRUE(r.stats.target_met) << r.stats.failing_after << " tets still fail";
  EXPECT_GT(r.stats.tets_kept, r.stats.tets_before / 2);
  EXPECT_EQ(r.stats.tets_kept + r.stats.region_tets, r.stats.tets_before);
  expect_invariants(m, r);
}

// A region whose rings take in more than whole_above of the tets is
// widened to the whole mesh in that attempt, not grown ring by ring; with
// whole_above 1 it is left as its rings made it.
TEST(RemeshRegion, ARegionOverTheWholeAboveShareTakesTheWholeMesh) {
  Mesh m = test::tet_grid(6, 6, 6);
  double* p = m.point(grid_node(6, 6, 3, 3, 3));
  p[0] += 1.6;
  p[1] += 0.3;
  const RemeshResult rings = remesh_region(m, {.layers = 1, .max_attempts = 1, .whole_above = 1});
  ASSERT_TRUE(rings.stats.remeshed) << rings.stats.failure;
  EXPECT_FALSE(rings.stats.whole);
  const double share = static_cast<double>(rings.stats.region_tets) / static_cast<double>(rings.stats.tets_before);
  ASSERT_GT(share, 0.1);
  ASSERT_LT(share, 0.9);

  const RemeshResult above = remesh_region(m, {.layers = 1, .max_attempts = 1, .whole_above = share - 0.05});
  ASSERT_TRUE(above.stats.remeshed) << above.stats.failure;
  EXPECT_TRUE(above.stats.whole);
  EXPECT_EQ(above.stats.attempts, 1);
  EXPECT_EQ(above.stats.region_tets, above.stats.tets_before);
  EXPECT_EQ(above.stats.tets_kept, 0);
  EXPECT_EQ(above.stats.inverted_after, 0);
  expect_invariants(m, above);

  const RemeshResult under = remesh_region(m, {.layers = 1, .max_attempts = 1, .whole_above = share + 0.05});
  EXPECT_FALSE(under.stats.whole);
  EXPECT_EQ(under.stats.region_tets, rings.stats.region_tets);
}

TEST(RemeshRegion, ARegionOnTheBoundaryKeepsEveryBoundaryTriangle) {
  Mesh m = test::tet_grid(5, 5, 4);
  // A node of the z- face slid far along it: the tets under it become
  // needles and slivers, some inverted; the face triangles stay planar.
  double* p = m.point(grid_node(5, 5, 2, 2, 0));
  p[0] += 0.95;
  p[1] += 0.9;
  const RemeshResult r = remesh_region(m, {.radius_edge = 2.5, .min_dihedral = 0, .layers = 1, .max_attempts = 4});
  ASSERT_TRUE(r.stats.remeshed) << r.stats.failure;
  EXPECT_EQ(r.stats.inverted_after, 0);
  expect_invariants(m, r);
  // The triangles are the input's, node for node (through the lineage).
  const ElementBlock& a = r.mesh.block(ElementType::Triangle);
  const ElementBlock& b = m.block(ElementType::Triangle);
  for (std::size_t e = 0; e < a.size(); ++e)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(r.lineage.node_source[static_cast<std::size_t>(a.element(e)[k])], b.element(e)[k]);
}

TEST(RemeshRegion, TwoVolumesAreFilledApartAndTheirInterfaceKept) {
  Mesh m = test::tet_grid(6, 4, 4);
  // Volume 2 for x > 3, with interface triangles on x = 3 (ref 7).
  ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    double cx = 0;
    for (int k = 0; k < 4; ++k) cx += m.point(t.element(e)[k])[0] / 4;
    if (cx > 3) t.refs[e] = 2;
  }
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j) {
      const Index a = grid_node(6, 4, 3, j, k), b = grid_node(6, 4, 3, j + 1, k), c = grid_node(6, 4, 3, j + 1, k + 1),
                  d = grid_node(6, 4, 3, j, k + 1);
      // The Kuhn diagonal of the square is a -> c.
      const Index t1[3] = {a, b, c}, t2[3] = {a, c, d};
      m.block(ElementType::Triangle).add(t1, 7);
      m.block(ElementType::Triangle).add(t2, 7);
    }
  // Nodes on both sides of the interface pushed toward it: bad tets in both volumes.
  m.point(grid_node(6, 4, 2, 2, 2))[0] += 0.92;
  m.point(grid_node(6, 4, 4, 2, 2))[0] -= 0.92;
  const RemeshResult r = remesh_region(m, {});
  ASSERT_TRUE(r.stats.remeshed) << r.stats.failure;
  std::set<Ref> refs;
  for (const RemeshPart& p : r.stats.parts) refs.insert(p.ref);
  EXPECT_EQ(refs, (std::set<Ref>{1, 2}));
  EXPECT_EQ(r.stats.inverted_after, 0);
  expect_invariants(m, r);
}

TEST(RemeshRegion, AMeshThatPassesComesBackUnchanged) {
  const Mesh m = test::tet_grid(3, 3, 3);
  const RemeshResult r = remesh_region(m, {});
  EXPECT_FALSE(r.stats.remeshed);
  EXPECT_EQ(r.stats.attempts, 0);
  EXPECT_TRUE(r.stats.target_met);
  EXPECT_EQ(r.mesh.coords, m.coords);
  EXPECT_EQ(r.mesh.block(ElementType::Tetrahedron).nodes, m.block(ElementType::Tetrahedron).nodes);
  EXPECT_EQ(lineage::mismatch(r.lineage, m, r.mesh), "");
}

TEST(RemeshRegion, ABoundaryThatCrossesItselfInTheRegionIsNotRemeshedAndComesBackAsItWas) {
  // A node of the top face pushed down through the box and out of its
  // bottom face: its tets invert, and its top-face triangles pierce the
  // bottom face's. Every region around them has that fold in its surface,
  // so no filling is tried (TetGen may die on such a surface) and no larger
  // region after the first.
  Mesh m = test::tet_grid(3, 3, 3);
  double* p = m.point(grid_node(3, 3, 1, 1, 3));
  p[2] = -0.5;
  const RemeshResult r = remesh_region(m, {});
  EXPECT_FALSE(r.stats.remeshed);
  EXPECT_FALSE(r.stats.target_met);
  EXPECT_EQ(r.stats.attempts, 1);
  EXPECT_GT(r.stats.inverted_before, 0);
  EXPECT_NE(r.stats.failure.find("the mesh's boundary crosses itself in the region"), std::string::npos) << r.stats.failure;
  EXPECT_EQ(r.stats.failing_after, r.stats.failing_before);
  EXPECT_EQ(r.mesh.coords, m.coords);
  EXPECT_EQ(r.mesh.block(ElementType::Tetrahedron).nodes, m.block(ElementType::Tetrahedron).nodes);
  EXPECT_EQ(r.mesh.block(ElementType::Triangle).nodes, m.block(ElementType::Triangle).nodes);
  EXPECT_EQ(lineage::inconsistency(r.lineage), "");
  EXPECT_EQ(lineage::mismatch(r.lineage, m, r.mesh), "");
}

TEST(RemeshRegion, NewNodesSayWhichOldTetTheyLieIn) {
  Mesh m = test::tet_grid(6, 6, 6);
  m.point(grid_node(6, 6, 3, 3, 3))[2] += 1.7;
  const RemeshResult r = remesh_region(m, {});
  ASSERT_TRUE(r.stats.remeshed) << r.stats.failure;
  const Index tet_offset = static_cast<Index>(m.cell_offset(ElementType::Tetrahedron));
  for (const lineage::InsertedNode& n : r.lineage.inserted) {
    ASSERT_GE(n.element, tet_offset);
    const Index* v = m.block(ElementType::Tetrahedron).element(static_cast<std::size_t>(n.element - tet_offset));
    EXPECT_TRUE(std::equal(n.from.begin(), n.from.end(), v));
    // The weights put the node back where it is, where the old tet holds it.
    double p[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) p[c] += n.weights[static_cast<std::size_t>(k)] * m.point(v[k])[c];
    const double* q = r.mesh.point(n.node);
    const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    EXPECT_LT(d, 1.5) << "node " << n.node;  // within the part: the grid's cells are 1 wide
  }
}

TEST(RemeshRegion, KeptTetsTheRegionEnclosesAreTakenIn) {
  // The seeds: every tet of a 3x3x3 grid but the centre cube's. With no
  // ring the region is a shell around those six kept tets, which TetGen
  // would mesh as well (the filling's volume check refuses that,
  // fill_hole_test); the region takes them in, and the whole box is filled
  // at the first attempt.
  const Mesh m = test::tet_grid(3, 3, 3);
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  std::vector<std::uint8_t> seeds(t.size(), 1);
  for (std::size_t e = 0; e < t.size(); ++e) {
    double c[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) c[d] += m.point(t.element(e)[k])[d] / 4;
    if (c[0] > 1 && c[0] < 2 && c[1] > 1 && c[1] < 2 && c[2] > 1 && c[2] < 2) seeds[e] = 0;
  }
  const RemeshResult r = remesh_tets(m, seeds, {.radius_edge = 2.5, .min_dihedral = 10, .layers = 0, .max_attempts = 1});
  ASSERT_TRUE(r.stats.remeshed) << r.stats.failure;
  EXPECT_EQ(r.stats.attempts, 1);
  EXPECT_EQ(r.stats.layers, 0);
  EXPECT_EQ(r.stats.region_tets, r.stats.tets_before);
  EXPECT_EQ(r.stats.tets_kept, 0);
  EXPECT_EQ(r.stats.failing_before, 0);  // the seeds were given, not failing
  expect_invariants(m, r);
}

}  // namespace
}  // namespace pam::remesh
