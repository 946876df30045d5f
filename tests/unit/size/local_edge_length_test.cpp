#include "size/local_edge_length.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::sizing {
namespace {

TEST(LocalEdgeLength, TheMeanOfTheEdgesAtEachNode) {
  // A 1 x 1 planar grid: two triangles (0,1,3), (0,3,2) in lattice order
  // (a, b, c), (a, c, d). Node 0 has sides 1, 1 and the diagonal sqrt 2.
  const Mesh m = test::triangle_grid(1, 1, {.h = 2.0});
  const std::vector<double> h = local_edge_lengths(m);
  ASSERT_EQ(h.size(), 4u);
  const double with_diagonal = (2 + 2 + 2 * std::sqrt(2.0)) / 3, without = 2.0;
  EXPECT_NEAR(h[0], with_diagonal, 1e-12);
  EXPECT_NEAR(h[1], without, 1e-12);
  EXPECT_NEAR(h[3], with_diagonal, 1e-12);
  EXPECT_NEAR(h[2], without, 1e-12);
}

TEST(LocalEdgeLength, TetsScaleWithTheGrid) {
  const std::vector<double> a = local_edge_lengths(test::tet_grid(2, 2, 2));
  const std::vector<double> b = local_edge_lengths(test::tet_grid(2, 2, 2, {.h = 3.0}));
  for (std::size_t n = 0; n < a.size(); ++n) EXPECT_NEAR(b[n], 3 * a[n], 1e-12);
}

TEST(LocalEdgeLength, AMeshOfEdgesAloneHasNoSize) {
  Mesh m;
  m.coords = {0, 0, 0, 1, 0, 0};
  m.node_refs = {0, 0};
  const Index e[2] = {0, 1};
  m.block(ElementType::Edge).add(e, 1);
  EXPECT_THROW(local_edge_lengths(m), Error);
}

}  // namespace
}  // namespace pam::sizing
