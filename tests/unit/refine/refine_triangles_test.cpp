#include "refine/refine_triangles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "core/error.h"
#include "geom/predicates.h"
#include "mesh/generated_meshes_test_support.h"
#include "mesh/validate.h"
#include "model/box_geometry.h"
#include "model/design_model.h"
#include "quality/simplex_metrics.h"
#include "simplex/tri_complex.h"
#include "simplex/tri_flips.h"
#include "vt/mesh_model.h"

namespace pam::refine {

using simplex::TriComplex;
using simplex::TriFlipContext;
using simplex::flip_to_delaunay;
using simplex::violates_delaunay;

namespace {

using test::quad_grid;
using test::tet_grid;
using test::triangle_grid;

void scale_x(Mesh& m, double s) {
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v] *= s;
}

std::map<Ref, double> areas(const Mesh& m) {
  std::map<Ref, double> a;
  const ElementBlock& t = m.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    a[t.refs[e]] += std::abs(triangle_metrics(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.dimension == 2).area);
  }
  return a;
}

// Every side used by one triangle (planar) has an edge element on it, with the ref of the side it lies on.
void expect_boundary_edges_cover_boundary(const Mesh& m) {
  std::map<std::pair<Index, Index>, int> uses;
  const ElementBlock& t = m.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e)
    for (int k = 0; k < 3; ++k) {
      Index a = t.element(e)[k], b = t.element(e)[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      ++uses[{a, b}];
    }
  std::set<std::pair<Index, Index>> edges;
  const ElementBlock& eb = m.block(ElementType::Edge);
  for (std::size_t e = 0; e < eb.size(); ++e) {
    Index a = eb.element(e)[0], b = eb.element(e)[1];
    if (a > b) std::swap(a, b);
    edges.insert({a, b});
  }
  for (const auto& [k, n] : uses)
    if (n == 1) {
      EXPECT_TRUE(edges.count(k)) << "boundary side " << k.first << "-" << k.second << " has no edge";
    }
}

// A unit square grid stretched 4x in x: long thin triangles.
Mesh stretched_grid() {
  Mesh m = triangle_grid(6, 6);
  scale_x(m, 4.0);
  return m;
}

TEST(RefineTriangles, PlanarStretchedGridEndsWithNoBadTriangle) {
  const Mesh in = stretched_grid();
  RefineTriangleOptions o;
  o.radius_edge = 1.0;
  const TriangleRefineResult r = refine_triangles(in, nullptr, o);
  EXPECT_GT(r.stats.bad_input, 0);
  EXPECT_GT(r.stats.insertions_interior, 0);
  EXPECT_GT(r.stats.insertions_edge, 0);
  EXPECT_EQ(r.stats.bad_after, 0);
  EXPECT_TRUE(r.stats.target_met);
  EXPECT_EQ(triangle_quality(r.mesh, 1.0).over_bound, 0);
  const Validation v = validate(r.mesh);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.inverted.count, 0u);
  EXPECT_EQ(v.unreferenced_boundary_faces.count, 0u);
  const ElementBlock& t = r.mesh.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* n = t.element(e);
    EXPECT_EQ(orient2d(r.mesh.point(n[0]), r.mesh.point(n[1]), r.mesh.point(n[2])), Sign::Positive);
  }
  expect_boundary_edges_cover_boundary(r.mesh);
}

TEST(RefineTriangles, PlanarAreaIsPreservedAndBoundaryNodesStayOnTheirEdges) {
  const Mesh in = stretched_grid();
  RefineTriangleOptions o;
  o.radius_edge = 1.0;
  const TriangleRefineResult r = refine_triangles(in, nullptr, o);
  const auto a0 = areas(in), a1 = areas(r.mesh);
  ASSERT_EQ(a0.size(), a1.size());
  for (const auto& [ref, area] : a0) EXPECT_NEAR(a1.at(ref), area, 1e-12 * area);
  EXPECT_LE(r.stats.max_relative_area_change, 1e-12);
  // Edge refs of triangle_grid: 1 x = 0, 2 x = max, 3 y = 0, 4 y = max.
  const double xmax = 24, ymax = 6;
  const ElementBlock& eb = r.mesh.block(ElementType::Edge);
  for (std::size_t e = 0; e < eb.size(); ++e)
    for (int k = 0; k < 2; ++k) {
      const double* p = r.mesh.point(eb.element(e)[k]);
      switch (eb.refs[e]) {
        case 1: EXPECT_EQ(p[0], 0); break;
        case 2: EXPECT_EQ(p[0], xmax); break;
        case 3: EXPECT_EQ(p[1], 0); break;
        case 4: EXPECT_EQ(p[1], ymax); break;
        default: ADD_FAILURE() << "unexpected edge ref " << eb.refs[e];
      }
    }
}

