#include "smooth/node_patch.h"

#include <gtest/gtest.h>

#include <cmath>

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::grid_node;

TEST(SmoothNodePatch, SurfaceBasisIsOrthonormalAndTangent) {
  const Mesh m = testing::sphere_mesh(3);
  const testing::SphereConstraints sphere;
  const SmoothingDomain d(m, sphere);
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
    const MoveBasis b = move_basis(m, d, sphere, n);
    ASSERT_EQ(b.size, 2);
    const Vec3 normal = normalized(to_vec3(m.point(n)));
    EXPECT_NEAR(norm(b.axes[0]), 1, 1e-12);
    EXPECT_NEAR(norm(b.axes[1]), 1, 1e-12);
    EXPECT_NEAR(dot(b.axes[0], b.axes[1]), 0, 1e-12);
    EXPECT_NEAR(dot(b.axes[0], normal), 0, 1e-12);
    EXPECT_NEAR(dot(b.axes[1], normal), 0, 1e-12);
  }
}

TEST(SmoothNodePatch, BasisSizeFollowsMotion) {
  const Mesh cube = testing::cube_grid(2, ElementType::Hexahedron);
  const testing::BoxConstraints box(cube);
  const SmoothingDomain d(cube, box);
  EXPECT_EQ(move_basis(cube, d, box, grid_node(2, 0, 0, 0)).size, 0);  // corner
  EXPECT_EQ(move_basis(cube, d, box, grid_node(2, 1, 0, 0)).size, 1);  // edge
  EXPECT_EQ(move_basis(cube, d, box, grid_node(2, 1, 1, 0)).size, 2);  // face
  EXPECT_EQ(move_basis(cube, d, box, grid_node(2, 1, 1, 1)).size, 3);  // interior

  const Mesh square = testing::square_grid(2, ElementType::Quadrilateral);
  const testing::BoxConstraints walls(square);
  const SmoothingDomain planar(square, walls);
  EXPECT_EQ(move_basis(square, planar, walls, grid_node(2, 1, 1)).size, 2);
  EXPECT_EQ(move_basis(square, planar, walls, grid_node(2, 1, 0)).size, 1);
}

TEST(SmoothNodePatch, ConstrainedPositionProjectsAndKeepsFixedNodes) {
  const Mesh cube = testing::cube_grid(2, ElementType::Tetrahedron);
  const testing::BoxConstraints box(cube);
  const SmoothingDomain d(cube, box);
  const Vec3 away{0.3, 0.7, 0.2};
  const Vec3 on_face = constrained_position(cube, d, box, grid_node(2, 1, 1, 0), away);
  EXPECT_EQ(on_face, (Vec3{0.3, 0.7, 0.0}));
  const Vec3 corner = constrained_position(cube, d, box, grid_node(2, 2, 2, 2), away);
  EXPECT_EQ(corner, (Vec3{1, 1, 1}));
  EXPECT_EQ(constrained_position(cube, d, box, grid_node(2, 1, 1, 1), away), away);
}

TEST(SmoothNodePatch, PatchShapeCountsInvertedElements) {
  Mesh m = testing::square_grid(2, ElementType::Quadrilateral);
  const FreeExceptListed free({});
  const SmoothingDomain d(m, free);
  const Index centre = grid_node(2, 1, 1);
  PatchShape s = patch_shape(m, d, centre);
  EXPECT_EQ(s.invalid, 0u);
  EXPECT_NEAR(s.worst_mean_ratio, 1.0, 1e-12);
  EXPECT_TRUE(patch_is_valid(m, d, centre));
  EXPECT_NEAR(patch_length(m, d, centre), 0.5, 1e-12);
  m.point(centre)[0] = 1.2;  // past the right-hand column
  s = patch_shape(m, d, centre);
  EXPECT_GE(s.invalid, 2u);
  EXPECT_LT(s.worst_mean_ratio, 0.0);
  EXPECT_FALSE(patch_is_valid(m, d, centre));
}

}  // namespace
}  // namespace pam::smooth
