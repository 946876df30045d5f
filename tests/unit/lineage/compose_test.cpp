#include "lineage/compose.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pam::lineage {
namespace {

// A lineage over `in` nodes and elements whose output nodes are `sources`
// (kNoIndex: inserted, with the matching entry of `mixes`).
Lineage chain_stage(Index in_nodes, Index in_elements, std::vector<NodeFate> fates, std::vector<Index> sources,
                    std::vector<InsertedNode> inserted, std::vector<Index> elements,
                    std::vector<RemovedNode> removed = {}) {
  Lineage l;
  l.stages = {"stage"};
  l.input_nodes = in_nodes;
  l.input_elements = in_elements;
  l.node_fate = std::move(fates);
  l.node_source = std::move(sources);
  l.inserted = std::move(inserted);
  l.element_source = std::move(elements);
  l.removed_nodes = std::move(removed);
  return l;
}

InsertedNode mix(Index node, Index element, std::vector<Index> from, std::vector<double> weights) {
  InsertedNode n;
  n.node = node;
  n.element = element;
  n.from = std::move(from);
  n.weights = std::move(weights);
  return n;
}

constexpr NodeFate K = NodeFate::Kept, M = NodeFate::Moved, I = NodeFate::Inserted;

TEST(Compose, KeptOnlyWhereEveryStageKeptAndInsertionsMultiplyOut) {
  // A: 3 nodes, 1 element -> nodes 0 kept, 1 moved, 2 kept, 3 inserted (in element 0 of 0,1,2).
  const Lineage a = chain_stage(3, 1, {K, M, K, I}, {0, 1, 2, kNoIndex}, {mix(3, 0, {0, 1, 2}, {0.5, 0.25, 0.25})},
                                {0, kNoIndex});
  // B: node 0 moved, 1 kept, 2 kept, 3 kept, 4 inserted between 2 and 3 (in A's created element 1).
  const Lineage b = chain_stage(4, 2, {M, K, K, K, I}, {0, 1, 2, 3, kNoIndex}, {mix(4, 1, {2, 3}, {0.5, 0.5})},
                                {0, 1, kNoIndex});
  const Lineage c = compose(a, b);
  EXPECT_EQ(inconsistency(c), "");
  EXPECT_EQ(c.stages, (std::vector<std::string>{"stage", "stage"}));
  EXPECT_EQ(c.node_fate, (std::vector<NodeFate>{M, M, K, I, I}));
  EXPECT_EQ(c.node_source, (std::vector<Index>{0, 1, 2, kNoIndex, kNoIndex}));
  ASSERT_EQ(c.inserted.size(), 2u);
  EXPECT_EQ(c.inserted[0].node, 3);
  EXPECT_EQ(c.inserted[0].element, 0);
  EXPECT_EQ(c.inserted[0].from, (std::vector<Index>{0, 1, 2}));
  // Node 4 = 0.5 x2 + 0.5 (0.5 x0 + 0.25 x1 + 0.25 x2), input node 2 summed once, in first-seen order.
  EXPECT_EQ(c.inserted[1].node, 4);
  EXPECT_EQ(c.inserted[1].from, (std::vector<Index>{2, 0, 1}));
  EXPECT_EQ(c.inserted[1].weights, (std::vector<double>{0.625, 0.25, 0.125}));
  EXPECT_EQ(c.inserted[1].element, kNoIndex);  // A created the element B inserted it in
  EXPECT_EQ(c.element_source, (std::vector<Index>{0, kNoIndex, kNoIndex}));
  const LineageCounts n = counts(c);
  EXPECT_EQ(n.nodes[static_cast<int>(K)], 1);
  EXPECT_EQ(n.elements_created, 2);
  EXPECT_EQ(n.elements_removed, 0);
}

TEST(Compose, MergesFollowTheNodeTheyMergedInto) {
  // A (coarsening): input 0..3; 1 merged into output 0 (input 0), 3 deleted; output = {0, 2} renumbered.
  const Lineage a = chain_stage(4, 2, {K, K}, {0, 2}, {}, {1},
                                {{1, NodeFate::Merged, 0}, {3, NodeFate::Deleted, kNoIndex}});
  ASSERT_EQ(inconsistency(a), "");
  // B: output 0 is A's node 1 (input 2); A's node 0 merged into it.
  const Lineage b = chain_stage(2, 1, {M}, {1}, {}, {0}, {{0, NodeFate::Merged, 0}});
  const Lineage c = compose(a, b);
  EXPECT_EQ(inconsistency(c), "");
  EXPECT_EQ(c.node_source, (std::vector<Index>{2}));
  ASSERT_EQ(c.removed_nodes.size(), 3u);
  EXPECT_EQ(c.removed_nodes[0].node, 0);
  EXPECT_EQ(c.removed_nodes[0].fate, NodeFate::Merged);
  EXPECT_EQ(c.removed_nodes[0].into, 0);
  EXPECT_EQ(c.removed_nodes[1].node, 1);  // merged into input 0, which merged into output 0
  EXPECT_EQ(c.removed_nodes[1].fate, NodeFate::Merged);
  EXPECT_EQ(c.removed_nodes[1].into, 0);
  EXPECT_EQ(c.removed_nodes[2].fate, NodeFate::Deleted);
  EXPECT_EQ(c.element_source, (std::vector<Index>{1}));
}

TEST(Compose, RefusesStagesThatDoNotChain) {
  const Lineage a = chain_stage(3, 1, {K, K, K}, {0, 1, 2}, {}, {0});
  const Lineage b = chain_stage(4, 1, {K, K, K, K}, {0, 1, 2, 3}, {}, {0});
  EXPECT_THROW(compose(a, b), Error);
}

TEST(Inconsistency, NamesAnInputNodeNobodyAccountsFor) {
  const Lineage l = chain_stage(3, 1, {K, K}, {0, 1}, {}, {0});
  EXPECT_EQ(inconsistency(l), "input node 2 is not accounted for");
  const Lineage twice = chain_stage(2, 1, {K, K}, {0, 0}, {}, {0});
  EXPECT_EQ(inconsistency(twice), "input node 0 is the source of two nodes");
  const Lineage weights = chain_stage(2, 1, {K, K, I}, {0, 1, kNoIndex}, {mix(2, 0, {0, 1}, {0.5, 0.4})}, {0});
  EXPECT_EQ(inconsistency(weights), "the weights of inserted node 2 do not sum to 1");
}

}  // namespace
}  // namespace pam::lineage