TEST(RefineTriangles, NewNodesAreAppendedWithLineage) {
  const Mesh in = stretched_grid();
  RefineTriangleOptions o;
  o.radius_edge = 1.0;
  const TriangleRefineResult r = refine_triangles(in, nullptr, o);
  const std::size_t n0 = in.node_count();
  ASSERT_GT(r.mesh.node_count(), n0);
  for (std::size_t i = 0; i < 3 * n0; ++i) ASSERT_EQ(r.mesh.coords[i], in.coords[i]);
  ASSERT_EQ(r.insertions.size(), r.mesh.node_count() - n0);
  const ElementBlock& t0 = in.block(ElementType::Triangle);
  for (std::size_t i = 0; i < r.insertions.size(); ++i) {
    const lineage::Insertion& l = r.insertions[i];
    EXPECT_EQ(l.node, static_cast<Index>(n0 + i));
    ASSERT_GE(l.triangle, 0);
    ASSERT_LT(static_cast<std::size_t>(l.triangle), t0.size());
    const auto& b = l.triangle_barycentric;
    EXPECT_NEAR(b[0] + b[1] + b[2], 1.0, 1e-12);
    const Index* v = t0.element(l.triangle);
    for (int k = 0; k < 2; ++k) {
      const double x = b[0] * in.point(v[0])[k] + b[1] * in.point(v[1])[k] + b[2] * in.point(v[2])[k];
      EXPECT_NEAR(x, r.mesh.point(l.node)[k], 1e-9);
    }
    for (double w : b) EXPECT_GE(w, -1e-9) << "node " << l.node << " is not inside its input triangle";
    if (l.kind == lineage::InsertionKind::BoundaryEdge) {
      EXPECT_NE(l.edge[0], kNoIndex);
      EXPECT_GT(l.edge_parameter, 0);
      EXPECT_LT(l.edge_parameter, 1);
    } else {
      EXPECT_EQ(l.kind, lineage::InsertionKind::Interior);
      EXPECT_EQ(l.entity, 1);
    }
  }
}

TEST(RefineTriangles, KeptTrianglesComeFirstWithTheirNodeIds) {
  const Mesh in = stretched_grid();
  RefineTriangleOptions o;
  o.radius_edge = 1.0;
  const TriangleRefineResult r = refine_triangles(in, nullptr, o);
  const ElementBlock& t0 = in.block(ElementType::Triangle);
  const ElementBlock& t1 = r.mesh.block(ElementType::Triangle);
  EXPECT_EQ(r.stats.kept + r.stats.created, static_cast<std::int64_t>(t1.size()));
  EXPECT_EQ(r.stats.kept + r.stats.removed, static_cast<std::int64_t>(t0.size()));
  // The first `kept` output triangles are input triangles, in input order.
  std::size_t j = 0;
  for (std::int64_t e = 0; e < r.stats.kept; ++e) {
    while (j < t0.size() && !std::equal(t0.element(j), t0.element(j) + 3, t1.element(e))) ++j;
    ASSERT_LT(j, t0.size()) << "output triangle " << e << " is not an input triangle in order";
    ++j;
  }
}

TEST(RefineTriangles, IsDeterministic) {
  const Mesh in = stretched_grid();
  RefineTriangleOptions o;
  o.radius_edge = 1.0;
  const TriangleRefineResult a = refine_triangles(in, nullptr, o);
  const TriangleRefineResult b = refine_triangles(in, nullptr, o);
  EXPECT_EQ(a.mesh.coords, b.mesh.coords);
  EXPECT_EQ(a.mesh.block(ElementType::Triangle).nodes, b.mesh.block(ElementType::Triangle).nodes);
  EXPECT_EQ(a.mesh.block(ElementType::Edge).nodes, b.mesh.block(ElementType::Edge).nodes);
}

