#include "size/size_gradation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "core/error.h"
#include "mesh/generated_meshes_test_support.h"
#include "mesh/topology.h"

namespace pam::sizing {
namespace {

// A map with one small size at the origin corner and large ones elsewhere:
// a jump no element can follow.
std::vector<double> spike_at_origin(const Mesh& m) {
  std::vector<double> h(m.node_count(), 2.0);
  for (std::size_t n = 0; n < h.size(); ++n)
    if (m.coords[3 * n] == 0 && m.coords[3 * n + 1] == 0 && m.coords[3 * n + 2] == 0) h[n] = 0.1;
  return h;
}

double length(const Mesh& m, Index a, Index b) {
  const double *p = m.point(a), *q = m.point(b);
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

TEST(SizeGradation, EveryEdgeWithinTheLimitAndSizesOnlyShrink) {
  const Mesh m = test::tet_grid(5, 4, 3);
  const std::vector<double> given = spike_at_origin(m);
  std::vector<double> h = given;
  const std::int64_t lowered = limit_size_gradation(m, 1.3, h);
  EXPECT_GT(lowered, 0);
  std::int64_t changed = 0;
  for (std::size_t n = 0; n < h.size(); ++n) {
    EXPECT_LE(h[n], given[n]);
    changed += h[n] != given[n];
  }
  EXPECT_EQ(changed, lowered);
  const Edges e = unique_edges(top_elements(m), static_cast<Index>(m.node_count()));
  for (Index k = 0; k < e.size(); ++k) {
    const Index a = e.ev2v[2 * static_cast<std::size_t>(k)], b = e.ev2v[2 * static_cast<std::size_t>(k) + 1];
    EXPECT_LE(std::abs(h[static_cast<std::size_t>(a)] - h[static_cast<std::size_t>(b)]), 0.3 * length(m, a, b) * (1 + 1e-12))
        << "edge " << a << "-" << b;
  }
  // The smallest size stays, and the sizes next to it are the limit exactly.
  EXPECT_EQ(*std::min_element(h.begin(), h.end()), 0.1);
  const Index origin = static_cast<Index>(std::min_element(given.begin(), given.end()) - given.begin());
  const Csr around = nodes2nodes(e, static_cast<Index>(m.node_count()));
  ASSERT_GT(around.row(origin).size(), 0u);
  for (const Index b : around.row(origin)) EXPECT_DOUBLE_EQ(h[static_cast<std::size_t>(b)], 0.1 + 0.3 * length(m, origin, b));
}

TEST(SizeGradation, AMapWithinTheLimitIsLeftAsItIs) {
  const Mesh m = test::triangle_grid(6, 6);
  std::vector<double> h(m.node_count());
  for (std::size_t n = 0; n < h.size(); ++n) h[n] = 0.5 + 0.1 * m.coords[3 * n];
  const std::vector<double> given = h;
  EXPECT_EQ(limit_size_gradation(m, 1.3, h), 0);
  EXPECT_EQ(h, given);
}

TEST(SizeGradation, TheResultDoesNotDependOnTheNodeOrder) {
  const Mesh m = test::tet_grid(4, 3, 3);
  const Mesh s = test::shuffled(m, 11);
  std::vector<double> hm = spike_at_origin(m), hs = spike_at_origin(s);
  limit_size_gradation(m, 1.2, hm);
  limit_size_gradation(s, 1.2, hs);
  std::map<std::array<double, 3>, double> by_point;
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n)
    by_point[{m.point(n)[0], m.point(n)[1], m.point(n)[2]}] = hm[static_cast<std::size_t>(n)];
  for (Index n = 0; n < static_cast<Index>(s.node_count()); ++n)
    EXPECT_EQ((by_point[{s.point(n)[0], s.point(n)[1], s.point(n)[2]}]), hs[static_cast<std::size_t>(n)]);
}

TEST(SizeGradation, AGradationOfOneOrLessIsBadInput) {
  const Mesh m = test::tet_grid(1, 1, 1);
  std::vector<double> h(m.node_count(), 1.0);
  EXPECT_THROW(limit_size_gradation(m, 1.0, h), Error);
  EXPECT_THROW(limit_size_gradation(m, std::nan(""), h), Error);
}

}  // namespace
}  // namespace pam::sizing
