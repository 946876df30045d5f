#include "coarsen/coarsen_triangles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "coarsen/coarsen.h"
#include "coarsen/coarsen_lineage.h"
#include "core/error.h"
#include "geom/predicates.h"
#include "lineage/lineage.h"
#include "mesh/generated_meshes_test_support.h"
#include "simplex/simplex_test_support.h"

namespace pam::coarsen {
namespace {

void scale_y(Mesh& m, double s) {
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 1] *= s;
}

double area(const Mesh& m) {
  double a = 0;
  const ElementBlock& t = m.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    const double *p = m.point(v[0]), *q = m.point(v[1]), *r = m.point(v[2]);
    a += 0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
  }
  return a;
}

CoarsenOptions from(const Mesh& original) {
  CoarsenOptions o;
  o.size_from = &original;
  o.radius_edge = 2.5;
  return o;
}

TEST(CoarsenTriangles, AShrunkPlateGetsAboutTheOriginalsDensityBack) {
  const Mesh original = test::triangle_grid(8, 8);
  Mesh copy = original;
  scale_y(copy, 0.5);
  const CoarsenResult r = coarsen_triangles(copy, nullptr, from(original));
  const std::size_t before = copy.block(ElementType::Triangle).size(), after = r.mesh.block(ElementType::Triangle).size();
  // A fresh mesh of 8 x 4 would have 64 triangles; the copy has 128.
  EXPECT_LT(after, before * 3 / 4);
  EXPECT_GT(after, before / 4);
  EXPECT_EQ(test::count_not_counter_clockwise(r.mesh), 0u);
  EXPECT_NEAR(area(r.mesh), area(copy), 1e-12 * area(copy));
  EXPECT_LT(r.stats.max_relative_region_change, 1e-12);
  EXPECT_GT(r.stats.collapses_by_dim[1], 0);  // along the shrunk sides
  EXPECT_GT(r.stats.collapses_by_dim[2], 0);
  EXPECT_FALSE(r.stats.tets);
  EXPECT_TRUE(r.stats.planar);
  // The corners stay, with their refs; the sides' segments keep theirs.
  ASSERT_EQ(r.mesh.corners.size(), 4u);
  for (Index c : copy.corners) {
    ASSERT_NE(r.old_to_new[c], kNoIndex);
    EXPECT_EQ(std::memcmp(r.mesh.point(r.old_to_new[c]), copy.point(c), 3 * sizeof(double)), 0);
  }
  std::vector<Ref> refs = r.mesh.block(ElementType::Edge).refs;
  std::sort(refs.begin(), refs.end());
  refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  EXPECT_EQ(refs, (std::vector<Ref>{1, 2, 3, 4}));
  // Each side still runs from corner to corner: the boundary length.
  double length = 0;
  const ElementBlock& e = r.mesh.block(ElementType::Edge);
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double *p = r.mesh.point(e.element(k)[0]), *q = r.mesh.point(e.element(k)[1]);
    length += std::hypot(p[0] - q[0], p[1] - q[1]);
  }
  EXPECT_NEAR(length, 2 * (8 + 4), 1e-12);
}

TEST(CoarsenTriangles, TheLineageAccountsForEveryNodeAndElement) {
  const Mesh original = test::triangle_grid(6, 6);
  Mesh copy = original;
  scale_y(copy, 0.4);
  const CoarsenResult r = coarsen_triangles(copy, nullptr, from(original));
  const lineage::Lineage l = coarsen_lineage(copy, r);
  EXPECT_EQ(lineage::inconsistency(l), "");
  EXPECT_EQ(lineage::mismatch(l, copy, r.mesh), "");
  EXPECT_EQ(lineage::counts(l).nodes[static_cast<int>(lineage::NodeFate::Merged)], r.stats.collapses());
}

TEST(CoarsenTriangles, AnUnshrunkPlateIsLeftAsItIs) {
  const Mesh original = test::triangle_grid(5, 5);
  const CoarsenResult r = coarsen_triangles(original, nullptr, from(original));
  EXPECT_EQ(r.stats.collapses(), 0);
  EXPECT_EQ(r.mesh.coords, original.coords);
  EXPECT_EQ(r.mesh.block(ElementType::Triangle).nodes, original.block(ElementType::Triangle).nodes);
}