TEST(RefineTriangles, NoInsertOnlyFlipsAndNoSwapLeavesAGoodMeshAlone) {
  // Sheared: the grid's diagonals become the long ones, which flips replace.
  Mesh in = stretched_grid();
  for (std::size_t v = 0; v < in.node_count(); ++v) in.coords[3 * v] += 2 * in.coords[3 * v + 1];
  RefineTriangleOptions o;
  o.radius_edge = 1.0;
  o.insert = false;
  const TriangleRefineResult r = refine_triangles(in, nullptr, o);
  EXPECT_EQ(r.mesh.node_count(), in.node_count());
  EXPECT_EQ(r.stats.insertions(), 0);
  EXPECT_GT(r.stats.swap_flips, 0);

  // An equilateral-ish grid with a loose bound: nothing to do, nothing changed.
  const Mesh good = triangle_grid(4, 4);
  RefineTriangleOptions loose;
  loose.swap = false;
  const TriangleRefineResult g = refine_triangles(good, nullptr, loose);
  EXPECT_EQ(g.stats.bad_input, 0);
  EXPECT_EQ(g.stats.kept, static_cast<std::int64_t>(good.block(ElementType::Triangle).size()));
  EXPECT_EQ(g.mesh.block(ElementType::Triangle).nodes, good.block(ElementType::Triangle).nodes);

  // With flips on, a mesh with nothing over the bound is not flipped either,
  // even where a flip would be Delaunay (the sheared grid under a loose bound).
  Mesh sheared = triangle_grid(4, 4);
  for (std::size_t v = 0; v < sheared.node_count(); ++v) sheared.coords[3 * v] += 0.3 * sheared.coords[3 * v + 1];
  RefineTriangleOptions loose_swap;
  loose_swap.radius_edge = 3.0;
  const TriangleRefineResult k = refine_triangles(sheared, nullptr, loose_swap);
  EXPECT_EQ(k.stats.bad_input, 0);
  EXPECT_EQ(k.stats.swap_flips, 0);
  EXPECT_EQ(k.mesh.block(ElementType::Triangle).nodes, sheared.block(ElementType::Triangle).nodes);
}

TEST(RefineTriangles, SizingSplitsLongTriangles) {
  const Mesh in = triangle_grid(2, 2);
  RefineTriangleOptions o;
  o.size = 0.25;
  const TriangleRefineResult r = refine_triangles(in, nullptr, o);
  EXPECT_GT(r.stats.oversized_before, 0);
  EXPECT_EQ(r.stats.oversized_after, 0);
  const ElementBlock& t = r.mesh.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e)
    for (int k = 0; k < 3; ++k) {
      const double* a = r.mesh.point(t.element(e)[k]);
      const double* b = r.mesh.point(t.element(e)[(k + 1) % 3]);
      EXPECT_LE(std::hypot(a[0] - b[0], a[1] - b[1]), 1.5 * 0.25 + 1e-12);
    }
}

// A closed surface whose faces are not oriented alike (gmsh orients each
// surface on its own): a split of a model edge between two faces must halve
// the triangles on both sides and link the halves, whichever way each runs
// along the edge. Matched in one direction only, every split edge between
// faces of opposite orientation left a hanging node.
TEST(RefineTriangles, SplitsBetweenFacesOfEitherOrientationStayConforming) {
  const Mesh cube = tet_grid(1, 1, 1);
  Mesh m;
  m.dimension = 3;
  m.coords = cube.coords;
  m.node_refs.assign(cube.node_count(), 0);
  const ElementBlock& b = cube.block(ElementType::Triangle);
  ASSERT_EQ(b.size(), 12u);
  for (std::size_t e = 0; e < b.size(); ++e) {
    Index v[3] = {b.element(e)[0], b.element(e)[1], b.element(e)[2]};
    if (b.refs[e] % 2 == 0) std::swap(v[1], v[2]);  // every other face turned over
    m.block(ElementType::Triangle).add(v, b.refs[e]);
  }
  RefineTriangleOptions o;
  o.size = 0.2;
  const TriangleRefineResult r = refine_triangles(m, nullptr, o);
  EXPECT_TRUE(r.stats.target_met);
  EXPECT_GT(r.stats.insertions_edge, 0);
  std::map<std::pair<Index, Index>, int> uses;
  const ElementBlock& t = r.mesh.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e)
    for (int k = 0; k < 3; ++k) {
      const Index a = t.element(e)[k], c = t.element(e)[(k + 1) % 3];
      ++uses[{std::min(a, c), std::max(a, c)}];
    }
  for (const auto& [side, n] : uses) EXPECT_EQ(n, 2) << "side " << side.first << "-" << side.second;
}

