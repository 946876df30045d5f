#include "model/design_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "model/box_geometry.h"

namespace pam {
namespace {

// A 4 x 2 x 1 box, its top (+z) face cut in two at x = 1 (faces 6 and 7).
int split_top(int axis, int side, double u, double v) {
  if (axis == 2 && side == 1) return u < 0.25 ? 6 : 7;
  return 1 + 2 * axis + side;
}

TEST(DesignModel, BoxHasEightVerticesTwelveEdgesSixFacesOneVolume) {
  std::vector<std::string> notes;
  DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 8), "box", &notes);
  EXPECT_EQ(m.ids(0).size(), 8u);
  EXPECT_EQ(m.ids(1).size(), 12u);
  EXPECT_EQ(m.ids(2).size(), 6u);
  ASSERT_EQ(m.ids(3).size(), 1u);
  EXPECT_EQ(m.top_dimension(), 3);
  // Every edge has two distinct end vertices and bounds two faces; every
  // face is bounded by four edges; every vertex bounds three edges.
  for (int e : m.ids(1)) {
    auto v = m.edge_vertices(e);
    EXPECT_NE(v[0], v[1]);
    EXPECT_FALSE(m.edge_is_closed(e));
    EXPECT_EQ(m.cobounding({1, e}).size(), 2u);
  }
  for (int f : m.ids(2)) EXPECT_EQ(m.boundary({2, f}).size(), 4u);
  for (int v : m.ids(0)) EXPECT_EQ(m.cobounding({0, v}).size(), 3u);
  EXPECT_EQ(m.boundary({3, m.ids(3)[0]}).size(), 6u);
  // The volume was derived from the closed shell, and says so.
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.back().find("closed shell"), std::string::npos);
}

TEST(DesignModel, SizesOfABox) {
  DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 8), "box");
  EXPECT_NEAR(m.volume(m.ids(3)[0]), 8.0, 1e-12);
  EXPECT_NEAR(m.face_area(5), 8.0, 1e-12);  // -z: 4 x 2
  EXPECT_NEAR(m.face_perimeter(5), 12.0, 1e-12);
  EXPECT_NEAR(m.face_width(5), 2.0, 1e-12);
  EXPECT_NEAR(m.face_width(1), 1.0, 1e-12);  // -x: 2 x 1
  EXPECT_NEAR(m.hydraulic_diameter(5), 4 * 8.0 / 12.0, 1e-12);
  double lengths = 0;
  for (int e : m.ids(1)) lengths += m.edge_length(e);
  EXPECT_NEAR(lengths, 4 * (4 + 2 + 1), 1e-12);
  EXPECT_NEAR(m.diagonal(), std::sqrt(21.0), 1e-12);
  EXPECT_NEAR(m.feature_size({3, m.ids(3)[0]}), 6 * 8.0 / 28.0, 1e-12);
  Vec3 c = m.centroid({3, m.ids(3)[0]});
  EXPECT_NEAR(c[0], 2.0, 1e-12);
  EXPECT_NEAR(c[1], 1.0, 1e-12);
  EXPECT_NEAR(c[2], 0.5, 1e-12);
}

TEST(DesignModel, VolumeIsPositiveWhateverTheFaceOrientation) {
  Mesh g = test::box_geometry({1, 1, 1}, 3);
  // Flip the triangles of two faces: the model must orient them itself.
  ElementBlock& tris = g.block(ElementType::Triangle);
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (tris.refs[t] == 2 || tris.refs[t] == 5) std::swap(tris.element(t)[1], tris.element(t)[2]);
  DesignModel m = DesignModel::from_mesh(std::move(g), "box");
  EXPECT_NEAR(m.volume(m.ids(3)[0]), 1.0, 1e-12);
}

