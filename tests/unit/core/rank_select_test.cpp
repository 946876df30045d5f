#include "core/rank_select.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace pam {
namespace {

// What values_at_rank must give: std::nth_element on a copy.
RankValues by_selection(std::vector<double> v, std::size_t rank) {
  RankValues r;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
  r.at = v[rank];
  if (rank > 0) r.below = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank));
  return r;
}

void expect_ranks_as_selection(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const auto value = [&](std::size_t j) { return v[j]; };
  for (std::size_t rank : {std::size_t{0}, std::size_t{1}, v.size() / 3, v.size() / 2, v.size() - 1}) {
    if (rank >= v.size()) continue;
    const RankValues got = values_at_rank(v.size(), value, *lo, *hi, rank);
    const RankValues want = by_selection(v, rank);
    EXPECT_EQ(got.at, want.at) << "rank " << rank << " of " << v.size();
    if (rank > 0) {
      EXPECT_EQ(got.below, want.below) << "rank " << rank << " of " << v.size();
    }
  }
}

TEST(CoreRankSelect, SpreadValuesGiveTheSelectionsValues) {
  std::mt19937_64 rng(7);
  for (std::size_t n : {1, 2, 3, 31, 32, 33, 1000, 4096, 65537, 200000}) {
    std::uniform_real_distribution<double> u(0.3, 2.7);
    std::vector<double> v(n);
    for (double& x : v) x = u(rng);
    expect_ranks_as_selection(v);
  }
}

// Metrics crowd near their ideal with a long tail: most values in a few
// buckets, a few far out.
TEST(CoreRankSelect, CrowdedValuesAndFarOutliers) {
  std::mt19937_64 rng(11);
  std::lognormal_distribution<double> tail(0, 0.05);
  std::vector<double> v(100000);
  for (double& x : v) x = tail(rng);
  v[17] = 1e6;
  v[99] = -1e6;
  expect_ranks_as_selection(v);
}

TEST(CoreRankSelect, TiesAcrossBucketEdges) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> k(0, 9);
  std::vector<double> v(50001);
  for (double& x : v) x = 0.1 * k(rng);
  expect_ranks_as_selection(v);
  std::vector<double> two(50000, 1.0);
  for (std::size_t j = 0; j < two.size(); j += 2) two[j] = 2.0;
  expect_ranks_as_selection(two);
}

// A rank that falls first in its bucket takes the value below from an
// earlier bucket, across empty ones.
TEST(CoreRankSelect, ValueBelowFromAnEarlierBucket) {
  std::vector<double> v;
  for (int j = 0; j < 5000; ++j) v.push_back(1.0);
  for (int j = 0; j < 5000; ++j) v.push_back(100.0 + j);
  std::shuffle(v.begin(), v.end(), std::mt19937_64(5));
  expect_ranks_as_selection(v);
  const auto value = [&](std::size_t j) { return v[j]; };
  const RankValues r = values_at_rank(v.size(), value, 1.0, 5099.0, 5000);
  EXPECT_EQ(r.below, 1.0);
  EXPECT_EQ(r.at, 100.0);
}

TEST(CoreRankSelect, OneValueOrATinyRange) {
  const std::vector<double> same(5000, 0.25);
  expect_ranks_as_selection(same);
  std::vector<double> tiny(5000);
  for (std::size_t j = 0; j < tiny.size(); ++j) tiny[j] = 1.0 + static_cast<double>(j % 7) * 1e-300;
  expect_ranks_as_selection(tiny);
  std::vector<double> subnormal(5000);
  for (std::size_t j = 0; j < subnormal.size(); ++j) subnormal[j] = static_cast<double>(j % 5) * 4.9e-324;
  expect_ranks_as_selection(subnormal);
}

}  // namespace
}  // namespace pam
