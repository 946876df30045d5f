#include "reassign/change_reach.h"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

namespace pam::reassign_detail {
namespace {

// Node k of six on a line joined to k - 1 and k + 1.
void path_neighbours(std::size_t k, const std::function<void(std::size_t)>& visit) {
  if (k > 0) visit(k - 1);
  if (k + 1 < 6) visit(k + 1);
}

// Six nodes on a line, one apart.
struct Path {
  std::vector<std::uint8_t> to_place = {0, 1, 1, 1, 1, 1};
  std::vector<double> moved = {0.25, 0, 0, 0, 0, 0};
  ChangeReach reach(double factor) const {
    return change_reach(6, factor, [&](std::size_t k) { return to_place[k] != 0; },
                        [&](std::size_t k) { return moved[k]; },
                        [](std::size_t k) { return Vec3{static_cast<double>(k), 0, 0}; }, path_neighbours);
  }
};

TEST(ChangeReach, AMovedNodeReachesAsFarAsItsDisplacementTimesTheFactor) {
  const Path path;
  const ChangeReach r = path.reach(10);  // 2.5 along the line
  EXPECT_DOUBLE_EQ(r.left[1], 1.5);
  EXPECT_DOUBLE_EQ(r.left[2], 0.5);
  EXPECT_FALSE(r.within(3));
  EXPECT_FALSE(r.within(0));  // the moved node itself is not one to place
  EXPECT_EQ(r.reached, 2u);
  EXPECT_EQ(r.to_place, 5u);
  EXPECT_FALSE(r.everything());
  EXPECT_TRUE(path.reach(100).everything());
  EXPECT_EQ(path.reach(0).reached, 0u);
}

TEST(ChangeReach, ItPassesThroughNodesToPlaceOnly) {
  Path path;
  path.to_place[2] = 0;  // placed already and unmoved: the reach stops there
  const ChangeReach r = path.reach(100);
  EXPECT_TRUE(r.within(1));
  EXPECT_FALSE(r.within(3));
  EXPECT_EQ(r.reached, 1u);
}

TEST(ChangeReach, TheLongestReachArrivingAtANodeCounts) {
  Path path;
  path.moved[5] = 0.1;
  path.to_place[5] = 0;  // a second moved node at the far end, reach 1 there
  const ChangeReach r = path.reach(10);
  EXPECT_FALSE(r.within(4));  // 1 - 1 = 0 left: not within
  EXPECT_EQ(r.reached, 2u);
  path.moved[5] = 0.3;  // reach 3 from node 5
  const ChangeReach s = path.reach(10);
  EXPECT_DOUBLE_EQ(s.left[4], 2.0);
  EXPECT_DOUBLE_EQ(s.left[3], 1.0);
  EXPECT_DOUBLE_EQ(s.left[2], 0.5);  // from node 0 (2.5 - 2); node 5 gives 0 there
  EXPECT_TRUE(s.everything());
}

TEST(ChangeReach, InterpolantsAreTheMovedNodesAndTheAnchorsAtTheEdge) {
  const Path path;
  const ChangeReach r = path.reach(10);  // nodes 1 and 2 reached
  const auto moved = [&](std::size_t k) { return path.moved[k]; };
  EXPECT_EQ(reach_interpolants(r, moved, path_neighbours), (std::vector<std::size_t>{0, 3}));
}

}  // namespace
}  // namespace pam::reassign_detail
