#include "smooth/node_constraints.h"

#include <gtest/gtest.h>

#include <string>

namespace pam::smooth {
namespace {

TEST(SmoothNodeConstraints, FreeExceptListedPinsOnlyListedNodes) {
  const FreeExceptListed c({0, 1, 0});
  EXPECT_EQ(c.motion(0), NodeMotion::Free);
  EXPECT_EQ(c.motion(1), NodeMotion::Fixed);
  EXPECT_EQ(c.motion(2), NodeMotion::Free);
  EXPECT_EQ(c.motion(7), NodeMotion::Free);  // beyond the list: free
  const Vec3 p{1, 2, 3};
  EXPECT_EQ(c.project(0, p), p);
}

TEST(SmoothNodeConstraints, MotionNames) {
  EXPECT_EQ(std::string(node_motion_name(NodeMotion::Fixed)), "fixed");
  EXPECT_EQ(std::string(node_motion_name(NodeMotion::Curve)), "curve");
  EXPECT_EQ(std::string(node_motion_name(NodeMotion::Surface)), "surface");
  EXPECT_EQ(std::string(node_motion_name(NodeMotion::Free)), "free");
}

}  // namespace
}  // namespace pam::smooth
