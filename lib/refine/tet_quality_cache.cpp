#include "refine/tet_quality_cache.h"

namespace pam::refine {

namespace {

TetFigures measure(const TetComplex& c, Index t) {
  const Index* v = c.tet(t);
  return TetFigures::of(tet_metrics(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])));
}

}  // namespace

TetQualityCache::TetQualityCache(const TetComplex& c) : c_(c), input_tets_(c.input_tets) {
  const Index n = c.tet_slots();
  q_.resize(static_cast<std::size_t>(n));
  known_.resize(static_cast<std::size_t>(n));
  for (Index t = 0; t < n; ++t) {
    if (!c.alive(t)) continue;
    q_[t] = measure(c, t);
    known_[t] = 1;
  }
}

const TetFigures& TetQualityCache::at(Index t) {
  if (static_cast<std::size_t>(t) >= q_.size()) {
    // Grow geometrically: new slots arrive a few at a time.
    const std::size_t want = std::max<std::size_t>(static_cast<std::size_t>(c_.tet_slots()), q_.size() + q_.size() / 8);
    q_.resize(want);
    known_.resize(want, 0);
  }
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

void TetBlockQuality::add(const TetFigures& q, Ref ref) {
  known = true;
  if (q.validity == Validity::Inverted) ++inverted;
  if (q.validity == Validity::Degenerate) ++degenerate;
  radius_edge.push_back(q.radius_edge);
  min_dihedral.push_back(q.min_dihedral);
  max_dihedral.push_back(q.max_dihedral);
  mean_ratio.push_back(q.mean_ratio);
  scaled_jacobian.push_back(q.scaled_jacobian);
  volume_by_ref[ref] += q.volume;
}

}  // namespace pam::refine
