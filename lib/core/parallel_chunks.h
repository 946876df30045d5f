#pragma once
// Runs fn(begin, end, worker) on up to `threads` contiguous chunks of
// [0, count) at once: worker 0 on the calling thread, the others on
// std::threads, all joined before returning. Each worker gets at least
// `min_per_worker` items (a short range is not worth starting threads for).
// The partition depends only on the arguments, so a caller whose chunks do
// not touch each other's data gets the same result for any thread count. An
// exception thrown by a chunk is rethrown here (the first one, by worker
// order) after every thread has finished.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace pam {

template <class Fn>
void parallel_chunks(std::size_t count, int threads, std::size_t min_per_worker, Fn&& fn) {
  const std::size_t most = count / std::max<std::size_t>(min_per_worker, 1);
  const std::size_t workers = std::max<std::size_t>(1, std::min(static_cast<std::size_t>(std::max(threads, 1)), most));
  if (workers <= 1) {
    if (count > 0) fn(std::size_t{0}, count, 0);
    return;
  }
  std::vector<std::exception_ptr> errors(workers);
  auto run = [&](std::size_t w) {
    const std::size_t begin = count * w / workers, end = count * (w + 1) / workers;
    try {
      fn(begin, end, static_cast<int>(w));
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(run, w);
  run(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace pam
