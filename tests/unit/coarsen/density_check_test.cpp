#include "coarsen/density_check.h"

#include <gtest/gtest.h>

#include "coarsen/collapse_candidates.h"
#include "core/error.h"
#include "lineage/lineage.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::coarsen {
namespace {

Mesh shrunk_y(Mesh m, double s) {
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 1] *= s;
  return m;
}

TEST(DensityCheck, CountsTheShortEdgesCoarsenWouldFind) {
  const Mesh original = test::triangle_grid(4, 4);
  const Mesh copy = shrunk_y(original, 0.5);
  CoarsenOptions o;
  o.size_from = &original;
  const DensityCheck d = check_density(copy, o);
  EXPECT_EQ(d.edges, 4 * 5 * 2 + 16);  // sides and one diagonal per square
  EXPECT_EQ(d.short_edges, 20);        // the vertical sides
  EXPECT_NEAR(d.shortest_ratio, 0.5, 1e-12);
  EXPECT_TRUE(d.over_dense());
  EXPECT_EQ(static_cast<std::size_t>(d.short_edges),
            short_edges(simplex::TriComplex::from_mesh(copy, true), coarsen_targets(copy, o)).size());
  // Over-dense above a share of the edges: 20 of 56 is over a third.
  EXPECT_TRUE(check_density(copy, o, 0.3).over_dense());
  EXPECT_FALSE(check_density(copy, o, 0.4).over_dense());
  // The original against itself has nothing short.
  EXPECT_FALSE(check_density(original, o).over_dense());
}

TEST(DensityCheck, ACopyWithOtherElementsIsMeasuredOnItsOwnEdges) {
  // The original's edges are reused only for a copy with its elements: a
  // copy that lost its last triangle (one square's diagonal and outer
  // sides go with it) is counted on the edges it has.
  const Mesh original = test::triangle_grid(4, 4);
  Mesh copy = shrunk_y(original, 0.5);
  for (ElementBlock& b : copy.blocks) {
    if (b.type == ElementType::Triangle) {
      b.nodes.resize(b.nodes.size() - 3);
      b.refs.resize(b.refs.size() - 1);
    }
    if (b.type == ElementType::Edge) b.clear();  // the lost triangle's sides among them
  }
  CoarsenOptions o;
  o.size_from = &original;
  const DensityCheck d = check_density(copy, o);
  EXPECT_EQ(static_cast<std::size_t>(d.edges),
            unique_edge_nodes(top_elements(copy), static_cast<Index>(copy.node_count())).size() / 2);
  EXPECT_LT(d.edges, check_density(shrunk_y(original, 0.5), o).edges);
  EXPECT_EQ(static_cast<std::size_t>(d.short_edges),
            short_edges(simplex::TriComplex::from_mesh(copy, true), coarsen_targets(copy, o)).size());
}

TEST(DensityCheck, HexMeshesAreMeasuredToo) {
  const Mesh original = test::hex_grid(2, 2, 2);
  CoarsenOptions o;
  o.size_from = &original;
  Mesh copy = original;
  for (std::size_t v = 0; v < copy.node_count(); ++v) copy.coords[3 * v + 2] *= 0.4;
  EXPECT_EQ(check_density(copy, o).short_edges, 3 * 3 * 2);  // the z edges
}

TEST(DensityCheck, CountsTheLongEdgesAndSaysUnderDenseAboveTheShare) {
  // A hex block stretched 2x along z: its z edges are twice their target,
  // over sqrt 2; the others keep theirs. Long is reported beside short: the
  // copy is not over-dense.
  const Mesh original = test::hex_grid(2, 2, 2);
  CoarsenOptions o;
  o.size_from = &original;
  Mesh copy = original;
  for (std::size_t v = 0; v < copy.node_count(); ++v) copy.coords[3 * v + 2] *= 2;
  const DensityCheck d = check_density(copy, o);
  EXPECT_EQ(d.edges, 3 * 3 * 2 * 3);
  EXPECT_EQ(d.long_edges, 3 * 3 * 2);  // the z edges
  EXPECT_EQ(d.short_edges, 0);
  EXPECT_NEAR(d.longest_ratio, 2, 1e-12);
  EXPECT_TRUE(d.under_dense());
  EXPECT_FALSE(d.over_dense());
  // A third of the edges are long: under-dense above a share under it only.
  EXPECT_TRUE(check_density(copy, o, 0.3).under_dense());
  EXPECT_FALSE(check_density(copy, o, 0.34).under_dense());
  // Long only past max_length: 2x is not long against 2.5.
  EXPECT_EQ(check_density(copy, o, 0, 2.5).long_edges, 0);
  EXPECT_FALSE(check_density(original, o).under_dense());
}

TEST(DensityCheck, ThroughALineageTheSizesAndEdgesAreTheOriginalsNodes) {
  // The copy's nodes renumbered by the mirror in x ((i, j) <-> (3 - i, j)):
  // a lineage says which original node each is; through it the copy is
  // measured exactly as with the same ids.
  const Mesh original = test::triangle_grid(3, 3);
  const Mesh same_ids = shrunk_y(original, 0.5);
  Mesh reversed = same_ids;
  const Index n = static_cast<Index>(original.node_count());
  const auto mirror = [](Index v) { return (3 - v % 4) + 4 * (v / 4); };
  for (Index v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) reversed.coords[3 * v + k] = same_ids.coords[3 * mirror(v) + k];
  for (ElementBlock& b : reversed.blocks)
    for (Index& v : b.nodes) v = mirror(v);
  for (Index& v : reversed.corners) v = mirror(v);
  lineage::Lineage l;
  l.stages = {"test"};
  l.input_nodes = n;
  l.input_elements = static_cast<Index>(original.element_count());
  for (Index v = 0; v < n; ++v) l.add_node(lineage::NodeFate::Moved, mirror(v));
  CoarsenOptions direct, through;
  direct.size_from = &original;
  through.size_from = &original;
  through.size_lineage = &l;
  const DensityCheck a = check_density(same_ids, direct), b = check_density(reversed, through);
  EXPECT_GT(a.short_edges, 0);
  EXPECT_EQ(a.short_edges, b.short_edges);
  EXPECT_DOUBLE_EQ(a.shortest_ratio, b.shortest_ratio);
  // A lineage of other counts is bad input.
  l.input_nodes = n + 1;
  EXPECT_THROW(check_density(reversed, through), Error);
}

}  // namespace
}  // namespace pam::coarsen
