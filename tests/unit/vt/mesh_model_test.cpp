#include "vt/mesh_model.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "model/box_geometry.h"

namespace pam {
namespace {

int split_top(int axis, int side, double u, double v) {
  if (axis == 2 && side == 1) return u < 0.25 ? 6 : 7;
  return 1 + 2 * axis + side;
}

// The design edge between two faces.
int shared_edge(const DesignModel& m, int f, int g) {
  for (int e : m.boundary({2, f})) {
    const auto& other = m.boundary({2, g});
    if (std::find(other.begin(), other.end(), e) != other.end()) return e;
  }
  return 0;
}

class MeshModelOnSplitTop : public ::testing::Test {
 protected:
  DesignModel design = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 8, split_top), "split-top");
  int cut = shared_edge(design, 6, 7);
  int front_a = shared_edge(design, 3, 6), front_b = shared_edge(design, 3, 7);
  int back_a = shared_edge(design, 4, 6), back_b = shared_edge(design, 4, 7);

  VirtualTopology merged_top() const {
    VirtualTopology vt;
    vt.entities.push_back({2, 100, {6, 7}, {}, ""});
    vt.entities.push_back({1, 200, {front_a, front_b}, {}, ""});
    vt.entities.push_back({1, 201, {back_b, back_a}, {}, ""});
    return vt;
  }
};

TEST_F(MeshModelOnSplitTop, WithoutVirtualTopologyItIsTheDesignModel) {
  MeshModel mm(design);
  for (int dim = 0; dim <= 3; ++dim) EXPECT_EQ(mm.ids(dim), design.ids(dim));
  EXPECT_EQ(mm.boundary({2, 6}), design.boundary({2, 6}));
}

TEST_F(MeshModelOnSplitTop, CompositeFaceAbsorbsTheCutAndItsEnds) {
  MeshModel mm(design, merged_top(), "top.vt.json");
  EXPECT_EQ(mm.ids(2), (std::vector<int>{1, 2, 3, 4, 5, 100}));
  EXPECT_EQ(mm.ids(1).size(), 12u);  // the box's twelve edges again
  EXPECT_EQ(mm.ids(0).size(), 8u);
  EXPECT_EQ(mm.absorbed_into({1, cut}), (EntityKey{2, 100}));
  EXPECT_EQ(mm.absorbed_into({2, 7}), (EntityKey{2, 100}));
  auto ends = design.edge_vertices(cut);
  EXPECT_EQ(mm.absorbed_into({0, ends[0]}).dim, 1);
  EXPECT_EQ(mm.boundary({2, 100}).size(), 4u);
  EXPECT_NEAR(mm.face_area(100), 8.0, 1e-12);
  EXPECT_NEAR(mm.edge_length(200), 4.0, 1e-12);
  // Projection onto the composite reaches both members.
  EXPECT_EQ(mm.project({2, 100}, {0.5, 1, 3}).on, (EntityKey{2, 6}));
  EXPECT_EQ(mm.project({2, 100}, {3.5, 1, 3}).on, (EntityKey{2, 7}));
}

TEST_F(MeshModelOnSplitTop, CompositeEdgeArcLengthRunsOverItsPiecesInOrder) {
  MeshModel mm(design, merged_top(), "top.vt.json");
  for (int edge : {200, 201}) {
    auto ends = mm.edge_vertices(edge);
    EXPECT_NE(ends[0], ends[1]);
    Vec3 a = mm.point_at(edge, 0.0), b = mm.point_at(edge, 1.0);
    EXPECT_NEAR(std::abs(b[0] - a[0]), 4.0, 1e-12);  // end to end along x
    // Arc length is uniform across the joint at x = 1 (t = 1/4 from the x=0 end).
    for (double t : {0.1, 0.2, 0.25, 0.3, 0.6, 0.9}) {
      Vec3 p = mm.point_at(edge, t);
      double along = std::abs(p[0] - a[0]);
      EXPECT_NEAR(along, 4.0 * t, 1e-12);
      EXPECT_NEAR(mm.parameter_of(edge, p), t, 1e-12);
    }
  }
}

TEST_F(MeshModelOnSplitTop, CompositeMayKeepTheIdOfAMember) {
  VirtualTopology vt;
  vt.entities.push_back({2, 6, {6, 7}, {}, ""});
  MeshModel mm(design, vt, "keep.vt.json");
  EXPECT_EQ(mm.members({2, 6}), (std::vector<int>{6, 7}));
  EXPECT_FALSE(mm.has({2, 7}));
  EXPECT_NEAR(mm.measure({2, 6}), 8.0, 1e-12);
}

TEST_F(MeshModelOnSplitTop, SplitEntitiesHaveNoGeometry) {
  VirtualTopology vt;
  vt.entities.push_back({2, 300, {}, 1, "cut"});
  MeshModel mm(design, vt, "split.vt.json");
  EXPECT_TRUE(mm.has({2, 300}));
  EXPECT_FALSE(mm.has_geometry({2, 300}));
  EXPECT_TRUE(mm.has_geometry({2, 6}));
  EXPECT_THROW(mm.project({2, 300}, {0, 0, 0}), Error);
  EXPECT_EQ(mm.cobounding({2, 300}), (std::vector<int>{1}));
}

TEST_F(MeshModelOnSplitTop, RejectsCompositesOfFacesThatDoNotTouch) {
  VirtualTopology vt;
  vt.entities.push_back({2, 100, {5, 6}, {}, ""});  // bottom and top
  try {
    MeshModel mm(design, vt, "apart.vt.json");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("apart.vt.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not adjacent"), std::string::npos) << e.what();
  }
}

TEST_F(MeshModelOnSplitTop, RejectsAVirtualIdThatClashesWithADesignEntity) {
  VirtualTopology vt;
  vt.entities.push_back({2, 2, {6, 7}, {}, ""});  // face 2 (+x) stays a face of its own
  EXPECT_THROW(MeshModel(design, vt, "clash.vt.json"), Error);
  // An absorbed design entity may share its id with a virtual one.
  vt = merged_top();
  vt.entities[1].id = cut;  // the cut is absorbed into face 100
  MeshModel ok(design, vt, "ok.vt.json");
  EXPECT_TRUE(ok.has({1, cut}));
  EXPECT_EQ(ok.members({1, cut}), (std::vector<int>{front_a, front_b}));
}

}  // namespace
}  // namespace pam
