#include "remesh/surface_remesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "geom/predicates.h"
#include "lineage/lineage.h"
#include "mesh/generated_meshes_test_support.h"
#include "mesh/validate.h"
#include "model/box_geometry.h"
#include "model/design_model.h"
#include "quality/simplex_metrics.h"
#include "remesh/remesh_region.h"
#include "vt/mesh_model.h"

namespace pam::remesh {
namespace {

Index grid_node(int nx, int ny, int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); }

std::int64_t triangles_over(const Mesh& m, double bound) {
  const ElementBlock& t = m.block(ElementType::Triangle);
  std::int64_t n = 0;
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    n += triangle_metrics(m.point(v[0]), m.point(v[1]), m.point(v[2]), false).radius_edge > bound ? 1 : 0;
  }
  return n;
}

double volume(const Mesh& m) {
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  double v = 0;
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* n = t.element(e);
    const double *a = m.point(n[0]), *b = m.point(n[1]), *c = m.point(n[2]), *d = m.point(n[3]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                 x[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    v += (u[0] * (w[1] * x[2] - w[2] * x[1]) - u[1] * (w[0] * x[2] - w[2] * x[0]) + u[2] * (w[0] * x[1] - w[1] * x[0])) / 6;
  }
  return v;
}

// A 5 x 5 x 4 tet grid whose z- face node (2, 2, 0) slid along the face
// near (3, 2, 0): the boundary triangles around it are needles,
// over the radius-edge bound, and so are the tets on them. The model is
// the box itself (its faces have the grid's refs: -x 1, +x 2, ... -z 5).
struct SlidBoundaryNode : ::testing::Test {
  SlidBoundaryNode()
      : mesh(slid()), design(DesignModel::from_mesh(test::box_geometry({5, 5, 4}, 5), "box")), model(design) {}
  static Mesh slid() {
    Mesh m = test::tet_grid(5, 5, 4, {.boundary = true, .edges = false, .corners = true});
    double* p = m.point(grid_node(5, 5, 2, 2, 0));
    p[0] += 0.9;
    p[1] += 0.3;
    return m;
  }
  Mesh mesh;
  DesignModel design;
  MeshModel model;
  RemeshOptions options{.radius_edge = 2.5, .min_dihedral = 0, .layers = 1, .max_attempts = 4};
};

// Without the surface remesh TetGen's -Y keeps the needles, and the tets
// on them stay over the bound; with the model the z- face inside the
// region is meshed again and the target is met. Removing the surface
// remesh (or the region's seeds on bad triangles) fails this test.
TEST_F(SlidBoundaryNode, TheModelFaceInsideTheRegionIsMeshedAgain) {
  ASSERT_GT(triangles_over(mesh, 2.5), 0);
  const RemeshResult old_way = remesh_region(mesh, options);
  EXPECT_GT(triangles_over(old_way.mesh, 2.5), 0);
  EXPECT_GT(old_way.stats.failing_after, 0);

  const RemeshResult r = remesh_region(mesh, options, &model);
  ASSERT_TRUE(r.stats.remeshed) << r.stats.failure;
  EXPECT_TRUE(r.stats.surface);
  EXPECT_GT(r.stats.bad_triangles_before, 0);
  EXPECT_EQ(r.stats.bad_triangles_after, 0);
  EXPECT_EQ(triangles_over(r.mesh, 2.5), 0);
  EXPECT_GT(r.stats.triangles_removed, 0);
  EXPECT_GT(r.stats.triangles_created, 0);
  EXPECT_TRUE(r.stats.target_met) << r.stats.failing_after << " tets fail";
  EXPECT_GT(r.stats.tets_kept, 0);

  // A valid conforming mesh, every boundary face under a triangle.
  const Validation v = validate(r.mesh);
  EXPECT_TRUE(v.valid()) << "inverted " << v.inverted.count << ", non-manifold faces " << v.nonmanifold_faces.count;
  EXPECT_EQ(v.unreferenced_boundary_faces.count, 0u);
  EXPECT_EQ(v.detached_boundary_elements.count, 0u);
  EXPECT_EQ(lineage::inconsistency(r.lineage), "");
  EXPECT_EQ(lineage::mismatch(r.lineage, mesh, r.mesh), "");
  // Every inserted node's weights are a convex combination (the lineage
  // schema's rule), the new surface nodes' on their old triangle's nodes.
  std::int64_t on_triangles = 0;
  for (const lineage::InsertedNode& n : r.lineage.inserted) {
    double sum = 0;
    for (double w : n.weights) {
      EXPECT_GE(w, 0);
      EXPECT_LE(w, 1);
      sum += w;
    }
    EXPECT_NEAR(sum, 1, 1e-12);
    on_triangles += n.from.size() == 3 ? 1 : 0;
  }
  EXPECT_EQ(on_triangles, r.stats.surface_nodes_inserted);
  // The box is planar: its volume is kept, every triangle lies on its face's plane.
  EXPECT_NEAR(volume(r.mesh), volume(mesh), 1e-9 * volume(mesh));
  const double plane[7] = {0, 0, 5, 0, 5, 0, 4};
  const ElementBlock& t = r.mesh.block(ElementType::Triangle);
  std::set<Ref> refs_before(mesh.block(ElementType::Triangle).refs.begin(), mesh.block(ElementType::Triangle).refs.end());
  std::set<Ref> refs_after(t.refs.begin(), t.refs.end());
  EXPECT_EQ(refs_before, refs_after);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const int axis = (t.refs[e] - 1) / 2;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.mesh.point(t.element(e)[k])[axis], plane[t.refs[e]], 1e-12);
  }
  // Kept triangles are the input's, node for node; every triangle of the
  // other faces is kept.
  const ElementBlock& t0 = mesh.block(ElementType::Triangle);
  const Index out_tri = static_cast<Index>(r.mesh.cell_offset(ElementType::Triangle));
  const Index in_tri = static_cast<Index>(mesh.cell_offset(ElementType::Triangle));
  std::size_t kept_other_faces = 0, other_faces = 0;
  for (std::size_t e = 0; e < t0.size(); ++e) other_faces += t0.refs[e] != 5 ? 1 : 0;
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index src = r.lineage.element_source[static_cast<std::size_t>(out_tri) + e];
    if (src == kNoIndex) {
      EXPECT_EQ(t.refs[e], 5) << "a new triangle off the z- face";
      continue;
    }
    const Index* a = t.element(e);
    const Index* b = t0.element(static_cast<std::size_t>(src - in_tri));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r.lineage.node_source[static_cast<std::size_t>(a[k])], b[k]);
    kept_other_faces += t.refs[e] != 5 ? 1 : 0;
  }
  EXPECT_EQ(kept_other_faces, other_faces);
}

