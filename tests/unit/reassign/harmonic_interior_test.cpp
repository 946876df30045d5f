#include "reassign/harmonic_interior.h"

#include <gtest/gtest.h>

namespace pam {
namespace {

TEST(ReassignHarmonicInterior, AChainInterpolatesLinearly) {
  // 0 - 1 - 2 - 3 - 4, ends known: the harmonic displacement is linear.
  std::vector<NodeRole> roles = {NodeRole::Known, NodeRole::Free, NodeRole::Free, NodeRole::Free, NodeRole::Known};
  const std::vector<Index> edges = {0, 1, 1, 2, 2, 3, 3, 4};
  std::vector<double> d(15, 0.0);
  d[0] = 1.0;             // node 0 moves +x by 1
  d[3 * 4 + 1] = -2.0;    // node 4 moves -y by 2
  EXPECT_EQ(harmonic_displacement(roles, edges, d), 0u);
  for (int n = 1; n < 4; ++n) {
    const double t = n / 4.0;
    EXPECT_NEAR(d[3 * n], 1.0 - t, 1e-14);
    EXPECT_NEAR(d[3 * n + 1], -2.0 * t, 1e-14);
    EXPECT_NEAR(d[3 * n + 2], 0.0, 1e-14);
  }
}

TEST(ReassignHarmonicInterior, NodesCutOffFromEveryKnownNodeStayPut) {
  // 0 - 1 known/free; 2 - 3 free only; 4 ignored, linked to 1 (does not count).
  std::vector<NodeRole> roles = {NodeRole::Known, NodeRole::Free, NodeRole::Free, NodeRole::Free, NodeRole::Ignored};
  const std::vector<Index> edges = {0, 1, 2, 3, 1, 4};
  std::vector<double> d(15, 7.0);
  d[0] = d[1] = d[2] = 0.5;
  EXPECT_EQ(harmonic_displacement(roles, edges, d), 2u);
  EXPECT_NEAR(d[3], 0.5, 1e-14);  // node 1 follows its only neighbour
  for (int k = 6; k < 12; ++k) EXPECT_EQ(d[static_cast<std::size_t>(k)], 0.0);
  EXPECT_EQ(d[12], 7.0);  // ignored nodes are not touched
}

}  // namespace
}  // namespace pam