// A quarter annulus (inner radius 2, outer 4) in polar rings: its curved
// sides are model edges 1 (inner) and 2 (outer), the straight ones 3 and 4.
Mesh quarter_annulus(int rings, int sectors, double squash) {
  Mesh m;
  m.dimension = 2;
  auto node = [&](int i, int j) { return static_cast<Index>(i * (sectors + 1) + j); };
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= sectors; ++j) {
      const double r = 2 + 2.0 * i / rings, a = 1.5707963267948966 * j / sectors;
      m.add_node(r * std::cos(a), squash * r * std::sin(a), 0.0);
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const Index a[3] = {node(i, j), node(i + 1, j), node(i + 1, j + 1)};
      const Index b[3] = {node(i, j), node(i + 1, j + 1), node(i, j + 1)};
      m.block(ElementType::Triangle).add(a, 1);
      m.block(ElementType::Triangle).add(b, 1);
    }
  for (int j = 0; j < sectors; ++j) {
    const Index in[2] = {node(0, j + 1), node(0, j)}, out[2] = {node(rings, j), node(rings, j + 1)};
    m.block(ElementType::Edge).add(in, 1);
    m.block(ElementType::Edge).add(out, 2);
  }
  for (int i = 0; i < rings; ++i) {
    const Index x[2] = {node(i, 0), node(i + 1, 0)}, y[2] = {node(i + 1, sectors), node(i, sectors)};
    m.block(ElementType::Edge).add(x, 3);
    m.block(ElementType::Edge).add(y, 4);
  }
  for (Index c : {node(0, 0), node(rings, 0), node(0, sectors), node(rings, sectors)}) {
    m.corners.push_back(c);
    m.node_refs[c] = static_cast<Ref>(m.corners.size());
  }
  return m;
}

TEST(CoarsenTriangles, OnACurvedBoundaryNoTriangleGetsAllItsNodesOnOneEdge) {
  // Squashed along y, the arcs' segments near the y axis shrink; collapsing
  // along the inner arc must never leave a triangle with its three nodes on
  // it (rule (f)). The area changes by the chords: reported, not kept.
  const Mesh original = quarter_annulus(2, 16, 1.0);
  const Mesh copy = quarter_annulus(2, 16, 0.4);
  const CoarsenResult r = coarsen_triangles(copy, nullptr, from(original));
  EXPECT_GT(r.stats.collapses_by_dim[1], 0);
  EXPECT_EQ(test::count_not_counter_clockwise(r.mesh), 0u);
  std::vector<std::vector<Ref>> on(r.mesh.node_count());
  const ElementBlock& e = r.mesh.block(ElementType::Edge);
  for (std::size_t k = 0; k < e.size(); ++k)
    for (int s = 0; s < 2; ++s) on[static_cast<std::size_t>(e.element(k)[s])].push_back(e.refs[k]);
  const ElementBlock& t = r.mesh.block(ElementType::Triangle);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Index* v = t.element(k);
    for (Ref ref : on[static_cast<std::size_t>(v[0])]) {
      const auto has = [&](Index n) { return std::count(on[n].begin(), on[n].end(), ref) > 0; };
      EXPECT_FALSE(has(v[1]) && has(v[2])) << "triangle " << k << " lies on edge " << ref;
    }
  }
  EXPECT_GT(r.stats.max_relative_region_change, 0);
  EXPECT_LT(r.stats.max_relative_region_change, 0.05);
}

TEST(CoarsenTriangles, ASurfaceCoarsensWithinItsFaces) {
  // The unit grid as a surface: the plane z = 0 read as a 3D surface mesh.
  const Mesh original = [] {
    Mesh m = test::triangle_grid(6, 6);
    m.dimension = 3;
    return m;
  }();
  Mesh copy = original;
  scale_y(copy, 0.5);
  const CoarsenResult r = coarsen_triangles(copy, nullptr, from(original));
  EXPECT_FALSE(r.stats.planar);
  EXPECT_GT(r.stats.collapses(), 0);
  EXPECT_EQ(r.stats.quality_after.inverted, 0);
  for (std::size_t n = 0; n < r.mesh.node_count(); ++n) EXPECT_EQ(r.mesh.coords[3 * n + 2], 0.0);
}

TEST(CoarsenTriangles, QuadrilateralsAndHexahedraAreRefused) {
  CoarsenOptions o;
  o.size = 1;
  EXPECT_THROW(coarsen(test::quad_grid(2, 2), nullptr, o), Error);
}

}  // namespace
}  // namespace pam::coarsen
