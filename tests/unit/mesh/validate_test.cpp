#include "mesh/validate.h"

#include <gtest/gtest.h>

#include <utility>

#include "mesh/generated_meshes_test_support.h"

namespace pam {
namespace {

using test::GridModel;
using test::hex_grid;
using test::quad_grid;
using test::shuffled;
using test::tet_grid;
using test::triangle_grid;

constexpr GridModel kBare{.boundary = false, .edges = false, .corners = false};

std::size_t total_findings(const Validation& v) {
  return v.out_of_range.count + v.repeated_nodes.count + v.inverted.count + v.degenerate.count +
         v.nonmanifold_faces.count + v.nonconforming_faces.count + v.unreferenced_boundary_faces.count + v.detached_boundary_elements.count +
         v.nonmanifold_edges.count + v.nonmanifold_vertices.count;
}

Mesh single_tet(double dz = 1.0) {
  Mesh m;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(0, 1, 0);
  m.add_node(0.2, 0.3, dz);
  const Index t[4] = {0, 1, 2, 3};
  m.block(ElementType::Tetrahedron).add(t, 1);
  return m;
}

TEST(Validate, GeneratedMeshesAreValidWithEveryBoundaryFaceReferenced) {
  for (const Mesh& m : {tet_grid(3, 2, 4), shuffled(tet_grid(2, 3, 2)), hex_grid(3, 2, 2), shuffled(hex_grid(2, 2, 3)),
                        triangle_grid(4, 3), quad_grid(3, 5), shuffled(triangle_grid(3, 3))}) {
    const Validation v = validate(m);
    EXPECT_TRUE(v.valid());
    EXPECT_EQ(total_findings(v), 0u);
    EXPECT_EQ(v.planar, m.dimension == 2);
  }
}

TEST(Validate, BoundaryFacesWithoutBoundaryElementsAreCountedButAllowed) {
  const Validation v = validate(tet_grid(2, 2, 2, kBare));
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.unreferenced_boundary_faces.count, 6u * 2 * 2 * 2);
  EXPECT_EQ(v.unreferenced_boundary_faces.first.size(), kFindingsListed);
  EXPECT_EQ(v.unreferenced_boundary_faces.first[0][3], kNoIndex);  // triangles

