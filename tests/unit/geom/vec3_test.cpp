#include "geom/vec3.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pam {
namespace {

TEST(Vec3, CrossIsRightHandedAndDet3IsSixTimesTheSignedVolume) {
  const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  EXPECT_EQ(cross(x, y), z);
  EXPECT_EQ(cross(y, x), (Vec3{0, 0, -1}));
  EXPECT_EQ(det3(x, y, z), 1.0);
  EXPECT_EQ(det3(y, x, z), -1.0);
  EXPECT_EQ(det3(2.0 * x, 3.0 * y, 4.0 * z), 24.0);
}

TEST(Vec3, NormsAndDistance) {
  const Vec3 a{3, 4, 12};
  EXPECT_EQ(squared_norm(a), 169.0);
  EXPECT_EQ(norm(a), 13.0);
  EXPECT_EQ(distance(a, Vec3{3, 4, 0}), 12.0);
  EXPECT_EQ(to_vec3(a.data()), a);
  EXPECT_EQ(a - a + a, a);
}

TEST(Vec3, NormalizedHasUnitLengthAndLeavesZeroAlone) {
  EXPECT_NEAR(norm(normalized(Vec3{1e-3, 2e-3, -3e-3})), 1.0, 1e-15);
  EXPECT_EQ(normalized(Vec3{0, -7, 0}), (Vec3{0, -1, 0}));
  EXPECT_EQ(normalized(Vec3{0, 0, 0}), (Vec3{0, 0, 0}));
}

TEST(Vec3, AngleBetweenIsAccurateNearZeroAndPi) {
  const double tiny = 1e-10;  // acos of its rounded cosine would give 0
  EXPECT_NEAR(angle_between(Vec3{1, 0, 0}, Vec3{1, tiny, 0}), tiny, 1e-20);
  EXPECT_NEAR(angle_between(Vec3{1, 0, 0}, Vec3{-1, tiny, 0}), M_PI - tiny, 1e-15);
  EXPECT_NEAR(angle_between(Vec3{1, 0, 0}, Vec3{0, 0, 5}) * kDegreesPerRadian, 90.0, 1e-13);
}

TEST(SegmentDistance, SkewSegmentsMeetAtTheirCommonPerpendicular) {
  Vec3 on_p, on_q;
  const double d = segment_distance(Vec3{-1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, -1, 2}, Vec3{0, 1, 2}, &on_p, &on_q);
  EXPECT_EQ(d, 2.0);
  EXPECT_EQ(on_p, (Vec3{0, 0, 0}));
  EXPECT_EQ(on_q, (Vec3{0, 0, 2}));
}

TEST(SegmentDistance, ClampsToTheEndsAndHandlesParallelAndPointSegments) {
  Vec3 on_p, on_q;
  // Beyond the end of both: end to end.
  EXPECT_EQ(segment_distance(Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 1, 0}, Vec3{2, 3, 0}, &on_p, &on_q), std::sqrt(2.0));
  EXPECT_EQ(on_p, (Vec3{1, 0, 0}));
  EXPECT_EQ(on_q, (Vec3{2, 1, 0}));
  // Parallel and overlapping: the gap between the lines.
  EXPECT_EQ(segment_distance(Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{1, 0, 3}, Vec3{3, 0, 3}), 3.0);
  // A point and a segment, both ways; two points.
  EXPECT_EQ(segment_distance(Vec3{1, 5, 0}, Vec3{1, 5, 0}, Vec3{0, 0, 0}, Vec3{2, 0, 0}, &on_p, &on_q), 5.0);
  EXPECT_EQ(on_q, (Vec3{1, 0, 0}));
  EXPECT_EQ(segment_distance(Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{1, 5, 0}, Vec3{1, 5, 0}, &on_p, &on_q), 5.0);
  EXPECT_EQ(on_p, (Vec3{1, 0, 0}));
  EXPECT_EQ(segment_distance(Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 3, 4}, Vec3{0, 3, 4}), 5.0);
}

}  // namespace
}  // namespace pam
