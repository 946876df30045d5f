#include "smooth/element_shape.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pam::smooth {
namespace {

Mesh with_nodes(std::initializer_list<Vec3> points, int dimension = 3) {
  Mesh m;
  m.dimension = dimension;
  for (const Vec3& p : points) m.add_node(p[0], p[1], p[2]);
  return m;
}

TEST(SmoothElementShape, IdealShapesHaveMeanRatioOne) {
  const double s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);
  Mesh tet = with_nodes({{0, 0, 0}, {1, 0, 0}, {0.5, s3 / 2, 0}, {0.5, s3 / 6, s6 / 3}});
  const Index t[4] = {0, 1, 2, 3};
  EXPECT_NEAR(mean_ratio(tet, OrientationFrame::Volume, {ElementType::Tetrahedron, t}), 1.0, 1e-12);
  EXPECT_NEAR(inverse_mean_ratio(tet, OrientationFrame::Volume, {ElementType::Tetrahedron, t}), 1.0, 1e-12);

  Mesh tri = with_nodes({{0, 0, 0}, {2, 0, 0}, {1, s3, 0}}, 2);
  EXPECT_NEAR(mean_ratio(tri, OrientationFrame::Plane, {ElementType::Triangle, t}), 1.0, 1e-12);

  Mesh quad = with_nodes({{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {0, 3, 0}}, 2);
  EXPECT_NEAR(mean_ratio(quad, OrientationFrame::Plane, {ElementType::Quadrilateral, t}), 1.0, 1e-12);

  Mesh hex = with_nodes({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}});
  const Index h[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_NEAR(mean_ratio(hex, OrientationFrame::Volume, {ElementType::Hexahedron, h}), 1.0, 1e-12);
  EXPECT_TRUE(is_valid(hex, OrientationFrame::Volume, {ElementType::Hexahedron, h}));
}

TEST(SmoothElementShape, DistortedShapesScoreBelowOne) {
  Mesh quad = with_nodes({{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {0, 1, 0}}, 2);
  const Index q[4] = {0, 1, 2, 3};
  const double r = mean_ratio(quad, OrientationFrame::Plane, {ElementType::Quadrilateral, q});
  EXPECT_NEAR(r, 2.0 * 4 / 17, 1e-12);  // 2 det / (|e1|^2 + |e2|^2) at every corner
  EXPECT_NEAR(inverse_mean_ratio(quad, OrientationFrame::Plane, {ElementType::Quadrilateral, q}), 17.0 / 8, 1e-12);
}

TEST(SmoothElementShape, InvertedTetIsNegativeAndInvalid) {
  Mesh tet = with_nodes({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}});
  const Index t[4] = {0, 1, 2, 3};
  const ElementView v{ElementType::Tetrahedron, t};
  EXPECT_LT(mean_ratio(tet, OrientationFrame::Volume, v), 0.0);
  EXPECT_FALSE(is_valid(tet, OrientationFrame::Volume, v));
  EXPECT_TRUE(std::isinf(inverse_mean_ratio(tet, OrientationFrame::Volume, v)));
  tet.point(3)[2] = 1;
  EXPECT_TRUE(is_valid(tet, OrientationFrame::Volume, v));
  EXPECT_GT(mean_ratio(tet, OrientationFrame::Volume, v), 0.0);
}

TEST(SmoothElementShape, FlatTetIsInvalidExactly) {
  // (0.1, 0.2, 0) lies exactly in the base plane z = 0.
  Mesh tet = with_nodes({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.1, 0.2, 0}});
  const Index t[4] = {0, 1, 2, 3};
  EXPECT_FALSE(is_valid(tet, OrientationFrame::Volume, {ElementType::Tetrahedron, t}));
  EXPECT_EQ(mean_ratio(tet, OrientationFrame::Volume, {ElementType::Tetrahedron, t}), 0.0);
}

TEST(SmoothElementShape, HexWithACornerPushedThroughIsInvalid) {
  Mesh hex = with_nodes({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}});
  const Index h[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  const ElementView v{ElementType::Hexahedron, h};
  hex.point(6)[0] = hex.point(6)[1] = hex.point(6)[2] = -0.5;  // far past the opposite corner
  EXPECT_FALSE(is_valid(hex, OrientationFrame::Volume, v));
  EXPECT_LT(mean_ratio(hex, OrientationFrame::Volume, v), 0.0);
  double dets[kMaxCorners], norms[kMaxCorners];
  ASSERT_EQ(corner_jacobians(hex, OrientationFrame::Volume, v, dets, norms), 8);
  EXPECT_LT(dets[6], 0.0);
  EXPECT_DOUBLE_EQ(dets[0], 1.0);  // corner 0 does not see node 6
}