  Mesh m = triangle_grid(3, 2);
  m.block(ElementType::Edge).clear();
  const Validation w = validate(m);
  EXPECT_TRUE(w.valid());
  EXPECT_EQ(w.unreferenced_boundary_faces.count, 10u);
}

TEST(Validate, SwappedTetIsInvertedAndNamed) {
  Mesh m = tet_grid(2, 2, 2);
  Index* t = m.block(ElementType::Tetrahedron).element(13);
  std::swap(t[0], t[1]);
  const Validation v = validate(m);
  EXPECT_FALSE(v.valid());
  EXPECT_EQ(v.inverted.count, 1u);
  ASSERT_EQ(v.inverted.first.size(), 1u);
  EXPECT_EQ(v.inverted.first[0], (ElementId{ElementType::Tetrahedron, 13}));
  EXPECT_EQ(v.degenerate.count, 0u);
}

TEST(Validate, FlatTetIsDegenerateExactly) {
  const Validation flat = validate(single_tet(0.0));
  EXPECT_EQ(flat.degenerate.count, 1u);
  EXPECT_EQ(flat.inverted.count, 0u);
  // A tiny but real height is neither.
  const Validation thin = validate(single_tet(1e-300));
  EXPECT_EQ(thin.degenerate.count, 0u);
  EXPECT_EQ(thin.inverted.count, 0u);
  EXPECT_EQ(validate(single_tet(-1e-300)).inverted.count, 1u);
}

TEST(Validate, HexOrientationFromItsCornerTets) {
  Mesh mirrored = hex_grid(1, 1, 1, kBare);
  Index* h = mirrored.block(ElementType::Hexahedron).element(0);
  for (int k = 0; k < 4; ++k) std::swap(h[k], h[k + 4]);
  EXPECT_EQ(validate(mirrored).inverted.count, 1u);

  // Node 6 dropped onto node 2: two corner tets flat, none negative.
  Mesh squashed = hex_grid(1, 1, 1, kBare);
  squashed.point(squashed.block(ElementType::Hexahedron).element(0)[6])[2] = 0.0;
  const Validation v = validate(squashed);
  EXPECT_EQ(v.degenerate.count, 1u);
  EXPECT_EQ(v.inverted.count, 0u);

  // Node 6 pushed through the bottom: inverted.
  Mesh pierced = hex_grid(1, 1, 1, kBare);
  pierced.point(pierced.block(ElementType::Hexahedron).element(0)[6])[2] = -0.5;
  EXPECT_EQ(validate(pierced).inverted.count, 1u);
}

TEST(Validate, PlanarElementsUseOrient2d) {
  Mesh m = triangle_grid(2, 2);
  std::swap(m.block(ElementType::Triangle).element(3)[1], m.block(ElementType::Triangle).element(3)[2]);
  Validation v = validate(m);
  EXPECT_EQ(v.inverted.count, 1u);
  EXPECT_EQ(v.inverted.first[0], (ElementId{ElementType::Triangle, 3}));

  // A reflex corner makes a quad inverted at that corner (negative Jacobian):
  // quad (0, 1, 3, 2) with node 2 moved from (0, 1) below the diagonal 0-3.
  Mesh q = quad_grid(1, 1, kBare);
  q.point(2)[0] = 0.5;
  q.point(2)[1] = 0.25;
  EXPECT_EQ(validate(q).inverted.count, 1u);

  // Triangle 1 = (0, 3, 2) with node 2 moved onto the diagonal 0-3.
  Mesh c = triangle_grid(1, 1, kBare);
  c.point(2)[0] = 0.5;
  c.point(2)[1] = 0.5;
  v = validate(c);
  EXPECT_EQ(v.degenerate.count, 1u);
  ASSERT_EQ(v.degenerate.first.size(), 1u);
  EXPECT_EQ(v.degenerate.first[0], (ElementId{ElementType::Triangle, 1}));
  EXPECT_EQ(v.inverted.count, 0u);
}

TEST(Validate, SurfaceTrianglesInThreeDimensionsHaveNoInversion) {
  Mesh m;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(0, 1, 0);
  m.add_node(2, 0, 0);
  const Index cw[3] = {0, 2, 1}, line[3] = {0, 1, 3};
  m.block(ElementType::Triangle).add(cw, 1);
  m.block(ElementType::Triangle).add(line, 1);
  const Validation v = validate(m);
  EXPECT_FALSE(v.planar);
  EXPECT_EQ(v.inverted.count, 0u);
  EXPECT_EQ(v.degenerate.count, 1u);
  EXPECT_EQ(v.degenerate.first[0], (ElementId{ElementType::Triangle, 1}));
}

TEST(Validate, BadIndicesAndRepeatsAreReportedWithoutThrowing) {
  Mesh m = tet_grid(1, 1, 1);
  m.block(ElementType::Tetrahedron).element(2)[3] = 1000;
  m.block(ElementType::Tetrahedron).element(4)[1] = -1;
  m.block(ElementType::Triangle).element(0)[1] = m.block(ElementType::Triangle).element(0)[0];
  Validation v;
  ASSERT_NO_THROW(v = validate(m));
  EXPECT_FALSE(v.valid());
  EXPECT_EQ(v.out_of_range.count, 2u);
  EXPECT_EQ(v.out_of_range.first[0], (ElementId{ElementType::Tetrahedron, 2}));
  EXPECT_EQ(v.out_of_range.first[1], (ElementId{ElementType::Tetrahedron, 4}));
  EXPECT_EQ(v.repeated_nodes.count, 1u);
  EXPECT_EQ(v.repeated_nodes.first[0], (ElementId{ElementType::Triangle, 0}));
}

TEST(Validate, ThreeTetsOnAFaceAreNonConforming) {
  Mesh m = single_tet();
  m.add_node(0.2, 0.3, -1);
  m.add_node(0.1, 0.1, 2);
  const Index b[4] = {0, 2, 1, 4}, c[4] = {0, 1, 2, 5};
  m.block(ElementType::Tetrahedron).add(b, 1);
  m.block(ElementType::Tetrahedron).add(c, 1);
  const Validation v = validate(m);
  EXPECT_FALSE(v.valid());
  EXPECT_EQ(v.nonmanifold_faces.count, 1u);
  const FaceNodes f = v.nonmanifold_faces.first[0];
  EXPECT_EQ(f[3], kNoIndex);
}

TEST(Validate, TetsTouchingAlongAnEdgeOrAtANodeMakeANonManifoldBoundary) {
  // Two tets sharing the edge 0-1 only.
  Mesh edge = single_tet();
  edge.add_node(0.5, -1, -1);
  edge.add_node(0.5, -1, 1);
  const Index t[4] = {0, 1, 5, 4};
  edge.block(ElementType::Tetrahedron).add(t, 1);
  ASSERT_EQ(validate(edge).inverted.count, 0u);
  const Validation v = validate(edge);
  EXPECT_EQ(v.nonmanifold_faces.count, 0u);
  EXPECT_EQ(v.nonmanifold_edges.count, 1u);
  EXPECT_EQ(v.nonmanifold_edges.first[0], (EdgeNodes{0, 1}));
  EXPECT_EQ(v.nonmanifold_vertices.count, 2u);
  EXPECT_FALSE(v.valid());

  // Two tets sharing node 0 only.
  Mesh tip = single_tet();
  tip.add_node(-1, 0, 0);
  tip.add_node(0, -1, 0);
  tip.add_node(0, 0, -1);
  const Index u[4] = {0, 5, 4, 6};
  tip.block(ElementType::Tetrahedron).add(u, 1);
  const Validation w = validate(tip);
  EXPECT_EQ(w.inverted.count, 0u);
  EXPECT_EQ(w.nonmanifold_edges.count, 0u);
  EXPECT_EQ(w.nonmanifold_vertices.count, 1u);
  EXPECT_EQ(w.nonmanifold_vertices.first[0], 0);
}

TEST(Validate, HexFaceMetByTwoTetFacesIsNonConforming) {
  // A unit hex and, on its top face (4, 5, 6, 7), two tets up to an apex,
  // split along the diagonal 4-6: no pyramid in between.
  Mesh m = hex_grid(1, 1, 1, kBare);
  const Index* h = m.block(ElementType::Hexahedron).element(0);
  const Index top[4] = {h[4], h[5], h[6], h[7]};
  const Index apex = m.add_node(0.5, 0.5, 2.0);
  const Index a[4] = {top[0], top[1], top[2], apex}, b[4] = {top[0], top[2], top[3], apex};
  m.block(ElementType::Tetrahedron).add(a, 2);
  m.block(ElementType::Tetrahedron).add(b, 2);
  const Validation v = validate(m);
  EXPECT_EQ(v.inverted.count, 0u);
  EXPECT_EQ(v.nonconforming_faces.count, 1u);
  ASSERT_EQ(v.nonconforming_faces.first.size(), 1u);
  EXPECT_NE(v.nonconforming_faces.first[0][3], kNoIndex);
  EXPECT_FALSE(v.valid());

  // Tets that only touch the hex at an edge are not an interface.
  Mesh apart = hex_grid(1, 1, 1, kBare);
  const Index far = apart.add_node(0.5, -1.0, 2.0);
  const Index* g = apart.block(ElementType::Hexahedron).element(0);
  const Index c[4] = {g[4], g[5], far, apart.add_node(0.5, -0.5, 3.0)};
  apart.block(ElementType::Tetrahedron).add(c, 2);
  EXPECT_EQ(validate(apart).nonconforming_faces.count, 0u);
}

TEST(Validate, BoundaryElementOffTheVolumeIsDetached) {
  Mesh m = tet_grid(1, 1, 1);
  const Index stray[3] = {1, 2, 4};  // every Kuhn tet holds nodes 0 and 7: no tet has this face
  m.block(ElementType::Triangle).add(stray, 9);
  const Validation v = validate(m);
  EXPECT_FALSE(v.valid());
  EXPECT_EQ(v.detached_boundary_elements.count, 1u);
  EXPECT_EQ(v.detached_boundary_elements.first[0],
            (ElementId{ElementType::Triangle, static_cast<Index>(m.block(ElementType::Triangle).size() - 1)}));
}

TEST(Validate, SurfaceMeshNonManifoldPieces) {
  Mesh fin;  // three triangles on the edge 0-1
  fin.add_node(0, 0, 0);
  fin.add_node(1, 0, 0);
  fin.add_node(0, 1, 0);
  fin.add_node(0, -1, 0);
  fin.add_node(0, 0, 1);
  for (Index apex : {2, 3, 4}) {
    const Index t[3] = {0, 1, apex};
    fin.block(ElementType::Triangle).add(t, 1);
  }
  const Validation v = validate(fin);
  EXPECT_EQ(v.nonmanifold_edges.count, 1u);
  EXPECT_EQ(v.nonmanifold_edges.first[0], (EdgeNodes{0, 1}));

  Mesh bowtie;  // two triangles sharing node 0 only
  bowtie.add_node(0, 0, 0);
  bowtie.add_node(1, 0, 0);
  bowtie.add_node(1, 1, 0);
  bowtie.add_node(-1, 0, 1);
  bowtie.add_node(-1, -1, 1);
  const Index a[3] = {0, 1, 2}, b[3] = {0, 3, 4};
  bowtie.block(ElementType::Triangle).add(a, 1);
  bowtie.block(ElementType::Triangle).add(b, 1);
  const Validation w = validate(bowtie);
  EXPECT_EQ(w.nonmanifold_edges.count, 0u);
  EXPECT_EQ(w.nonmanifold_vertices.count, 1u);

  // An open patch is fine: border edges are allowed on a surface mesh.
  Mesh patch = triangle_grid(3, 3, kBare);
  patch.dimension = 3;
  EXPECT_TRUE(validate(patch).valid());
}

TEST(Validate, PlanarBowtieIsANonManifoldVertex) {
  Mesh m;
  m.dimension = 2;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(1, 1, 0);
  m.add_node(-1, 0, 0);
  m.add_node(-1, -1, 0);
  const Index a[3] = {0, 1, 2}, b[3] = {0, 3, 4};
  m.block(ElementType::Triangle).add(a, 1);
  m.block(ElementType::Triangle).add(b, 1);
  const Validation v = validate(m);
  EXPECT_EQ(v.inverted.count, 0u);
  EXPECT_EQ(v.nonmanifold_vertices.count, 1u);
  EXPECT_EQ(v.nonmanifold_vertices.first[0], 0);
}

TEST(Validate, FindingsKeepTheFirstOffendersInMeshOrder) {
  Mesh m = tet_grid(2, 2, 2, kBare);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tets.size(); ++e) std::swap(tets.element(e)[0], tets.element(e)[1]);
  const Validation v = validate(m);
  EXPECT_EQ(v.inverted.count, tets.size());
  ASSERT_EQ(v.inverted.first.size(), kFindingsListed);
  for (std::size_t i = 0; i < kFindingsListed; ++i)
    EXPECT_EQ(v.inverted.first[i], (ElementId{ElementType::Tetrahedron, static_cast<Index>(i)}));
  // Inverting every tet keeps the mesh conforming.
  EXPECT_EQ(v.nonmanifold_faces.count, 0u);
  EXPECT_EQ(v.nonmanifold_edges.count, 0u);
}

