#include "vt/vtcopy_run.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/file_bytes.h"
#include "model/box_geometry.h"
#include "vt/virtual_topology.h"

namespace pam {
namespace {

// A 4 x 2 x 1 box whose top carries a strip `width` wide (face 8) between
// faces 6 and 7; with `renumber`, 6 and 7 swap ids.
Mesh strip_box(double width, bool renumber = false) {
  const double lo = 0.5, hi = 0.5 + width / 4.0;
  return test::box_geometry({4, 2, 1}, 40, [=](int axis, int side, double u, double) {
    if (axis == 2 && side == 1) {
      const int left = renumber ? 7 : 6, right = renumber ? 6 : 7;
      return u < lo ? left : u < hi ? 8 : right;
    }
    return 1 + 2 * axis + side;
  });
}

// The strip merged into the top and suppressed as 0.2 wide; mesh size 0.5
// unless `with_mesh_size` is false.
std::string strip_vt_file(const std::string& name, bool with_mesh_size = true) {
  VirtualTopology vt;
  if (with_mesh_size) vt.mesh_size = 0.5;
  vt.entities.push_back({2, 100, {6, 8, 7}, {}, ""});
  vt.suppressed.push_back({2, 8, "strip", 0.2});
  const std::string path = ::testing::TempDir() + "/vtcopy_run_test_" + name + ".vt.json";
  write_file_atomically(path, virtual_topology_json(vt));
  return path;
}

VtCopyInputs inputs(const std::string& vt_path, double mesh_size = 0) {
  return {.old_model = "old.msh", .new_model = "new.msh", .old_vt = vt_path, .output = "new.vt.json",
          .mesh_size = mesh_size};
}

TEST(VtCopyRun, StillNarrowStripIsCopiedWithTheFileMeshSize) {
  const DesignModel old_model = DesignModel::from_mesh(strip_box(0.2), "old");
  const DesignModel new_model = DesignModel::from_mesh(strip_box(0.3, true), "new");
  const std::string vt = strip_vt_file("copied");
  const VtCopyResult r = copy_mesh_model(old_model, new_model, inputs(vt));
  EXPECT_EQ(r.outcome, VtCopyOutcome::Copied);
  EXPECT_STREQ(vtcopy_status(r.outcome), "done");
  EXPECT_EQ(r.map.old_model, "old.msh");
  EXPECT_EQ(r.map.new_model, "new.msh");
  EXPECT_EQ(r.map.old_vt, vt);
  EXPECT_DOUBLE_EQ(r.map.mesh_size, 0.5);
  EXPECT_TRUE(r.map.correspondence.complete);
  ASSERT_TRUE(r.map.mesh_model);
  ASSERT_FALSE(r.map.mesh_model->entities.empty());
  EXPECT_EQ(r.map.mesh_model->entities[0].of, (std::vector<int>{7, 8, 6}));
  ASSERT_EQ(r.map.feature_checks.size(), 1u);
  EXPECT_TRUE(r.map.feature_checks[0].passed);
  EXPECT_NEAR(r.map.feature_checks[0].new_size, 0.3, 1e-12);
  EXPECT_TRUE(entity_map_passed(r.map));
}

TEST(VtCopyRun, AGivenMeshSizeOverridesTheFilesAndTheGrownStripFails) {
  const DesignModel old_model = DesignModel::from_mesh(strip_box(0.2), "old");
  const DesignModel new_model = DesignModel::from_mesh(strip_box(0.3), "new");
  const VtCopyResult r = copy_mesh_model(old_model, new_model, inputs(strip_vt_file("grew"), 0.25));
  EXPECT_EQ(r.outcome, VtCopyOutcome::SuppressedFeatureGrew);
  EXPECT_STREQ(vtcopy_status(r.outcome), "suppressed feature grew");
  EXPECT_DOUBLE_EQ(r.map.mesh_size, 0.25);
  // The copy is still made, for the user to look at.
  EXPECT_TRUE(r.map.mesh_model);
  ASSERT_EQ(r.map.feature_checks.size(), 1u);
  EXPECT_FALSE(r.map.feature_checks[0].passed);
  EXPECT_DOUBLE_EQ(r.map.feature_checks[0].mesh_size, 0.25);
}

TEST(VtCopyRun, SuppressedFeaturesWithoutAMeshSizeAreBadInput) {
  const DesignModel old_model = DesignModel::from_mesh(strip_box(0.2), "old");
  const DesignModel new_model = DesignModel::from_mesh(strip_box(0.3), "new");
  try {
    (void)copy_mesh_model(old_model, new_model, inputs(strip_vt_file("no_size", false)));
    ADD_FAILURE() << "copied without a mesh size";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("gives no \"mesh_size\""), std::string::npos) << e.what();
  }
  // Given on the command line, it is enough.
  EXPECT_EQ(copy_mesh_model(old_model, new_model, inputs(strip_vt_file("no_size", false), 0.5)).outcome,
            VtCopyOutcome::Copied);
}

TEST(VtCopyRun, ChangedConnectivityCopiesNothingAndNamesTheNewEntities) {
  const DesignModel old_model = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 8), "old");
  const DesignModel new_model = DesignModel::from_mesh(strip_box(0.3), "new");
  const VtCopyResult r = copy_mesh_model(old_model, new_model, inputs(""));
  EXPECT_EQ(r.outcome, VtCopyOutcome::ConnectivityChanged);
  EXPECT_STREQ(vtcopy_status(r.outcome), "connectivity changed");
  EXPECT_FALSE(r.map.correspondence.complete);
  EXPECT_FALSE(r.map.mesh_model);
  EXPECT_TRUE(r.map.feature_checks.empty());
  EXPECT_FALSE(r.map.correspondence.new_entities.empty());
  EXPECT_FALSE(entity_map_passed(r.map));
}

