#include "transfer/lineage_mixes.h"

#include <gtest/gtest.h>

#include "mesh/generated_meshes_test_support.h"
#include "transfer/node_mixes.h"

namespace pam::transfer {
namespace {

// Three old nodes on a line, the third merged into the second (a collapse).
TEST(LineageMixes, AMergedNodeIsLeftOutOrAveragedIntoTheNodeItMergedInto) {
  lineage::Lineage l;
  l.input_nodes = 3;
  l.add_node(lineage::NodeFate::Kept, 0);
  l.add_node(lineage::NodeFate::Moved, 1);
  l.removed_nodes.push_back({2, lineage::NodeFate::Merged, 1});
  DataArray f;
  f.values = {1.0, 2.0, 6.0};
  LineageMixCounts counts;
  EXPECT_EQ(mix_point_array(f, lineage_mixes(l, MergedNodes::Keep, &counts)).values, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(counts.merged_nodes, 1);
  EXPECT_EQ(counts.averaged, 0);
  EXPECT_EQ(mix_point_array(f, lineage_mixes(l, MergedNodes::Average, &counts)).values, (std::vector<double>{1.0, 4.0}));
  EXPECT_EQ(counts.averaged, 1);
  // An integer array takes the largest weight's value (the first of equal ones).
  f.integer = true;
  EXPECT_EQ(mix_point_array(f, lineage_mixes(l, MergedNodes::Average)).values, (std::vector<double>{1.0, 2.0}));
}

}  // namespace
}  // namespace pam::transfer
