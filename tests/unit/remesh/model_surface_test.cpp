#include "remesh/model_surface.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "geom/predicates.h"
#include "mesh/generated_meshes_test_support.h"
#include "model/box_geometry.h"
#include "model/design_model.h"
#include "remesh/orientation.h"
#include "remesh/remesh_region.h"
#include "remesh/surface_crossings.h"
#include "remesh/tet_faces.h"
#include "vt/mesh_model.h"

namespace pam::remesh {
namespace {

Index grid_node(int nx, int ny, int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); }

double tets_volume(const Mesh& m) {
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  double v = 0;
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* n = t.element(e);
    v += signed_volume(m.point(n[0]), m.point(n[1]), m.point(n[2]), m.point(n[3]));
  }
  return v;
}

// A 5 x 5 x 4 tet grid and the box it meshes as its design model (faces
// -x 1, +x 2, -y 3, +y 4, -z 5, +z 6; the one volume 1), the model's
// faces cut 4 x 4, not as the grid's.
struct BoxAndItsModel : ::testing::Test {
  BoxAndItsModel()
      : mesh(test::tet_grid(5, 5, 4, {.boundary = true, .edges = true, .corners = true})),
        design(DesignModel::from_mesh(test::box_geometry({5, 5, 4}, 4), "box")),
        model(design) {}
  Mesh mesh;
  DesignModel design;
  MeshModel model;
  RemeshOptions options{.radius_edge = 2.5, .min_dihedral = 0, .layers = 1, .max_attempts = 4};
};

TEST_F(BoxAndItsModel, EveryPartGetsTheModelsTrianglesAsAClosedSurfaceItLiesInside) {
  const TetFaces faces = tet_faces(mesh);
  Region region = manifold_region(faces, mesh, std::vector<std::uint8_t>(mesh.block(ElementType::Tetrahedron).size(), 1));
  ASSERT_EQ(region.parts.size(), 1u);
  const ModelSurface ms = model_surface(mesh, region, model, 2.5);
  ASSERT_TRUE(ms.failure.empty()) << ms.failure;
  const SurfaceRemesh& s = ms.surface;
  ASSERT_TRUE(s.changed);
  // Six faces of 4 x 4 squares, two triangles each; every input triangle gone.
  EXPECT_EQ(s.mesh.block(ElementType::Triangle).size(), 6u * 32u);
  EXPECT_EQ(s.triangles_created, 6 * 32);
  EXPECT_EQ(s.triangles_removed, static_cast<std::int64_t>(mesh.block(ElementType::Triangle).size()));
  std::map<Ref, int> per_face;
  for (Ref r : s.mesh.block(ElementType::Triangle).refs) ++per_face[r];
  EXPECT_EQ(per_face, (std::map<Ref, int>{{1, 32}, {2, 32}, {3, 32}, {4, 32}, {5, 32}, {6, 32}}));
  // The model's twelve edges, four pieces each, and its eight corners.
  EXPECT_EQ(s.mesh.block(ElementType::Edge).size(), 12u * 4u);
  const std::set<Index> corners(s.mesh.corners.begin(), s.mesh.corners.end());
  std::set<Ref> corner_ids;
  for (Index c : corners)
    if (c >= static_cast<Index>(mesh.node_count())) corner_ids.insert(s.mesh.node_refs[static_cast<std::size_t>(c)]);
  EXPECT_EQ(corner_ids.size(), 8u);
  // The part's surface encloses the box, the part on its positive side:
  // the signed volumes over it add up to the box's.
  const RegionPart& part = region.parts.front();
  EXPECT_EQ(part.surface.size(), 6u * 32u);
  double enclosed = 0;
  const double* origin = s.mesh.point(part.surface.front()[0]);
  for (const auto& f : part.surface) enclosed += signed_volume(s.mesh.point(f[0]), s.mesh.point(f[1]), s.mesh.point(f[2]), origin);
  EXPECT_NEAR(enclosed, 100.0, 1e-9);
  EXPECT_NEAR(part.volume_change, 0.0, 1e-9);  // the same box
  // Every new node's lineage is an old boundary triangle it lies on.
  EXPECT_EQ(s.insertions.size(), s.mesh.node_count() - mesh.node_count());
  for (const lineage::Insertion& at : s.insertions) {
    ASSERT_NE(at.triangle, kNoIndex);
    for (double w : at.triangle_barycentric) EXPECT_GE(w, -1e-12);
  }
}

TEST_F(BoxAndItsModel, WholeFromModelFillsTheBoxInsideTheModelsSurface) {
  options.whole_from_model = true;
  // A seed, as the pipeline's gate that failed gives one.
  std::vector<std::uint8_t> seeds(mesh.block(ElementType::Tetrahedron).size(), 0);
  seeds[7] = 1;
  const RemeshResult r = remesh_tets(mesh, seeds, options, &model);
  ASSERT_TRUE(r.stats.remeshed) << r.stats.failure;
  EXPECT_TRUE(r.stats.from_model_surface);
  EXPECT_TRUE(r.stats.whole);
  EXPECT_EQ(r.stats.tets_kept, 0);
  EXPECT_NEAR(tets_volume(r.mesh), 100.0, 1e-9);
  EXPECT_EQ(r.mesh.block(ElementType::Triangle).size(), 6u * 32u);
  const ElementBlock& tets = r.mesh.block(ElementType::Tetrahedron);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const Index* v = tets.element(t);
    ASSERT_EQ(orient3d(r.mesh.point(v[0]), r.mesh.point(v[1]), r.mesh.point(v[2]), r.mesh.point(v[3])), Sign::Positive);
  }
}