TEST(VtCopyRun, WithoutAVtTheDesignModelIsTheMeshModel) {
  const DesignModel old_model = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "old");
  const DesignModel new_model = DesignModel::from_mesh(test::box_geometry({5, 2, 1}, 4), "new");
  const VtCopyResult r = copy_mesh_model(old_model, new_model, inputs(""));
  EXPECT_EQ(r.outcome, VtCopyOutcome::Copied);
  EXPECT_EQ(r.map.old_vt, "");
  EXPECT_DOUBLE_EQ(r.map.mesh_size, 0);
  EXPECT_TRUE(r.map.correspondence.by_ids);
  ASSERT_TRUE(r.map.mesh_model);
  EXPECT_TRUE(r.map.mesh_model->entities.empty());
}

TEST(VtCopyRun, AVtThatIsNoMeshModelOfTheOldDesignIsBadInput) {
  const DesignModel old_model = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "old");
  const DesignModel new_model = DesignModel::from_mesh(test::box_geometry({5, 2, 1}, 4), "new");
  const std::string path = ::testing::TempDir() + "/vtcopy_run_test_bad.vt.json";
  write_file_atomically(path, R"({"schema": "pam.vt/1", "entities": [{"dim": 2, "id": 100, "of": [1, 42]}]})");
  try {
    copy_mesh_model(old_model, new_model, inputs(path));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
}

TEST(VtCopyRun, EntityNamesStopAfterTheGivenCount) {
  std::vector<EntityKey> keys;
  for (int i = 1; i <= 14; ++i) keys.push_back({i % 2 ? 0 : 1, i});
  EXPECT_EQ(entity_names({}), "");
  EXPECT_EQ(entity_names({{0, 8}, {2, 7}}), "vertex 8, face 7");
  const std::string twelve = entity_names(keys);
  EXPECT_EQ(twelve.substr(0, 24), "vertex 1, edge 2, vertex");
  EXPECT_NE(twelve.find("edge 12 and 2 more"), std::string::npos) << twelve;
  EXPECT_EQ(entity_names(keys, 1), "vertex 1 and 13 more");
}

}  // namespace
}  // namespace pam