TEST(RefineTriangles, RejectsVolumeMeshesQuadsAndInvertedTriangles) {
  EXPECT_THROW(refine_triangles(tet_grid(1, 1, 1), nullptr, {}), Error);
  EXPECT_THROW(refine_triangles(quad_grid(2, 2), nullptr, {}), Error);
  Mesh bad = triangle_grid(2, 2);
  std::swap(bad.block(ElementType::Triangle).nodes[0], bad.block(ElementType::Triangle).nodes[1]);
  try {
    refine_triangles(bad, nullptr, {});
    ADD_FAILURE() << "an inverted triangle was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(e.why().find("triangle 1 is inverted"), std::string::npos) << e.why();
  }
}

// ---- flips ----

TEST(TriFlips, FlipsANonDelaunayDiagonalButNotAConstrainedOne) {
  // A kite: the diagonal 0-2 is long, 1-3 is the Delaunay one.
  Mesh m;
  m.dimension = 2;
  m.add_node(0, 0, 0);
  m.add_node(2, -0.3, 0);
  m.add_node(4, 0, 0);
  m.add_node(2, 0.3, 0);
  const Index t1[3] = {0, 1, 2}, t2[3] = {0, 2, 3};
  m.block(ElementType::Triangle).add(t1, 1);
  m.block(ElementType::Triangle).add(t2, 1);
  {
    TriComplex c = TriComplex::from_mesh(m, true);
    TriFlipContext ctx;
    EXPECT_EQ(flip_to_delaunay(c, {}, ctx, 100), 1);
    const Mesh out = c.to_mesh(m);
    ASSERT_EQ(out.block(ElementType::Triangle).size(), 2u);
    const Index* a = out.block(ElementType::Triangle).element(0);
    const std::set<Index> first(a, a + 3);
    EXPECT_TRUE(first.count(1) && first.count(3)) << "the new diagonal joins nodes 1 and 3";
    EXPECT_TRUE(validate(out).valid());
  }
  const Index diagonal[2] = {0, 2};
  m.block(ElementType::Edge).add(diagonal, 7);
  TriComplex c = TriComplex::from_mesh(m, true);
  TriFlipContext ctx;
  EXPECT_EQ(flip_to_delaunay(c, {}, ctx, 100), 0);
}

TEST(TriFlips, NeverFlipsBetweenFacesOfDifferentRefs) {
  Mesh m;
  m.dimension = 2;
  m.add_node(0, 0, 0);
  m.add_node(2, -0.3, 0);
  m.add_node(4, 0, 0);
  m.add_node(2, 0.3, 0);
  const Index t1[3] = {0, 1, 2}, t2[3] = {0, 2, 3};
  m.block(ElementType::Triangle).add(t1, 1);
  m.block(ElementType::Triangle).add(t2, 2);
  TriComplex c = TriComplex::from_mesh(m, true);
  TriFlipContext ctx;
  EXPECT_EQ(flip_to_delaunay(c, {}, ctx, 100), 0);
  EXPECT_NE(c.segment(0, 2), kNoIndex);
}

TEST(TriFlips, DoesNotFoldASurfaceAcrossARidgeOfOneFace) {
  // Two triangles of one face meeting at a sharp ridge (90 degrees): the
  // flip the angle test asks for would fold the surface onto itself.
  Mesh m;
  m.dimension = 3;
  m.add_node(0, 0, 0);
  m.add_node(2, 0, 0);
  m.add_node(1, 0.1, 0);
  m.add_node(1, 0, -0.1);
  const Index t1[3] = {0, 1, 2}, t2[3] = {1, 0, 3};
  m.block(ElementType::Triangle).add(t1, 1);
  m.block(ElementType::Triangle).add(t2, 1);
  TriComplex c = TriComplex::from_mesh(m, false);
  EXPECT_TRUE(violates_delaunay(c, 0, 2));
  TriFlipContext ctx;
  EXPECT_EQ(flip_to_delaunay(c, {}, ctx, 100), 0);
}

// ---- surfaces ----

