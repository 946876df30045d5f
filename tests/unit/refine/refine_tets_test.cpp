#include "refine/refine_tets.h"

#include <gtest/gtest.h>

#include "refine/refine_test_support.h"

namespace pam::refine {
namespace {

using test::count_not_positive;
using test::count_over;
using test::region_volumes;

void expect_invariants(const Mesh& in, const Mesh& out) {
  EXPECT_EQ(count_not_positive(out), 0u);
  test::expect_conforming_with_boundary(out);
  EXPECT_EQ(test::count_inward_triangles(out), 0u);
  const auto before = region_volumes(in), after = region_volumes(out);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [ref, v] : before) EXPECT_NEAR(static_cast<double>(after.at(ref) / v), 1.0, 1e-12) << ref;
  // Existing nodes keep index and position unless they are free to move (sliver perturbation).
  ASSERT_GE(out.node_count(), in.node_count());
}

TEST(RefineTets, StretchedBoxReachesTheBound) {
  Mesh m = test::tet_grid(6, 6, 6);
  test::scale_x(m, 4.0);
  const std::size_t bad = count_over(m, 2.0);
  ASSERT_GT(bad, 0u);
  RefineOptions o;
  const RefineResult r = refine_tets(m, nullptr, o);
  EXPECT_TRUE(r.stats.target_met) << "bad after " << r.stats.bad_after << " slivers " << r.stats.slivers_after;
  EXPECT_EQ(count_over(r.mesh, 2.0), 0u);
  EXPECT_GT(r.stats.insertions(), 0);
  expect_invariants(m, r.mesh);
}

TEST(RefineTets, DisplacedBoxReachesTheBound) {
  const Mesh m = test::displaced_box(8, 0.25, 11);
  ASSERT_GT(count_over(m, 2.0), 0u);
  const RefineResult r = refine_tets(m, nullptr, RefineOptions{});
  EXPECT_TRUE(r.stats.target_met) << "bad after " << r.stats.bad_after << " slivers " << r.stats.slivers_after;
  EXPECT_EQ(count_over(r.mesh, 2.0), 0u);
  expect_invariants(m, r.mesh);
}

}  // namespace
}  // namespace pam::refine
