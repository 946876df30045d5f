#include "vt/vt_rebase.h"

#include <gtest/gtest.h>

#include "model/box_geometry.h"
#include "vt/feature_check.h"

namespace pam {
namespace {

// Box with a strip of width w at the top (face 8 between faces 6 and 7),
// with the face refs of the top permuted when `renumber` (6 <-> 7).
Mesh strip_box(double width, bool renumber) {
  const int n = 40;
  double lo = 0.5, hi = 0.5 + width / 4.0;
  return test::box_geometry({4, 2, 1}, n, [=](int axis, int side, double u, double) {
    if (axis == 2 && side == 1) {
      int left = renumber ? 7 : 6, right = renumber ? 6 : 7;
      return u < lo ? left : u < hi ? 8 : right;
    }
    return 1 + 2 * axis + side;
  });
}

VirtualTopology strip_suppressed() {
  VirtualTopology vt;
  vt.mesh_size = 0.5;
  vt.entities.push_back({2, 100, {6, 8, 7}, {}, ""});
  vt.suppressed.push_back({2, 8, "strip", 0.2});
  return vt;
}

TEST(VtRebase, RenumberedFacesAreRenamedAndTheFeatureIsMeasuredAnew) {
  DesignModel old_model = DesignModel::from_mesh(strip_box(0.2, false), "old");
  DesignModel new_model = DesignModel::from_mesh(strip_box(0.3, true), "new");
  MeshModel old_mm(old_model, strip_suppressed(), "old.vt.json");
  EntityCorrespondence c = match_entities(old_model, new_model);
  ASSERT_TRUE(c.complete);
  EXPECT_EQ(c.old_to_new[2].at(6), 7);
  EXPECT_EQ(c.old_to_new[2].at(7), 6);
  VirtualTopology vt = rebase_virtual_topology(old_mm, c);
  ASSERT_FALSE(vt.entities.empty());
  EXPECT_EQ(vt.entities[0].of, (std::vector<int>{7, 8, 6}));
  MeshModel new_mm(new_model, vt, "new.vt.json");
  for (int dim = 0; dim <= 3; ++dim) EXPECT_EQ(new_mm.ids(dim), old_mm.ids(dim));

  auto checks = check_suppressed_features(old_mm.virtual_topology(), old_model, new_model, c, 0.5);
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_NEAR(checks[0].old_size, 0.2, 1e-12);
  EXPECT_NEAR(checks[0].new_size, 0.3, 1e-12);
  EXPECT_TRUE(checks[0].passed);
  checks = check_suppressed_features(old_mm.virtual_topology(), old_model, new_model, c, 0.25);
  EXPECT_FALSE(checks[0].passed);
}

}  // namespace
}  // namespace pam
