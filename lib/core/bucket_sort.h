#pragma once
// Files the entries a run over items makes into buckets numbered by a key in
// [0, bucket_count) (a counting sort), on up to `threads` threads: each
// worker counts, then files, the entries of its own contiguous run of
// items, and worker w's entries of a bucket go after those of the workers
// before it. So a bucket holds what one pass over the items would put there,
// in the same order, whatever the thread count: the callers (faces filed by
// their lowest node to be matched, elements to find one listed twice, the
// sides of elements to find the boundary) then look at each small bucket on
// its own, which is linear and keeps each bucket's entries together, where
// one sort of all the entries or a hash table is neither.
//
//   entries(begin, end, emit) calls emit(bucket, make_slot) for each entry
//   of items [begin, end), the same entries in the same order on every
//   call; make_slot() returns the Slot, and is called only when filing (the
//   counting pass needs the bucket alone).

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/parallel_chunks.h"

namespace pam {

template <class Slot>
struct Buckets {
  std::unique_ptr<Slot[]> slots;   // every entry, bucket after bucket
  std::vector<std::size_t> start;  // bucket b is slots [start[b], start[b + 1]); bucket_count + 1 values

  Slot* begin(std::size_t b) const { return slots.get() + start[b]; }
  Slot* end(std::size_t b) const { return slots.get() + start[b + 1]; }
  std::size_t size() const { return start.back(); }
};

template <class Slot, class Entries>
Buckets<Slot> bucket_sort(std::size_t items, std::size_t bucket_count, int threads, std::size_t min_items_per_worker,
                          Entries&& entries) {
  // count[w][b]: worker w's entries in bucket b; then where its first one goes.
  std::vector<std::vector<std::size_t>> count(static_cast<std::size_t>(std::max(threads, 1)));
  parallel_chunks(items, threads, min_items_per_worker, [&](std::size_t begin, std::size_t end, int w) {
    std::vector<std::size_t>& c = count[static_cast<std::size_t>(w)];
    c.assign(bucket_count, 0);
    entries(begin, end, [&](auto bucket, auto&&) { ++c[static_cast<std::size_t>(bucket)]; });
  });
  Buckets<Slot> out;
  out.start.assign(bucket_count + 1, 0);
  std::size_t next = 0;
  for (std::size_t b = 0; b < bucket_count; ++b) {
    for (std::vector<std::size_t>& c : count) {
      if (c.empty()) continue;  // a worker the items did not need
      const std::size_t here = c[b];
      c[b] = next;
      next += here;
    }
    out.start[b + 1] = next;
  }
  // Default-initialised: every slot is written below, and zeroing them
  // first would be a pass over as many bytes as the fill writes.
  out.slots.reset(new Slot[next]);
  Slot* const slots = out.slots.get();
  parallel_chunks(items, threads, min_items_per_worker, [&](std::size_t begin, std::size_t end, int w) {
    std::vector<std::size_t>& fill = count[static_cast<std::size_t>(w)];
    entries(begin, end, [&](auto bucket, auto&& make_slot) { slots[fill[static_cast<std::size_t>(bucket)]++] = make_slot(); });
  });
  return out;
}

}  // namespace pam