// The region's border against the kept mesh is never split: every side of
// a new triangle that joins two input nodes of a kept tet is a side of the
// input (no kept tet face lost its neighbour).
TEST_F(SlidBoundaryNode, TheBorderWithTheKeptMeshIsFixed) {
  const TetFaces faces = tet_faces(mesh);
  std::vector<std::uint8_t> in = failing_tets(mesh, 2.5, 0);
  const std::vector<std::uint8_t> on_bad = tets_on_bad_triangles(mesh, 2.5);
  for (std::size_t t = 0; t < in.size(); ++t) in[t] |= on_bad[t];
  add_node_rings(faces, mesh, in, 1);
  Region region = manifold_region(faces, mesh, in);
  ASSERT_FALSE(region.parts.empty());
  std::vector<double> size(mesh.node_count(), 1.0);
  const SurfaceRemesh s = remesh_surface(mesh, faces, region, model, size, 2.5, 2.5);
  ASSERT_TRUE(s.changed);
  EXPECT_GT(s.fixed_sides, 0);
  EXPECT_EQ(s.bad_after, 0);
  // Every face of a kept tet on the region's side is still a face of the
  // region's surface, exactly.
  std::set<std::array<Index, 3>> surface;
  for (const RegionPart& p : region.parts)
    for (const auto& f : p.surface) surface.insert(sorted_face(f));
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (region.in_region[t]) continue;
    for (int k = 0; k < 4; ++k) {
      const Index u = faces.across(static_cast<Index>(t), k);
      if (u == kNoIndex || !region.in_region[static_cast<std::size_t>(u)]) continue;
      EXPECT_TRUE(surface.count(sorted_face(tet_face(tets.element(t), k)))) << "kept tet " << t << " face " << k;
    }
  }
  // The new nodes lie on the z- face, recorded as boundary-face insertions.
  EXPECT_EQ(s.insertions.size(), s.mesh.node_count() - mesh.node_count());
  for (const lineage::Insertion& l : s.insertions) {
    EXPECT_NEAR(s.mesh.point(l.node)[2], 0.0, 1e-12);
    if (l.kind == lineage::InsertionKind::BoundaryFace) {
      EXPECT_EQ(l.entity, 5);
    }
    EXPECT_NE(l.triangle, kNoIndex);
  }
}

}  // namespace
}  // namespace pam::remesh