TEST(Validate, ElementChecksOnThreadsFindWhatOnePassFinds) {
  // A grid large enough for several chunks, with inverted, flat and
  // repeated-node tets in each: the counts and the first offenders, in
  // mesh order, are those of one thread, whichever chunk they fall in.
  Mesh m = tet_grid(24, 24, 24, kBare);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  ASSERT_GT(tets.size(), 4u * 16384u);
  for (std::size_t e = 3; e < tets.size(); e += 997) std::swap(tets.element(e)[0], tets.element(e)[1]);
  for (std::size_t e = tets.size() / 2 + 5; e < tets.size(); e += 4999) tets.element(e)[3] = tets.element(e)[2];
  const auto same = [](const auto& a, const auto& b) {
    EXPECT_EQ(a.count, b.count);
    EXPECT_EQ(a.first, b.first);
  };
  const Validation one = validate_elements(m, 1);
  EXPECT_GT(one.inverted.count, kFindingsListed);
  EXPECT_GT(one.repeated_nodes.count, 0u);
  for (int threads : {2, 3, 8}) {
    const Validation v = validate_elements(m, threads);
    same(v.inverted, one.inverted);
    same(v.degenerate, one.degenerate);
    same(v.repeated_nodes, one.repeated_nodes);
    same(v.out_of_range, one.out_of_range);
  }
  // The repeated-node tets are past the first chunk: the first named is
  // the first of them.
  ASSERT_FALSE(one.repeated_nodes.first.empty());
  EXPECT_EQ(one.repeated_nodes.first.front().index, static_cast<Index>(tets.size() / 2 + 5));
  same(validate(m).inverted, one.inverted);
}

}  // namespace
}  // namespace pam
