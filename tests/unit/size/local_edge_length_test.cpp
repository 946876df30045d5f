#include "size/local_edge_length.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/generated_meshes_test_support.h"

namespace pam::sizing {
namespace {

// One tet with edges 1, 2 and 3 from node 0 along the axes.
Mesh corner_tet() {
  Mesh m;
  m.coords = {0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3};
  m.node_refs.assign(4, 0);
  const Index t[4] = {0, 1, 2, 3};
  m.block(ElementType::Tetrahedron).add(t, 1);
  return m;
}

TEST(LocalEdgeLength, IsTheMeanOfTheEdgesAtEachNode) {
  const std::vector<double> h = local_edge_length(corner_tet());
  ASSERT_EQ(h.size(), 4u);
  EXPECT_DOUBLE_EQ(h[0], 2.0);
  EXPECT_DOUBLE_EQ(h[1], (1 + std::sqrt(5.0) + std::sqrt(10.0)) / 3);
  EXPECT_DOUBLE_EQ(h[3], (3 + std::sqrt(10.0) + std::sqrt(13.0)) / 3);
}

TEST(LocalEdgeLength, CountsAnEdgeOncePerElementHoldingIt) {
  // A second tet on the face opposite node 0: the face's edges count twice
  // at its nodes, the new node's three once each.
  Mesh m = corner_tet();
  m.coords.insert(m.coords.end(), {1, 2, 3});
  m.node_refs.push_back(0);
  const Index t[4] = {1, 3, 2, 4};
  m.block(ElementType::Tetrahedron).add(t, 1);
  const std::vector<double> h = local_edge_length(m);
  const double e12 = std::sqrt(5.0), e13 = std::sqrt(10.0);
  const double e14 = std::sqrt(13.0), e24 = std::sqrt(10.0), e34 = std::sqrt(5.0);
  EXPECT_DOUBLE_EQ(h[1], (1 + e12 + e13 + e12 + e13 + e14) / 6);
  EXPECT_DOUBLE_EQ(h[4], (e14 + e24 + e34) / 3);
}

TEST(LocalEdgeLength, TakesTrianglesWithoutTetsAndGivesZeroToALoneNode) {
  Mesh m;
  m.coords = {0, 0, 0, 4, 0, 0, 0, 3, 0, 9, 9, 9};
  m.node_refs.assign(4, 0);
  const Index t[3] = {0, 1, 2};
  m.block(ElementType::Triangle).add(t, 1);
  const std::vector<double> h = local_edge_length(m);
  EXPECT_DOUBLE_EQ(h[0], 3.5);
  EXPECT_DOUBLE_EQ(h[1], 4.5);
  EXPECT_DOUBLE_EQ(h[3], 0.0);
}

TEST(LocalEdgeLength, IsTheGridSpacingInsideAUniformGrid) {
  // Inside the unit grid every node sees the same star.
  const Mesh m = test::tet_grid(4, 4, 4);
  const std::vector<double> h = local_edge_length(m);
  double lo = INFINITY, hi = 0;
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const double* p = m.point(static_cast<Index>(n));
    if (p[0] < 1 || p[0] > 3 || p[1] < 1 || p[1] > 3 || p[2] < 1 || p[2] > 3) continue;
    lo = std::min(lo, h[n]);
    hi = std::max(hi, h[n]);
  }
  EXPECT_GT(lo, 1.0);
  EXPECT_LT(lo, std::sqrt(3.0));
  EXPECT_NEAR(hi, lo, 1e-12 * lo);
}

TEST(LocalEdgeLength, OnAPlanarGridTheDiagonalCounts) {
  // A 2 x 2 square as two triangles (0,1,3), (0,3,2): nodes 0 and 3 have
  // the sides and the diagonal, which both triangles hold; nodes 1 and 2
  // the sides alone.
  const Mesh m = test::triangle_grid(1, 1, {.h = 2.0});
  const std::vector<double> h = local_edge_length(m);
  ASSERT_EQ(h.size(), 4u);
  const double with_diagonal = (2 + 2 + 2 * 2 * std::sqrt(2.0)) / 4, without = 2.0;
  EXPECT_NEAR(h[0], with_diagonal, 1e-12);
  EXPECT_NEAR(h[1], without, 1e-12);
  EXPECT_NEAR(h[3], with_diagonal, 1e-12);
  EXPECT_NEAR(h[2], without, 1e-12);
}

TEST(LocalEdgeLength, ScalesWithTheMesh) {
  const std::vector<double> a = local_edge_length(test::tet_grid(2, 2, 2));
  const std::vector<double> b = local_edge_length(test::tet_grid(2, 2, 2, {.h = 3.0}));
  for (std::size_t n = 0; n < a.size(); ++n) EXPECT_NEAR(b[n], 3 * a[n], 1e-12);
}

TEST(LocalEdgeLength, AMeshOfEdgesAloneMeasuresZero) {
  Mesh m;
  m.coords = {0, 0, 0, 1, 0, 0};
  m.node_refs = {0, 0};
  const Index e[2] = {0, 1};
  m.block(ElementType::Edge).add(e, 1);
  EXPECT_EQ(local_edge_length(m), std::vector<double>(2, 0.0));
}

TEST(LocalEdgeLengthAlongBoundary, ABoundaryNodeTakesItsBoundaryEdgesOnly) {
  // The corner tet with its face (0, 1, 2) as a boundary triangle: nodes 0,
  // 1 and 2 measure that triangle's edges (each once, one triangle), node 3
  // is on no triangle and keeps the mean over the tet's edges.
  Mesh m = corner_tet();
  const Index f[3] = {0, 1, 2};
  m.block(ElementType::Triangle).add(f, 7);
  const std::vector<double> h = local_edge_length_along_boundary(m);
  const std::vector<double> all = local_edge_length(m);
  const double e01 = 1, e02 = 2, e12 = std::sqrt(5.0);
  EXPECT_DOUBLE_EQ(h[0], (e01 + e02) / 2);
  EXPECT_DOUBLE_EQ(h[1], (e01 + e12) / 2);
  EXPECT_DOUBLE_EQ(h[2], (e02 + e12) / 2);
  EXPECT_DOUBLE_EQ(h[3], all[3]);
  // The plain measure ignores the triangle: the tet's edges at node 0 (1, 2
  // and 3) give 2, not 1.5.
  EXPECT_DOUBLE_EQ(all[0], 2.0);
}

TEST(LocalEdgeLengthAlongBoundary, OnAGridTheSurfaceIsItsSpacingAndTheInsideUnchanged) {
  // tet_grid has its boundary triangles: a node on a face measures the
  // face's triangles (sides and diagonals), at most the mean over its tets,
  // which reach inwards along longer diagonals, and less at most nodes (a
  // node whose tets hold no cube diagonal measures the same).
  const Mesh m = test::tet_grid(3, 3, 3);
  ASSERT_FALSE(m.block(ElementType::Triangle).empty());
  const std::vector<double> h = local_edge_length_along_boundary(m);
  const std::vector<double> all = local_edge_length(m);
  int boundary = 0, smaller = 0;
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const double* p = m.point(static_cast<Index>(n));
    const bool inside = p[0] > 0 && p[0] < 3 && p[1] > 0 && p[1] < 3 && p[2] > 0 && p[2] < 3;
    if (inside) {
      EXPECT_DOUBLE_EQ(h[n], all[n]);
    } else {
      ++boundary;
      EXPECT_GE(h[n], 1.0);
      EXPECT_LE(h[n], std::sqrt(2.0));
      EXPECT_LE(h[n], all[n]);
      if (h[n] < all[n]) ++smaller;
    }
  }
  EXPECT_EQ(boundary, 4 * 4 * 4 - 2 * 2 * 2);
  EXPECT_GT(smaller, boundary / 2);
}

TEST(LocalEdgeLengthAlongBoundary, ATriangleMeshIsMeasuredAsLocalEdgeLengthDoes) {
  // Its boundary lines do not count: a planar mesh is measured over its
  // triangles alone.
  const Mesh m = test::triangle_grid(2, 2, {.h = 2.0});
  ASSERT_FALSE(m.block(ElementType::Edge).empty());
  EXPECT_EQ(local_edge_length_along_boundary(m), local_edge_length(m));
}

}  // namespace
}  // namespace pam::sizing
