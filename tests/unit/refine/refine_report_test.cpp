#include "refine/refine_report.h"

#include <gtest/gtest.h>

#include "refine/refine_tets.h"
#include "simplex/simplex_test_support.h"

namespace pam::refine {
namespace {

// The report from the figures refine kept is the report from measuring both
// meshes again, on a case with slivers (perturbations move input nodes).
TEST(RefineReport, FromKeptFiguresMatchesRemeasuredReport) {
  Mesh m = test::displaced_box(6, 0.3, 3);
  test::scale_x(m, 2.0);
  RefineOptions o;
  o.radius_edge = 1.5;
  o.min_dihedral = 15;
  o.report_quality = true;
  RefineResult r = refine_tets(m, nullptr, o);
  ASSERT_TRUE(r.quality_before.known);
  ASSERT_GT(r.stats.perturbations, 0);
  ASSERT_GT(r.stats.insertions(), 0);
  const RefineReportInput in{"in.mesh", "out.mesh", "", 0, &m, &r, &o};
  const std::string kept = refine_report(in).dump(2);
  r.quality_before = TetBlockQuality{};
  r.quality_after = TetBlockQuality{};
  EXPECT_EQ(kept, refine_report(in).dump(2));
}

}  // namespace
}  // namespace pam::refine