// The surface of a unit cube stretched 3x in x, refined against the
// geometry of the 3 x 1 x 1 box: every face in its own plane.
TEST(RefineTriangles, SurfaceBoxFacesStayPlanarWithTheirRefs) {
  Mesh in = test::box_geometry({1, 1, 1}, 3);
  in.dimension = 3;
  scale_x(in, 3.0);
  const DesignModel design = DesignModel::from_mesh(test::box_geometry({3, 1, 1}, 6), "box");
  const MeshModel model(design);
  RefineTriangleOptions o;
  o.radius_edge = 1.0;
  const TriangleRefineResult r = refine_triangles(in, &model, o);
  EXPECT_GT(r.stats.bad_input, 0);
  EXPECT_EQ(r.stats.bad_after, 0);
  EXPECT_FALSE(r.stats.planar);
  EXPECT_GT(r.stats.insertions(), 0);
  // Face refs of box_geometry: -x 1, +x 2, -y 3, +y 4, -z 5, +z 6.
  const double plane[7] = {0, 0, 3, 0, 1, 0, 1};
  const ElementBlock& t = r.mesh.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const int axis = (t.refs[e] - 1) / 2;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.mesh.point(t.element(e)[k])[axis], plane[t.refs[e]], 1e-12);
  }
  const auto a0 = areas(in), a1 = areas(r.mesh);
  for (const auto& [ref, area] : a0) EXPECT_NEAR(a1.at(ref), area, 1e-12 * area);
  const Validation v = validate(r.mesh);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.degenerate.count, 0u);
  // Orientation kept: each triangle's normal points the way its face's input triangles do.
  std::map<Ref, Vec3> normal_of_face;
  const ElementBlock& t0 = in.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t0.size(); ++e) {
    const double *a = in.point(t0.element(e)[0]), *b = in.point(t0.element(e)[1]), *c = in.point(t0.element(e)[2]);
    normal_of_face[t0.refs[e]] = cross(Vec3{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, Vec3{c[0] - a[0], c[1] - a[1], c[2] - a[2]});
  }
  for (std::size_t e = 0; e < t.size(); ++e) {
    const double *a = r.mesh.point(t.element(e)[0]), *b = r.mesh.point(t.element(e)[1]),
                 *c = r.mesh.point(t.element(e)[2]);
    const Vec3 n = cross(Vec3{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, Vec3{c[0] - a[0], c[1] - a[1], c[2] - a[2]});
    EXPECT_GT(dot(n, normal_of_face[t.refs[e]]), 0) << "triangle " << e << " of face " << t.refs[e] << " folded";
  }
}

// A disc of radius 1 (a closed model edge) stretched into an ellipse: new
// boundary nodes land on the model's ellipse, not on the mesh's chords.
TEST(RefineTriangles, BoundarySplitsAreProjectedOntoTheModelEdge) {
  auto disc = [](int segments, double sx) {
    Mesh m;
    m.dimension = 2;
    m.add_node(0, 0, 0);
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * std::numbers::pi * i / segments;
      m.add_node(sx * std::cos(a), std::sin(a), 0);
    }
    for (int i = 0; i < segments; ++i) {
      const Index t[3] = {0, 1 + i, 1 + (i + 1) % segments};
      m.block(ElementType::Triangle).add(t, 1);
      const Index e[2] = {1 + i, 1 + (i + 1) % segments};
      m.block(ElementType::Edge).add(e, 1);
    }
    m.corners.push_back(1);
    m.node_refs[1] = 1;
    return m;
  };
  const DesignModel design = DesignModel::from_mesh(disc(720, 2.0), "ellipse");
  const MeshModel model(design);
  const Mesh in = disc(8, 2.0);
  RefineTriangleOptions o;
  o.size = 0.3;  // boundary chords of about 1.2 to 1.5 must be split
  const TriangleRefineResult r = refine_triangles(in, &model, o);
  EXPECT_EQ(r.stats.bad_after, 0);
  EXPECT_EQ(r.stats.oversized_after, 0);
  EXPECT_GT(r.stats.insertions_edge, 0);
  EXPECT_GT(r.stats.max_projection, 0);
  std::size_t on_edge = 0;
  for (const lineage::Insertion& l : r.insertions) {
    if (l.kind != lineage::InsertionKind::BoundaryEdge) continue;
    ++on_edge;
    const double* p = r.mesh.point(l.node);
    EXPECT_TRUE(l.projected);
    EXPECT_NEAR(std::hypot(p[0] / 2.0, p[1]), 1.0, 1e-4) << "node " << l.node << " is off the ellipse";
  }
  EXPECT_GT(on_edge, 0u);
  EXPECT_TRUE(validate(r.mesh).valid());
  // The area moves toward the ellipse's (2 pi) and is reported.
  ASSERT_EQ(r.stats.faces.size(), 1u);
  EXPECT_GT(r.stats.faces[0].after, r.stats.faces[0].before);
  EXPECT_LT(r.stats.faces[0].after, 2 * std::numbers::pi);
}

