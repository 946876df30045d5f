#include "simplex/tet_quality_cache.h"

#include <algorithm>
#include <utility>

#include "core/parallel_chunks.h"

namespace pam::simplex {

namespace {

// Fewer tets than this per thread are not worth starting one for.
constexpr std::size_t kMinTetsPerThread = 4096;

TetFigures measure(const TetComplex& c, Index t) {
  const Index* v = c.tet(t);
  return TetFigures::of(tet_metrics(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])));
}

}  // namespace

TetQualityCache::TetQualityCache(const TetComplex& c, int threads) : c_(c), input_tets_(c.input_tets) {
  const std::size_t n = static_cast<std::size_t>(c.tet_slots());
  // Room for the tets refinement adds, without a copy of the whole array.
  q_.reserve(n + n / 8 + 1024);
  known_.reserve(n + n / 8 + 1024);
  q_.resize(n);
  known_.resize(n);
  // A large share of refine's time on big meshes (docs/refine.md); each
  // tet's figures go to its own slot.
  parallel_chunks(n, threads, kMinTetsPerThread, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t t = begin; t < end; ++t) {
      const bool live = c.alive(static_cast<Index>(t));
      q_[t] = live ? measure(c, static_cast<Index>(t)) : TetFigures{};
      known_[t] = live ? 1 : 0;
    }
  });
}

void TetQualityCache::grow() {
  // Geometrically: new slots arrive a few at a time.
  const std::size_t want = std::max<std::size_t>(static_cast<std::size_t>(c_.tet_slots()), q_.size() + q_.size() / 8);
  q_.resize(want);
  known_.resize(want, 0);
}

void TetQualityCache::set(Index t, const TetMetrics& m) {
  if (static_cast<std::size_t>(t) >= q_.size()) grow();
  q_[t] = TetFigures::of(m);
  known_[t] = 1;
}

const TetFigures& TetQualityCache::at(Index t) {
  if (static_cast<std::size_t>(t) >= q_.size()) grow();
  if (!known_[t]) {
    q_[t] = measure(c_, t);
    known_[t] = 1;
  }
  return q_[t];
}

void TetQualityCache::forget(Index t) {
  if (static_cast<std::size_t>(t) >= q_.size() || !known_[t]) return;
  if (t < input_tets_) input_before_move_.try_emplace(t, q_[t]);
  known_[t] = 0;
}

const TetFigures& TetQualityCache::input(Index t) const {
  const auto it = input_before_move_.find(t);
  return it != input_before_move_.end() ? it->second : q_[t];
}

TetBlockQualityBuilder::TetBlockQualityBuilder(std::size_t count) { reserve(count); }

void TetBlockQualityBuilder::reserve(std::size_t count) {
  for (std::vector<double>& c : columns_) c.reserve(count);
}

void TetBlockQualityBuilder::add(const TetFigures& q, Ref ref) {
  ++out_.count;
  if (q.validity == Validity::Inverted) ++out_.inverted;
  if (q.validity == Validity::Degenerate) ++out_.degenerate;
  columns_[0].push_back(q.radius_edge);
  columns_[1].push_back(q.min_dihedral);
  columns_[2].push_back(q.max_dihedral);
  columns_[3].push_back(q.mean_ratio);
  columns_[4].push_back(q.scaled_jacobian);
  // Runs of one ref are the rule: look the ref up only when it changes.
  if (!last_volume_ || ref != last_ref_) {
    last_volume_ = &out_.volume_by_ref[ref];
    last_ref_ = ref;
  }
  *last_volume_ += q.volume;
}

namespace {

// stats() of lib/quality, the same numbers (min/max first found, the sum in
// element order, the same nth_element on the same sequence for the median),
// reordering the column in place instead of copying it.
Stats summarise(std::vector<double>& v) {
  Stats s;
  s.count = v.size();
  if (v.empty()) return s;
  s.min = s.max = v[0];
  double sum = 0;
  for (double x : v) {
    if (x < s.min) s.min = x;
    if (x > s.max) s.max = x;
    sum += x;
  }
  s.mean = sum / static_cast<double>(v.size());
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  s.median = v[mid];
  if (v.size() % 2 == 0) {
    const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
    s.median = 0.5 * (lower + s.median);
  }
  return s;
}

}  // namespace

TetBlockQuality TetBlockQualityBuilder::finish(int threads) {
  Stats* targets[5] = {&out_.radius_edge, &out_.min_dihedral, &out_.max_dihedral, &out_.mean_ratio,
                       &out_.scaled_jacobian};
  // A median is a selection over a million values at 1M tets: one metric per task.
  parallel_chunks(5, threads, 1, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t k = begin; k < end; ++k) {
      *targets[k] = summarise(columns_[k]);
      columns_[k].clear();  // the memory serves the next block
    }
  });
  out_.known = true;
  TetBlockQuality done = std::move(out_);
  out_ = TetBlockQuality{};
  last_volume_ = nullptr;
  return done;
}

}  // namespace pam::simplex
