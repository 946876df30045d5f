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

TEST(SmoothModelConstraints, UnknownEntityIsBadInput) {
  const DesignModel design = square_model();
  const MeshModel model(design);
  EXPECT_THROW(ModelConstraints(model, {{2, 99}}, false), pam::Error);
}

}  // namespace
}  // namespace pam::smooth