// Three faces meeting on one edge (a T-junction of a multi-region surface):
// splitting that non-manifold edge splits the triangles of all three.
TEST(RefineTriangles, SplitsANonManifoldEdgeInEveryFaceOnIt) {
  Mesh m;
  m.dimension = 3;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(0.5, 0.1, 0);    // face 1: flat, its circumcentre far beyond the edge
  m.add_node(0.5, 0, 0.8);    // face 2
  m.add_node(0.5, -0.6, -0.6);  // face 3
  const Index t1[3] = {0, 1, 2}, t2[3] = {1, 0, 3}, t3[3] = {0, 1, 4};
  m.block(ElementType::Triangle).add(t1, 1);
  m.block(ElementType::Triangle).add(t2, 2);
  m.block(ElementType::Triangle).add(t3, 3);
  // Face 1's 11 degree corners lie between constrained edges: no insertion
  // can widen them, so they are reported, not refined; the size makes the edge split.
  RefineTriangleOptions o;
  o.size = 0.2;
  const TriangleRefineResult r = refine_triangles(m, nullptr, o);
  EXPECT_GT(r.stats.bad_input, 0);
  EXPECT_EQ(r.stats.oversized_after, 0);
  EXPECT_GT(r.stats.skipped_input_angles, 0);
  EXPECT_GT(r.stats.bad_after, 0);
  EXPECT_FALSE(r.stats.target_met);
  EXPECT_GT(r.stats.insertions_edge, 0);
  EXPECT_LT(r.stats.insertions(), 100) << "refinement cascaded toward a small input angle";
  std::map<Ref, int> per_face;
  const ElementBlock& t = r.mesh.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e) ++per_face[t.refs[e]];
  for (Ref f : {1, 2, 3}) EXPECT_GE(per_face[f], 2) << "face " << f << " was not split with the edge";
  const auto a0 = areas(m), a1 = areas(r.mesh);
  for (const auto& [ref, area] : a0) EXPECT_NEAR(a1.at(ref), area, 1e-12 * area);
  EXPECT_EQ(validate(r.mesh).degenerate.count, 0u);
}

// A fixed side under an obtuse triangle (remesh-region's patch border): its
// circumcentre lies beyond the side, the midpoint of a free side makes a
// thinner triangle on the same side, and so on. With a limit on the
// circumcentres one fixed side may stop, the refinement ends there and says
// where it ran away from; without one it goes on far longer.
TEST(RefineTriangles, EndsWhereAFixedSideStopsCircumcentreAfterCircumcentre) {
  Mesh m;
  m.dimension = 2;
  m.add_node(0, 0, 0);
  m.add_node(10, 0, 0);
  m.add_node(5, 1, 0);  // the obtuse corner above the fixed side 0-1
  m.add_node(5, 6, 0);
  const Index t0[3] = {0, 1, 2}, t1[3] = {0, 2, 3}, t2[3] = {2, 1, 3};
  m.block(ElementType::Triangle).add(t0, 1);
  m.block(ElementType::Triangle).add(t1, 1);
  m.block(ElementType::Triangle).add(t2, 1);
  RefineTriangleOptions o;
  o.fixed_sides = {{0, 1}};
  const TriangleRefineResult unlimited = refine_triangles(m, nullptr, o);
  EXPECT_EQ(unlimited.stats.ran_away_from, kNoIndex);
  o.max_fixed_side_blocks = 16;
  const TriangleRefineResult limited = refine_triangles(m, nullptr, o);
  EXPECT_EQ(limited.stats.ran_away_from, 0);
  EXPECT_LE(limited.stats.insertions(), 16);
  EXPECT_GT(unlimited.stats.insertions(), 10 * limited.stats.insertions());
  // The fixed side is never split either way.
  for (const TriangleRefineResult* r : {&unlimited, &limited}) {
    bool side = false;
    const ElementBlock& t = r->mesh.block(ElementType::Triangle);
    for (std::size_t e = 0; e < t.size(); ++e)
      for (int k = 0; k < 3; ++k) {
        const Index a = t.element(e)[k], b = t.element(e)[(k + 1) % 3];
        side = side || (std::min(a, b) == 0 && std::max(a, b) == 1);
      }
    EXPECT_TRUE(side);
  }
}

}  // namespace
}  // namespace pam::refine
