#include "core/bucket_sort.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

namespace pam {
namespace {

struct Entry {
  std::size_t item;
  int which;  // the item's first, second, ... entry
};

// Items each making 0 to 3 entries in pseudo-random buckets, the same ones
// on every call.
struct Items {
  std::vector<std::vector<std::size_t>> buckets_of;  // by item

  Items(std::size_t items, std::size_t bucket_count, unsigned seed) : buckets_of(items) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> how_many(0, 3);
    // Skewed: low buckets fuller, as an element's lowest node is.
    std::uniform_int_distribution<std::size_t> any(0, bucket_count - 1);
    for (auto& b : buckets_of) {
      const int k = how_many(rng);
      for (int j = 0; j < k; ++j) b.push_back(std::min(any(rng), any(rng)));
    }
  }

  template <class Emit>
  void entries(std::size_t begin, std::size_t end, Emit&& emit) const {
    for (std::size_t i = begin; i < end; ++i)
      for (std::size_t j = 0; j < buckets_of[i].size(); ++j)
        emit(buckets_of[i][j], [&] { return Entry{i, static_cast<int>(j)}; });
  }
};

// What one pass over the items gives: each bucket in item order.
std::vector<std::vector<std::pair<std::size_t, int>>> one_pass(const Items& items, std::size_t bucket_count) {
  std::vector<std::vector<std::pair<std::size_t, int>>> out(bucket_count);
  for (std::size_t i = 0; i < items.buckets_of.size(); ++i)
    for (std::size_t j = 0; j < items.buckets_of[i].size(); ++j)
      out[items.buckets_of[i][j]].push_back({i, static_cast<int>(j)});
  return out;
}

TEST(CoreBucketSort, BucketsHoldWhatOnePassPutsThereForAnyThreadCount) {
  for (const auto& [n, buckets] : {std::pair<std::size_t, std::size_t>{0, 5}, {1, 1}, {7, 3}, {5000, 40}, {120000, 9000}}) {
    const Items items(n, buckets, static_cast<unsigned>(n + buckets));
    const auto want = one_pass(items, buckets);
    for (int threads : {1, 2, 3, 4}) {
      // A small minimum per worker, so the larger cases really split.
      const Buckets<Entry> got = bucket_sort<Entry>(
          n, buckets, threads, 100, [&](std::size_t b, std::size_t e, auto&& emit) { items.entries(b, e, emit); });
      ASSERT_EQ(got.start.size(), buckets + 1);
      EXPECT_EQ(got.start.front(), 0u);
      std::size_t total = 0;
      for (std::size_t b = 0; b < buckets; ++b) {
        ASSERT_EQ(static_cast<std::size_t>(got.end(b) - got.begin(b)), want[b].size()) << "bucket " << b;
        for (std::size_t k = 0; k < want[b].size(); ++k) {
          EXPECT_EQ(got.begin(b)[k].item, want[b][k].first) << "bucket " << b << " at " << k << ", " << threads << " threads";
          EXPECT_EQ(got.begin(b)[k].which, want[b][k].second);
        }
        total += want[b].size();
      }
      EXPECT_EQ(got.size(), total);
    }
  }
}

TEST(CoreBucketSort, MakesEachSlotOnceAndOnlyWhenFiling) {
  const Items items(50000, 300, 11);
  std::size_t entries = 0;
  for (const auto& b : items.buckets_of) entries += b.size();
  for (int threads : {1, 2}) {
    std::atomic<std::size_t> made{0};
    const Buckets<Entry> got = bucket_sort<Entry>(
        items.buckets_of.size(), 300, threads, 1000, [&](std::size_t b, std::size_t e, auto&& emit) {
          items.entries(b, e, [&](std::size_t bucket, auto&& make) {
            emit(bucket, [&] {
              ++made;
              return make();
            });
          });
        });
    EXPECT_EQ(made.load(), entries) << threads << " threads";
    EXPECT_EQ(got.size(), entries);
  }
}

}  // namespace
}  // namespace pam
