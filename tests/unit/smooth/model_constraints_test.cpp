#include "smooth/model_constraints.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace pam::smooth {
namespace {

// The unit square in the plane z = 0.5 as a design model: corners 1..4,
// edges 1..4 (edge 1 along y = 0), face 7.
DesignModel square_model() {
  Mesh g;
  g.add_node(0, 0, 0.5, 1);
  g.add_node(1, 0, 0.5, 2);
  g.add_node(1, 1, 0.5, 3);
  g.add_node(0, 1, 0.5, 4);
  g.corners = {0, 1, 2, 3};
  for (Index i = 0; i < 4; ++i) {
    const Index e[2] = {i, static_cast<Index>((i + 1) % 4)};
    g.block(ElementType::Edge).add(e, i + 1);
  }
  const Index t1[3] = {0, 1, 2}, t2[3] = {0, 2, 3};
  g.block(ElementType::Triangle).add(t1, 7);
  g.block(ElementType::Triangle).add(t2, 7);
  return DesignModel::from_mesh(std::move(g), "square.mesh");
}

TEST(SmoothModelConstraints, MotionFollowsTheEntityDimension) {
  const DesignModel design = square_model();
  const MeshModel model(design);
  const ModelConstraints c(model, {{0, 1}, {1, 1}, {2, 7}, {-1, 0}}, false);
  EXPECT_EQ(c.motion(0), NodeMotion::Fixed);
  EXPECT_EQ(c.motion(1), NodeMotion::Curve);
  EXPECT_EQ(c.motion(2), NodeMotion::Surface);
  EXPECT_EQ(c.motion(3), NodeMotion::Fixed);
  const ModelConstraints planar(model, {{0, 1}, {1, 1}, {2, 7}, {-1, 0}}, true);
  EXPECT_EQ(planar.motion(2), NodeMotion::Free);
}

TEST(SmoothModelConstraints, ProjectsOntoTheEntityAndGivesItsDirection) {
  const DesignModel design = square_model();
  const MeshModel model(design);
  const ModelConstraints c(model, {{1, 1}, {2, 7}}, false);
  const Vec3 on_edge = c.project(0, {0.3, 0.2, 0.9});
  EXPECT_NEAR(on_edge[0], 0.3, 1e-12);
  EXPECT_NEAR(on_edge[1], 0.0, 1e-12);
  EXPECT_NEAR(on_edge[2], 0.5, 1e-12);
  const Vec3 t = c.direction(0, on_edge);
  EXPECT_NEAR(std::abs(t[0]), 1.0, 1e-12);
  const Vec3 on_face = c.project(1, {0.4, 0.6, -2});
  EXPECT_NEAR(on_face[2], 0.5, 1e-12);
  EXPECT_NEAR(on_face[0], 0.4, 1e-12);
  const Vec3 n = c.direction(1, on_face);
  EXPECT_NEAR(std::abs(n[2]), 1.0, 1e-12);
}

// A unit disc in z = 0 as a design model: its circle a closed edge (edge 1)
// of `segments` chords from the corner at angle 0, the face (7) a fan.
DesignModel disc_model(int segments) {
  Mesh g;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    g.add_node(std::cos(a), std::sin(a), 0, i == 0 ? 1 : 0);
  }
  g.add_node(0, 0, 0, 0);
  g.corners = {0};
  for (int i = 0; i < segments; ++i) {
    const Index e[2] = {static_cast<Index>(i), static_cast<Index>((i + 1) % segments)};
    g.block(ElementType::Edge).add(e, 1);
    const Index t[3] = {static_cast<Index>(segments), static_cast<Index>(i), static_cast<Index>((i + 1) % segments)};
    g.block(ElementType::Triangle).add(t, 7);
  }
  return DesignModel::from_mesh(std::move(g), "disc.mesh");
}

TEST(SmoothModelConstraints, ACurveNodesDirectionIsTheSmoothCurvesTangent) {
  // Twelve chords of 30 degrees. On a polyline vertex (the corner at angle
  // 0 too, the closed edge's seam) the direction is the circle's tangent,
  // not either chord's (15 degrees off it); along a chord it turns with the
  // cubic through the vertices, the chord's own direction at its middle
  // only. The node itself stays on the chord.
  const DesignModel design = disc_model(12);
  const MeshModel model(design);
  const ModelConstraints c(model, {{1, 1}}, false);
  for (int k : {0, 1, 4, 11}) {
    const double a = k * M_PI / 6;
    const Vec3 p = c.project(0, {1.3 * std::cos(a), 1.3 * std::sin(a), 0.2});
    EXPECT_NEAR(p[0], std::cos(a), 1e-12) << k;
    EXPECT_NEAR(p[1], std::sin(a), 1e-12) << k;
    EXPECT_NEAR(std::abs(dot(c.direction(0, p), Vec3{-std::sin(a), std::cos(a), 0})), 1.0, 1e-12) << k;
  }
  for (double deg : {5.0, 15.0, 100.0, 350.0}) {
    const double a = deg * M_PI / 180;
    const Vec3 p = c.project(0, {1.2 * std::cos(a), 1.2 * std::sin(a), 0});
    const double at = std::atan2(p[1], p[0]);
    EXPECT_LT(norm(p), 1.0 - 1e-3) << deg;  // on the chord
    EXPECT_NEAR(std::abs(dot(c.direction(0, p), Vec3{-std::sin(at), std::cos(at), 0})), 1.0, 2e-3) << deg;
  }
}

TEST(SmoothModelConstraints, ACornerOfTheCurveKeepsItsChordsDirections) {
  // An open edge (0,0) -> (1,0) -> (1,1): the right angle is the curve's
  // own, so each segment's direction is its chord's.
  Mesh g;
  g.add_node(0, 0, 0, 1);
  g.add_node(1, 0, 0, 0);
  g.add_node(1, 1, 0, 2);
  g.corners = {0, 2};
  const Index e1[2] = {0, 1}, e2[2] = {1, 2};
  g.block(ElementType::Edge).add(e1, 1);
  g.block(ElementType::Edge).add(e2, 1);
  const DesignModel design = DesignModel::from_mesh(std::move(g), "corner.mesh");
  const MeshModel model(design);
  const ModelConstraints c(model, {{1, 1}}, false);
  for (double x : {0.2, 0.5, 0.95}) {
    const Vec3 p = c.project(0, {x, -0.3, 0});
    EXPECT_NEAR(std::abs(c.direction(0, p)[0]), 1.0, 1e-12) << x;
  }
  for (double y : {0.05, 0.5, 0.8}) {
    const Vec3 q = c.project(0, {1.2, y, 0});
    EXPECT_NEAR(std::abs(c.direction(0, q)[1]), 1.0, 1e-12) << y;
  }
}

TEST(SmoothModelConstraints, UnknownEntityIsBadInput) {
  const DesignModel design = square_model();
  const MeshModel model(design);
  EXPECT_THROW(ModelConstraints(model, {{2, 99}}, false), pam::Error);
}

}  // namespace
}  // namespace pam::smooth