TEST(DesignModel, ProjectionLandsOnTheEntity) {
  DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "box");
  Projection p = m.project({2, 6}, {1.3, 0.7, 5.0});  // above the top face
  EXPECT_NEAR(p.point[0], 1.3, 1e-12);
  EXPECT_NEAR(p.point[1], 0.7, 1e-12);
  EXPECT_NEAR(p.point[2], 1.0, 1e-12);
  EXPECT_NEAR(p.distance, 4.0, 1e-12);
  EXPECT_EQ(p.on, (EntityKey{2, 6}));
  // A union picks the nearest member.
  Projection q = m.project(std::vector<EntityKey>{{2, 5}, {2, 6}}, {1.0, 1.0, 0.2});
  EXPECT_EQ(q.on, (EntityKey{2, 5}));
  EXPECT_NEAR(q.point[2], 0.0, 1e-12);
  // Every edge: a point off the edge projects to a point on its polyline.
  for (int e : m.ids(1)) {
    Vec3 mid = m.point_at(e, 0.5);
    Projection r = m.project({1, e}, {mid[0] + 0.01, mid[1] - 0.01, mid[2] + 0.01});
    EXPECT_LT(r.distance, 0.02);
    // The offset has a component of 0.01 along the edge itself.
    EXPECT_NEAR(m.parameter_of(e, r.point), 0.5, 0.01 / m.edge_length(e) + 1e-12);
    EXPECT_GT(std::abs(m.parameter_of(e, r.point) - 0.5), 0.0099 / m.edge_length(e));
  }
  EXPECT_THROW(m.project({2, 99}, {0, 0, 0}), Error);
}

TEST(DesignModel, ArcLengthRunsFromStartToEndVertex) {
  DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "box");
  for (int e : m.ids(1)) {
    auto v = m.edge_vertices(e);
    Vec3 a = m.vertex_point(v[0]), b = m.vertex_point(v[1]);
    Vec3 p0 = m.point_at(e, 0.0), p1 = m.point_at(e, 1.0), pq = m.point_at(e, 0.25);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(p0[k], a[k], 1e-12);
      EXPECT_NEAR(p1[k], b[k], 1e-12);
      EXPECT_NEAR(pq[k], a[k] + 0.25 * (b[k] - a[k]), 1e-12);
    }
    EXPECT_NEAR(m.parameter_of(e, pq), 0.25, 1e-12);
  }
}

TEST(DesignModel, SplitFaceGivesTheHierarchyOfSharedPieces) {
  DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 8, split_top), "box");
  EXPECT_EQ(m.ids(2).size(), 7u);
  EXPECT_EQ(m.ids(0).size(), 10u);  // two more where the cut meets the top edges
  EXPECT_EQ(m.ids(1).size(), 15u);  // the cut, and two top edges each in two
  EXPECT_TRUE(m.adjacent({2, 6}, {2, 7}));
  EXPECT_FALSE(m.adjacent({2, 5}, {2, 6}));
  EXPECT_NEAR(m.face_width(6), 1.0, 1e-12);  // 1 x 2 strip at x in [0,1]
  EXPECT_NEAR(m.face_area(6) + m.face_area(7), 8.0, 1e-12);
}

TEST(DesignModel, RejectsABranchingEdge) {
  Mesh g = test::box_geometry({1, 1, 1}, 2);
  ElementBlock& edges = g.block(ElementType::Edge);
  // Give three edges meeting at a corner one ref: the chain branches.
  const Index corner = g.corners[0];
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (edges.element(e)[0] == corner || edges.element(e)[1] == corner) edges.refs[e] = 99;
  try {
    DesignModel::from_mesh(std::move(g), "branch.mesh");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("branches"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("branch.mesh"), std::string::npos);
  }
}

TEST(DesignModel, DerivesCornersWhenTheFileHasNone) {
  Mesh g = test::box_geometry({1, 1, 1}, 2);
  g.corners.clear();
  std::fill(g.node_refs.begin(), g.node_refs.end(), 0);
  DesignModel m = DesignModel::from_mesh(std::move(g), "box");
  EXPECT_EQ(m.ids(0).size(), 8u);
  for (int e : m.ids(1)) EXPECT_NE(m.edge_vertices(e)[0], m.edge_vertices(e)[1]);
}

}  // namespace
}  // namespace pam
