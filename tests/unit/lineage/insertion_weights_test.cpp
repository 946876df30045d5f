#include "lineage/insertion_weights.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/generated_meshes_test_support.h"
#include "refine/refine_tets.h"
#include "refine/refine_triangles.h"
#include "simplex/simplex_test_support.h"

namespace pam::lineage {
namespace {

using refine::RefineOptions;
using refine::RefineResult;
using refine::TriangleRefineResult;
using refine::refine_tets;
using refine::refine_triangles;

double linear(const double* p) { return 1 + p[0] + 2 * p[1] + 3 * p[2]; }

TEST(InsertionWeights, ClampedToTheSimplexAndSummingToOne) {
  Mesh m = test::tet_grid(1, 1, 1);
  Insertion l;
  l.node = static_cast<Index>(m.node_count());
  l.tet = 0;
  l.tet_barycentric = {1.2, -0.1, -0.1, 0.0};
  NodeWeights w = input_weights(l, m);
  ASSERT_EQ(w.count, 4);
  EXPECT_DOUBLE_EQ(w.weights[0], 1.0);
  EXPECT_EQ(w.weights[1], 0.0);
  EXPECT_EQ(w.nodes[0], m.block(ElementType::Tetrahedron).element(0)[0]);
  l.kind = InsertionKind::BoundaryEdge;
  l.edge = {3, 5};
  l.edge_parameter = 0.25;
  w = input_weights(l, m);
  ASSERT_EQ(w.count, 2);
  EXPECT_EQ(w.nodes[1], 5);
  EXPECT_DOUBLE_EQ(w.weights[0], 0.75);
  l.edge_parameter = 1.5;
  EXPECT_DOUBLE_EQ(input_weights(l, m).weights[1], 1.0);
}

// A linear field is reproduced exactly at the new interior nodes (they lie
// inside their input tet) and boundary nodes of a box (on its flat faces);
// an integer array takes one of its simplex's values.
TEST(InsertionWeights, RefinedPointDataInterpolatesTheInput) {
  Mesh m = test::tet_grid(6, 6, 6);
  test::scale_x(m, 4.0);
  std::vector<double> f(m.node_count()), id(m.node_count());
  for (std::size_t n = 0; n < f.size(); ++n) {
    f[n] = linear(m.point(static_cast<Index>(n)));
    id[n] = static_cast<double>(n);
  }
  m.set_point_data({"f", 1, false, f});
  m.set_point_data({"id", 1, true, id});
  RefineOptions o;
  o.sliver = false;  // perturbations move nodes after they got their values
  const RefineResult r = refine_tets(m, nullptr, o);
  ASSERT_GT(r.insertions.size(), 0u);
  const std::vector<double>& out_f = r.mesh.find_point_data("f")->values;
  const std::vector<double>& out_id = r.mesh.find_point_data("id")->values;
  ASSERT_EQ(out_f.size(), r.mesh.node_count());
  for (std::size_t n = 0; n < m.node_count(); ++n) EXPECT_EQ(out_f[n], f[n]);
  for (const Insertion& l : r.insertions) {
    const double* p = r.mesh.point(l.node);
    EXPECT_NEAR(out_f[static_cast<std::size_t>(l.node)], linear(p), 1e-9 * 30) << "node " << l.node;
    const NodeWeights w = input_weights(l, m);
    bool from_its_simplex = false;
    for (int k = 0; k < w.count; ++k) from_its_simplex |= out_id[static_cast<std::size_t>(l.node)] == w.nodes[static_cast<std::size_t>(k)];
    EXPECT_TRUE(from_its_simplex) << "node " << l.node;
  }
}

TEST(InsertionWeights, TrianglePointDataInterpolatesTheInput) {
  Mesh m = test::triangle_grid(4, 4);
  test::scale_x(m, 4.0);
  std::vector<double> f(m.node_count());
  for (std::size_t n = 0; n < f.size(); ++n) f[n] = linear(m.point(static_cast<Index>(n)));
  m.set_point_data({"f", 1, false, f});
  const TriangleRefineResult r = refine_triangles(m, nullptr, {});
  ASSERT_GT(r.insertions.size(), 0u);
  const std::vector<double>& out_f = r.mesh.find_point_data("f")->values;
  for (const Insertion& l : r.insertions)
    EXPECT_NEAR(out_f[static_cast<std::size_t>(l.node)], linear(r.mesh.point(l.node)), 1e-9 * 20) << "node " << l.node;
}

}  // namespace
}  // namespace pam::lineage
