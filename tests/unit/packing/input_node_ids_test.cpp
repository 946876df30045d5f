#include "packing/input_node_ids.h"

#include <gtest/gtest.h>

#include "lineage/lineage.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::packing {
namespace {

using lineage::NodeFate;

// Output nodes given by their input node (kNoIndex: inserted).
lineage::Lineage lineage_of(const std::vector<Index>& sources) {
  lineage::Lineage l;
  for (std::size_t o = 0; o < sources.size(); ++o) {
    if (sources[o] == kNoIndex) {
      lineage::InsertedNode n;
      n.node = static_cast<Index>(o);
      n.from = {0};
      n.weights = {1};
      l.add_inserted(n);
    } else {
      l.add_node(NodeFate::Kept, sources[o]);
    }
  }
  return l;
}

TEST(InputNodeIds, KeptNodesTakeTheirInputIdsAndNewOnesFillTheHoles) {
  // Input nodes 0..5; 1 and 3 removed (compacted out), two inserted at the end.
  const std::vector<Index> id = input_node_ids(lineage_of({0, 2, 4, 5, kNoIndex, kNoIndex}));
  EXPECT_EQ(id, (std::vector<Index>{0, 2, 4, 5, 1, 3}));
}

TEST(InputNodeIds, MoreRemovedThanInsertedTheHighestKeptNodesTakeTheFreeIds) {
  // Input 0..5; 0, 1 and 2 removed, one inserted: ids 0..3 out, nodes 4 and 5 move down.
  const std::vector<Index> id = input_node_ids(lineage_of({3, 4, 5, kNoIndex}));
  EXPECT_EQ(id, (std::vector<Index>{3, 0, 1, 2}));
}

TEST(InputNodeIds, TheRenumberedOutputIsTheSameMeshAndLineage) {
  // A 2x2 grid of triangles (9 nodes), numbered backwards, as if all were new.
  Mesh mesh = test::triangle_grid(2, 2);
  const std::size_t n = mesh.node_count();
  std::vector<Index> sources(n);
  for (std::size_t o = 0; o < n; ++o) sources[o] = static_cast<Index>(n - 1 - o);
  lineage::Lineage l = lineage_of(sources);
  l.input_nodes = static_cast<Index>(n);
  std::vector<double> spacing(n);
  for (std::size_t o = 0; o < n; ++o) spacing[o] = static_cast<double>(o);
  const Mesh before = mesh;
  renumber_output(mesh, l, spacing, input_node_ids(l));
  for (std::size_t o = 0; o < n; ++o) {
    EXPECT_EQ(l.node_source[o], static_cast<Index>(o));
    const std::size_t was = n - 1 - o;
    EXPECT_EQ(spacing[o], static_cast<double>(was));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.coords[3 * o + k], before.coords[3 * was + k]);
  }
  const ElementBlock& a = before.block(ElementType::Triangle);
  const ElementBlock& b = mesh.block(ElementType::Triangle);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) EXPECT_EQ(b.nodes[i], static_cast<Index>(n - 1) - a.nodes[i]);
}

}  // namespace
}  // namespace pam::packing