TEST(SmoothElementShape, SurfaceTriangleIsMeasuredAgainstTheNormal) {
  Mesh tri = with_nodes({{0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
  const Index t[3] = {0, 1, 2};
  ElementView v{ElementType::Triangle, t, {0, 0, 1}};
  EXPECT_TRUE(is_valid(tri, OrientationFrame::Surface, v));
  EXPECT_GT(mean_ratio(tri, OrientationFrame::Surface, v), 0.0);
  v.normal = {0, 0, -1};
  EXPECT_FALSE(is_valid(tri, OrientationFrame::Surface, v));
  EXPECT_LT(mean_ratio(tri, OrientationFrame::Surface, v), 0.0);
}

TEST(SmoothElementShape, ClockwiseQuadIsInvalidInThePlane) {
  Mesh quad = with_nodes({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, 2);
  const Index q[4] = {0, 1, 2, 3};
  EXPECT_FALSE(is_valid(quad, OrientationFrame::Plane, {ElementType::Quadrilateral, q}));
  // A non-convex ("arrow") quad has one inverted corner.
  Mesh arrow = with_nodes({{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}}, 2);
  EXPECT_FALSE(is_valid(arrow, OrientationFrame::Plane, {ElementType::Quadrilateral, q}));
  EXPECT_LT(mean_ratio(arrow, OrientationFrame::Plane, {ElementType::Quadrilateral, q}), 0.0);
}

}  // namespace
}  // namespace pam::smooth

namespace pam::smooth {
namespace {

// Central differences of inverse_mean_ratio at node `local`, along the
// axes the frame lets it move in.
Vec3 numerical_gradient(Mesh& m, OrientationFrame frame, const ElementView& e, int local) {
  const double h = 1e-6;
  Vec3 g{0, 0, 0};
  double* x = m.point(e.nodes[local]);
  for (int k = 0; k < (frame == OrientationFrame::Plane ? 2 : 3); ++k) {
    const double keep = x[k];
    x[k] = keep + h;
    const double fp = inverse_mean_ratio(m, frame, e);
    x[k] = keep - h;
    const double fm = inverse_mean_ratio(m, frame, e);
    x[k] = keep;
    g[k] = (fp - fm) / (2 * h);
  }
  return g;
}

void expect_gradient_matches(Mesh& m, OrientationFrame frame, const ElementView& e) {
  for (int local = 0; local < nodes_per_element(e.type); ++local) {
    double value = 0;
    Vec3 analytic{0, 0, 0};
    ASSERT_TRUE(inverse_mean_ratio_gradient(m, frame, e, local, &value, &analytic));
    EXPECT_NEAR(value, inverse_mean_ratio(m, frame, e), 1e-12);
    const Vec3 numeric = numerical_gradient(m, frame, e, local);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(analytic[k], numeric[k], 1e-6 * (1 + std::abs(numeric[k])))
          << element_type_name(e.type) << " node " << local << " axis " << k;
  }
}

TEST(SmoothElementShapeGradient, MatchesCentralDifferencesOnEveryType) {
  Mesh tet = with_nodes({{0.1, 0, 0}, {1.2, 0.1, 0}, {0.4, 0.9, 0.1}, {0.3, 0.2, 0.8}});
  const Index t[4] = {0, 1, 2, 3};
  expect_gradient_matches(tet, OrientationFrame::Volume, {ElementType::Tetrahedron, t});

  Mesh tri = with_nodes({{0, 0, 0}, {2, 0.3, 0}, {0.7, 1.1, 0}}, 2);
  expect_gradient_matches(tri, OrientationFrame::Plane, {ElementType::Triangle, t});

  // A triangle tilted out of the xy plane, measured against a tilted normal.
  Mesh tilted = with_nodes({{0, 0, 0}, {2, 0.3, 0.5}, {0.7, 1.1, 0.2}});
  expect_gradient_matches(tilted, OrientationFrame::Surface,
                          {ElementType::Triangle, t, normalized(Vec3{-0.2, -0.1, 1.0})});

  Mesh quad = with_nodes({{0, 0, 0}, {3, 0.2, 0}, {3.3, 2.5, 0}, {-0.2, 3, 0}}, 2);
  expect_gradient_matches(quad, OrientationFrame::Plane, {ElementType::Quadrilateral, t});

  Mesh hex = with_nodes({{0, 0, 0}, {1.1, 0, 0.1}, {1, 1.2, 0}, {0, 0.9, -0.1},
                         {0.1, 0, 1}, {1, 0.1, 1.2}, {1.2, 1, 0.9}, {0, 1, 1.1}});
  const Index h[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  expect_gradient_matches(hex, OrientationFrame::Volume, {ElementType::Hexahedron, h});
}

TEST(SmoothElementShapeGradient, IsRefusedWhereTheBarrierIsInfinite) {
  Mesh tet = with_nodes({{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}});  // inverted
  const Index t[4] = {0, 1, 2, 3};
  double value = -1;
  Vec3 g{7, 7, 7};
  EXPECT_FALSE(inverse_mean_ratio_gradient(tet, OrientationFrame::Volume, {ElementType::Tetrahedron, t}, 0, &value, &g));
  EXPECT_EQ(value, -1);
  EXPECT_EQ(g[0], 7);
}

TEST(SmoothElementShapeGradient, VanishesAtTheIdealTet) {
  const double s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);
  Mesh tet = with_nodes({{0, 0, 0}, {1, 0, 0}, {0.5, s3 / 2, 0}, {0.5, s3 / 6, s6 / 3}});
  const Index t[4] = {0, 1, 2, 3};
  double value = 0;
  Vec3 g{1, 1, 1};
  ASSERT_TRUE(inverse_mean_ratio_gradient(tet, OrientationFrame::Volume, {ElementType::Tetrahedron, t}, 3, &value, &g));
  EXPECT_NEAR(value, 1.0, 1e-12);
  EXPECT_LT(norm(g), 1e-12);
}

}  // namespace
}  // namespace pam::smooth
