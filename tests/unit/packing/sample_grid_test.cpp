#include "packing/sample_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace pam::packing {
namespace {

TEST(SampleGrid, TheMinimumIsTheBruteForceOneOnACurveAndInSpace) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  std::vector<Vec3> points;
  for (int i = 0; i < 200; ++i) {
    const double t = u(rng);
    points.push_back({t, std::sin(t), 0.0});  // on a curve: a flat box
  }
  for (int i = 0; i < 200; ++i) points.push_back({u(rng), u(rng), u(rng)});
  const SampleGrid grid(points);
  std::vector<double> weight(points.size());
  for (double& w : weight) w = 0.5 * (u(rng) + 5);
  for (int q = 0; q < 100; ++q) {
    const Vec3 x{1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng)};  // some outside the grid
    // The nearest point with an even index, and min of weight + distance.
    double nearest_even = std::numeric_limits<double>::infinity(), weighted = nearest_even;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = distance(x, points[i]);
      if (i % 2 == 0) nearest_even = std::min(nearest_even, d);
      weighted = std::min(weighted, weight[i] + d);
    }
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(grid.minimum(x, [&](std::size_t i, double d) { return i % 2 == 0 ? d : inf; }), nearest_even);
    EXPECT_EQ(grid.minimum(x, [&](std::size_t i, double d) { return weight[i] + d; }), weighted);
  }
}

TEST(SampleGrid, NoPointsGiveInfinity) {
  const std::vector<Vec3> none;
  const SampleGrid grid(none);
  EXPECT_TRUE(std::isinf(grid.minimum({0, 0, 0}, [](std::size_t, double d) { return d; })));
}

}  // namespace
}  // namespace pam::packing

namespace pam::packing {
namespace {

TEST(SampleGrid, NearestFirstVisitsThePointsInOrderOfDistance) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<Vec3> points;
  for (int i = 0; i < 300; ++i) points.push_back({u(rng), u(rng), 0.1 * u(rng)});
  const SampleGrid grid(points);
  for (int q = 0; q < 20; ++q) {
    const Vec3 x{1.5 * u(rng), 1.5 * u(rng), u(rng)};
    std::vector<double> seen;
    grid.nearest_first(x, [&](std::size_t i, double d) {
      EXPECT_EQ(d, distance(x, points[i]));
      seen.push_back(d);
      return false;
    });
    ASSERT_EQ(seen.size(), points.size());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  }
}

}  // namespace
}  // namespace pam::packing