// A model surface five times finer than the grid (its faces cut 20 x 20
// where the grid's are 5 x 5 and 5 x 4), with the grid as the mesh whose
// sizes the filling takes: the surface is coarsened to them before the
// filling, which then has about the grid's count, not twenty-five times
// its surface triangles; without the sizes it keeps the model's surface.
TEST(ModelSurfaceSizes, AFinerModelSurfaceIsCoarsenedToTheMeshsSizes) {
  const Mesh mesh = test::tet_grid(5, 5, 4, {.boundary = true, .edges = true, .corners = true});
  const DesignModel design = DesignModel::from_mesh(test::box_geometry({5, 5, 4}, 20), "box");
  const MeshModel model(design);
  RemeshOptions o{.radius_edge = 2.5, .min_dihedral = 0, .layers = 1, .max_attempts = 4};
  o.whole_from_model = true;
  std::vector<std::uint8_t> seeds(mesh.block(ElementType::Tetrahedron).size(), 0);
  seeds[3] = 1;
  const RemeshResult as_it_is = remesh_tets(mesh, seeds, o, &model);
  ASSERT_TRUE(as_it_is.stats.remeshed) << as_it_is.stats.failure;
  EXPECT_EQ(as_it_is.mesh.block(ElementType::Triangle).size(), 6u * 800u);
  EXPECT_EQ(as_it_is.stats.model_surface_collapses, 0);

  o.size_from = &mesh;  // the same node ids: no lineage
  const RemeshResult sized = remesh_tets(mesh, seeds, o, &model);
  ASSERT_TRUE(sized.stats.remeshed) << sized.stats.failure;
  EXPECT_GT(sized.stats.model_surface_collapses, 0);
  const std::size_t triangles = sized.mesh.block(ElementType::Triangle).size();
  EXPECT_LT(triangles, mesh.block(ElementType::Triangle).size() * 2) << triangles;
  EXPECT_LT(sized.mesh.block(ElementType::Tetrahedron).size(), 2 * mesh.block(ElementType::Tetrahedron).size());
  EXPECT_NEAR(tets_volume(sized.mesh), 100.0, 1e-9);
  std::set<Ref> faces(sized.mesh.block(ElementType::Triangle).refs.begin(), sized.mesh.block(ElementType::Triangle).refs.end());
  EXPECT_EQ(faces, (std::set<Ref>{1, 2, 3, 4, 5, 6}));
}

// The +z face's centre node pushed through the -z face: the boundary
// crosses itself, so no region around the folded tets can be filled. The
// model's own surface can: the fallback fills the whole box; without it the
// mesh comes back as it was (this fails when the fallback is removed).
TEST_F(BoxAndItsModel, ABoundaryThatCrossesItselfIsFilledInsideTheModelsSurface) {
  double* p = mesh.point(grid_node(5, 5, 2, 2, 4));
  p[2] = -1.0;
  {
    const ElementBlock& tb = mesh.block(ElementType::Triangle);
    std::vector<std::array<Index, 3>> tris(tb.size());
    for (std::size_t e = 0; e < tb.size(); ++e) tris[e] = {tb.element(e)[0], tb.element(e)[1], tb.element(e)[2]};
    ASSERT_FALSE(surface_crossings(mesh, tris).empty());
  }
  options.model_surface_fallback = false;
  const RemeshResult without = remesh_region(mesh, options, &model);
  EXPECT_FALSE(without.stats.remeshed);
  EXPECT_NE(without.stats.failure.find("crosses itself"), std::string::npos) << without.stats.failure;

  options.model_surface_fallback = true;
  const RemeshResult with = remesh_region(mesh, options, &model);
  ASSERT_TRUE(with.stats.remeshed) << with.stats.failure;
  EXPECT_TRUE(with.stats.from_model_surface);
  EXPECT_EQ(with.stats.inverted_after, 0);
  EXPECT_NEAR(tets_volume(with.mesh), 100.0, 1e-9);
  // Every old element is removed, every node new.
  EXPECT_EQ(with.stats.tets_kept, 0);
  EXPECT_EQ(with.lineage.input_nodes, static_cast<Index>(mesh.node_count()));
}

TEST_F(BoxAndItsModel, APartWhoseVolumeTheModelLacksIsRefused) {
  for (Ref& r : mesh.block(ElementType::Tetrahedron).refs) r = 7;
  const TetFaces faces = tet_faces(mesh);
  Region region = manifold_region(faces, mesh, std::vector<std::uint8_t>(mesh.block(ElementType::Tetrahedron).size(), 1));
  const ModelSurface ms = model_surface(mesh, region, model, 2.5);
  EXPECT_EQ(ms.failure, "volume 7 of the mesh is no volume of the model");
  EXPECT_FALSE(ms.surface.changed);
}

}  // namespace
}  // namespace pam::remesh
