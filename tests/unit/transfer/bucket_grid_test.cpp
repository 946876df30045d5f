#include "transfer/bucket_grid.h"

#include <gtest/gtest.h>

#include <map>

namespace pam::transfer {
namespace {

// Points on a line of buckets and a cube of them: the rings around any
// bucket visit every bucket once, so every item is seen exactly once over
// all rings (an item in one bucket each), and ring r only holds buckets at
// Chebyshev distance r.
TEST(BucketGrid, RingsVisitEachBucketOnce) {
  std::vector<std::array<double, 6>> boxes;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) {
        const double x = i + 0.5, y = j + 0.5, z = k + 0.5;
        boxes.push_back({x, y, z, x, y, z});
      }
  const BucketGrid grid(boxes, false);
  for (const std::array<double, 3>& p : {std::array<double, 3>{0.5, 0.5, 0.5}, std::array<double, 3>{2.5, 1.5, 3.5},
                                         std::array<double, 3>{-7, 2, 9}}) {
    const std::array<int, 3> c = grid.cell_of(p.data());
    std::map<Index, int> seen;
    for (int r = 0; r <= grid.max_ring(); ++r)
      grid.for_ring(c, r, [&](Index e) {
        ++seen[e];
        const std::array<int, 3> at = grid.cell_of(boxes[static_cast<std::size_t>(e)].data());
        EXPECT_EQ(std::max({std::abs(at[0] - c[0]), std::abs(at[1] - c[1]), std::abs(at[2] - c[2])}), r);
      });
    EXPECT_EQ(seen.size(), boxes.size());
    for (const auto& [e, n] : seen) EXPECT_EQ(n, 1) << e;
  }
  // A box query gives the items of the buckets it overlaps: those whose box
  // overlaps it, and only items within a bucket of it.
  std::map<Index, int> in_box;
  grid.for_box({1.2, 1.2, 1.2, 2.8, 2.8, 2.8}, [&](Index e) { ++in_box[e]; });
  for (std::size_t e = 0; e < boxes.size(); ++e) {
    const auto& b = boxes[e];
    const bool overlaps = b[0] >= 1.2 && b[0] <= 2.8 && b[1] >= 1.2 && b[1] <= 2.8 && b[2] >= 1.2 && b[2] <= 2.8;
    const bool near = b[0] > 0.2 && b[0] < 3.8 && b[1] > 0.2 && b[1] < 3.8 && b[2] > 0.2 && b[2] < 3.8;
    if (overlaps) {
      EXPECT_EQ(in_box.count(static_cast<Index>(e)), 1u) << e;
    }
    if (!near) {
      EXPECT_EQ(in_box.count(static_cast<Index>(e)), 0u) << e;
    }
  }
}

}  // namespace
}  // namespace pam::transfer
