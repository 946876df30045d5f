#include "packing/local_feature_size.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/generated_meshes_test_support.h"
#include "model/design_model.h"

namespace pam::packing {
namespace {

std::string data_path(const std::string& name) { return std::string(PAM_TEST_DATA) + "/model/" + name; }

// An 8 x 2 rectangle: a 2D model, its features the four sides and corners.
TEST(LocalFeatureSize, OnARectangleItIsTheBallThatMeetsTwoFeaturesThatDoNotTouch) {
  const DesignModel design = DesignModel::from_mesh(test::triangle_grid(8, 2), "rectangle");
  const MeshModel model(design);
  const LocalFeatureSize lfs(model);
  EXPECT_EQ(lfs.features().size(), 8u);
  for (const FeatureSample& s : lfs.samples()) EXPECT_NE(lfs.features()[static_cast<std::size_t>(s.feature)].dim, 2);
  // On a long side: the side itself and the opposite one, 2 away.
  EXPECT_DOUBLE_EQ(lfs.at({4, 0, 0}), 2.0);
  // A corner: its own sides touch; the far corner of its short side is 2 away.
  EXPECT_DOUBLE_EQ(lfs.at({0, 0, 0}), 2.0);
  // The middle of a short side: both long sides, 1 away, do not touch each other.
  EXPECT_DOUBLE_EQ(lfs.at({0, 1, 0}), 1.0);
  // Inside, in the middle: the long sides again.
  EXPECT_DOUBLE_EQ(lfs.at({4, 1, 0}), 1.0);
}

TEST(LocalFeatureSize, OnASlabItIsTheThicknessOrHalfOfIt) {
  // tests/data/model/plate.msh: a 4 x 3 x 1 box at geometry size 0.3.
  const DesignModel design = DesignModel::load(data_path("plate.msh"));
  const MeshModel model(design);
  const LocalFeatureSize lfs(model);
  EXPECT_EQ(lfs.features().size(), 6u + 12u + 8u);
  // On the big bottom face: it and the top face, 1 away (up to the nearest
  // sample of the top face, half a geometry edge aside at most).
  EXPECT_GE(lfs.at({2, 1.5, 0}), 1.0 - 1e-12);
  EXPECT_LE(lfs.at({2, 1.5, 0}), std::hypot(1.0, 0.15));
  // On a side face, half-way up: the two big faces, half the thickness away.
  EXPECT_GE(lfs.at({0, 1.5, 0.5}), 0.5 - 1e-12);
  EXPECT_LE(lfs.at({0, 1.5, 0.5}), std::hypot(0.5, 0.15));

  // At a mesh node on a boundary triangle it is measured; inside, +infinity
  // (the caller's Lipschitz limit fills it).
  Mesh m;
  m.dimension = 3;
  m.add_node(2, 1.5, 0);
  m.add_node(2, 1.5, 0.5);
  m.add_node(2.5, 1.5, 0);
  m.add_node(2, 2, 0);
  const Index tri[3] = {0, 2, 3};
  const Index tet[4] = {0, 2, 3, 1};
  m.block(ElementType::Triangle).add(tri, 5);
  m.block(ElementType::Tetrahedron).add(tet, 1);
  const std::vector<double> at = local_feature_size_at_boundary(m, lfs);
  EXPECT_NEAR(at[0], 1.0, 0.02);
  EXPECT_TRUE(std::isinf(at[1]));
}

}  // namespace
}  // namespace pam::packing

namespace pam::packing {
namespace {

TEST(LocalFeatureSize, TheSearchStopsAtItsReach) {
  const DesignModel design = DesignModel::from_mesh(test::triangle_grid(8, 2), "rectangle");
  const MeshModel model(design);
  const LocalFeatureSize lfs(model);
  EXPECT_DOUBLE_EQ(lfs.at({4, 0, 0}, 2.5), 2.0);
  EXPECT_TRUE(std::isinf(lfs.at({4, 0, 0}, 1.5)));
}

}  // namespace
}  // namespace pam::packing
