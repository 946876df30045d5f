#pragma once
// The values at two neighbouring ranks of a sequence of doubles (a median's
// two middle values), without copying the sequence and partially sorting it
// whole: the values are counted into buckets of equal width between their
// smallest and largest, and only the bucket that holds the rank is copied and
// selected in. A quality report takes a median of every metric of every
// element type, a selection over a million values each at 1M tets, and a
// large share of a gate's time went to them (docs/metrics.md).
//
// The answer is the same value std::nth_element gives on a copy: the bucket
// of a value is a non-decreasing function of it (IEEE subtraction and
// multiplication by a positive number are monotone, and so is truncation),
// so the buckets hold consecutive ranks, and the value at a rank is unique.
// (The value, not the element: which of two equal values lands there does
// not show, except between -0.0 and 0.0, and NaN has no rank. The caller
// keeps such sequences on the plain selection.)

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pam {

struct RankValues {
  double below = 0;  // the value at rank - 1 (unset when rank is 0)
  double at = 0;     // the value at rank
};

// value(j) for j < count is the sequence, lo and hi its smallest and largest
// values (finite, lo <= hi), rank < count (0-based, in ascending order).
template <class Value>
RankValues values_at_rank(std::size_t count, const Value& value, double lo, double hi, std::size_t rank) {
  // About 32 values a bucket where they spread evenly; the counts and maxima
  // stay within a few hundred kB.
  const std::size_t buckets = std::clamp<std::size_t>(count / 32, 1, std::size_t{1} << 14);
  double scale = static_cast<double>(buckets) / (hi - lo);
  if (!std::isfinite(scale)) scale = 0;  // a range too narrow (or none): one bucket
  const auto bucket_of = [&](double v) {
    const double x = (v - lo) * scale;
    return x >= static_cast<double>(buckets) ? buckets - 1 : static_cast<std::size_t>(x);
  };
  std::vector<std::uint32_t> counts(buckets, 0);
  std::vector<double> largest(buckets, lo);
  for (std::size_t j = 0; j < count; ++j) {
    const double v = value(j);
    const std::size_t b = bucket_of(v);
    ++counts[b];
    largest[b] = std::max(largest[b], v);
  }
  std::size_t b = 0, before = 0;  // the bucket holding `rank`, and the ranks before it
  while (before + counts[b] <= rank) before += counts[b++];
  std::vector<double> in_bucket;
  in_bucket.reserve(counts[b]);
  for (std::size_t j = 0; j < count; ++j) {
    const double v = value(j);
    if (bucket_of(v) == b) in_bucket.push_back(v);
  }
  const std::size_t k = rank - before;
  std::nth_element(in_bucket.begin(), in_bucket.begin() + static_cast<std::ptrdiff_t>(k), in_bucket.end());
  RankValues r;
  r.at = in_bucket[k];
  if (k > 0) {
    r.below = *std::max_element(in_bucket.begin(), in_bucket.begin() + static_cast<std::ptrdiff_t>(k));
  } else if (rank > 0) {  // the largest value of the last bucket before this one that holds any
    std::size_t p = b;
    while (counts[--p] == 0) {
    }
    r.below = largest[p];
  }
  return r;
}

}  // namespace pam
