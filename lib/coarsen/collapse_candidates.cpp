#include "coarsen/collapse_candidates.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "coarsen/coarsen.h"
#include "core/parallel_chunks.h"
#include "simplex/simplex_geometry.h"

namespace pam::coarsen {

using simplex::TetComplex;
using simplex::TriComplex;
using simplex::dist2;

EdgeTargets::EdgeTargets(sizing::SizeField size, double min_length, const Mesh& original, std::vector<Index> to_original)
    : size_(std::move(size)), min_length_(min_length), max_ratio_(1.0 / min_length), to_original_(std::move(to_original)) {
  // The edges' nodes alone: the adjacency unique_edges builds is not used.
  original_ev2v_ = unique_edge_nodes(top_elements(original), static_cast<Index>(original.node_count()));
  const Index edge_count = static_cast<Index>(original_ev2v_.size() / 2);
  original_length_.resize(static_cast<std::size_t>(edge_count));
  first_edge_.assign(original.node_count() + 1, 0);
  for (Index e = 0; e < edge_count; ++e) ++first_edge_[static_cast<std::size_t>(original_ev2v_[2 * static_cast<std::size_t>(e)]) + 1];
  for (std::size_t n = 0; n + 1 < first_edge_.size(); ++n) first_edge_[n + 1] += first_edge_[n];
  for (Index e = 0; e < edge_count; ++e) {
    const Index a = original_ev2v_[2 * static_cast<std::size_t>(e)], b = original_ev2v_[2 * static_cast<std::size_t>(e) + 1];
    const double l = std::sqrt(dist2(original.point(a), original.point(b)));
    original_length_[static_cast<std::size_t>(e)] = l;
    // The original's own spread, against its own sizes (which the copy's
    // nodes took over).
    const double target = to_original_.empty() ? size_.target(a, b) : 0;
    if (target > 0) max_ratio_ = std::max(max_ratio_, l / target);
  }
  if (!to_original_.empty()) {
    // The copy's sizes are the original's by the node map: the spread of the
    // original edges the copy still has.
    std::vector<Index> original_to_copy(original.node_count(), kNoIndex);
    for (std::size_t n = 0; n < to_original_.size(); ++n)
      if (to_original_[n] != kNoIndex) original_to_copy[static_cast<std::size_t>(to_original_[n])] = static_cast<Index>(n);
    for (Index e = 0; e < edge_count; ++e) {
      const Index a = original_to_copy[static_cast<std::size_t>(original_ev2v_[2 * static_cast<std::size_t>(e)])];
      const Index b = original_to_copy[static_cast<std::size_t>(original_ev2v_[2 * static_cast<std::size_t>(e) + 1])];
      if (a != kNoIndex && b != kNoIndex)
        max_ratio_ = std::max(max_ratio_, original_length_[static_cast<std::size_t>(e)] / size_.target(a, b));
    }
  }
}

EdgeTargets coarsen_targets(const Mesh& mesh, const CoarsenOptions& o) {
  sizing::SizeField size = coarsen_size_field(mesh, o);
  if (!o.size_from) return EdgeTargets(std::move(size), o.min_length);
  if (!o.size_lineage) return EdgeTargets(std::move(size), o.min_length, *o.size_from);
  return EdgeTargets(std::move(size), o.min_length, *o.size_from, o.size_lineage->node_source);
}

double EdgeTargets::ratio(double length, Index a, Index b) const {
  double target = size_.target(a, b);
  if (!original_ev2v_.empty()) {
    if (!to_original_.empty()) {
      a = to_original_[static_cast<std::size_t>(a)];
      b = to_original_[static_cast<std::size_t>(b)];
    }
    const Index e = a == kNoIndex || b == kNoIndex ? kNoIndex : original_edge(a, b);
    if (e != kNoIndex) target = std::min(target, original_length_[static_cast<std::size_t>(e)]);
  }
  return length / target;
}

Index EdgeTargets::original_edge(Index a, Index b) const {
  if (a > b) std::swap(a, b);
  if (static_cast<std::size_t>(a) + 1 >= first_edge_.size()) return kNoIndex;
  for (Index e = first_edge_[static_cast<std::size_t>(a)]; e < first_edge_[static_cast<std::size_t>(a) + 1]; ++e)
    if (original_ev2v_[2 * static_cast<std::size_t>(e) + 1] == b) return e;
  return kNoIndex;
}

namespace {

void add(std::vector<ShortEdge>& out, const EdgeTargets& targets, const double* pa, const double* pb, Index a, Index b) {
  if (a > b) std::swap(a, b), std::swap(pa, pb);
  const double length = std::sqrt(dist2(pa, pb));
  double r = 0;
  if (targets.is_short(length, a, b, r)) out.push_back({r, a, b});
}

// A sorted list's repeats (the same edge from several tets) dropped.
void drop_repeats(std::vector<ShortEdge>& out) {
  out.erase(std::unique(out.begin(), out.end(), [](const ShortEdge& x, const ShortEdge& y) { return x.a == y.a && x.b == y.b; }),
            out.end());
}

void finish(std::vector<ShortEdge>& out) {
  std::sort(out.begin(), out.end());
  drop_repeats(out);
}

constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// Below these a second worker listing short edges costs more than it saves.
constexpr std::size_t kMinTetsPerWorker = 50000;
constexpr std::size_t kMinNodesPerWorker = 5000;

}  // namespace

std::vector<ShortEdge> short_edges(const TetComplex& c, const EdgeTargets& targets, std::span<const Index> around,
                                   int threads) {
  // Each worker lists the short edges of its run of tets (or of `around`)
  // on its own; the lists are then ordered and merged and the repeats
  // dropped. The order is total on distinct edges and a repeat is the same
  // edge with the same ratio (add() measures it the same way whichever tet
  // gave it), so the list does not depend on how the runs were cut.
  const std::size_t items = around.empty() ? static_cast<std::size_t>(c.tet_slots()) : around.size();
  const std::size_t per_worker = around.empty() ? kMinTetsPerWorker : kMinNodesPerWorker;
  const int workers = static_cast<int>(
      std::max<std::size_t>(1, std::min<std::size_t>(std::max(threads, 1), items / per_worker)));
  std::vector<std::vector<ShortEdge>> found(static_cast<std::size_t>(workers));
  parallel_chunks(items, workers, per_worker, [&](std::size_t begin, std::size_t end, int w) {
    std::vector<ShortEdge>& out = found[static_cast<std::size_t>(w)];
    if (around.empty()) {
      for (Index t = static_cast<Index>(begin); t < static_cast<Index>(end); ++t) {
        if (!c.alive(t)) continue;
        const Index* v = c.tet(t);
        for (const auto& e : kTetEdges) {
          // Each edge once per tet; its repeats from other tets are dropped below.
          add(out, targets, c.point(v[e[0]]), c.point(v[e[1]]), v[e[0]], v[e[1]]);
        }
      }
      return;
    }
    std::vector<Index> star;
    NodeMarks seen;  // n's neighbours measured, each once
    for (std::size_t i = begin; i < end; ++i) {
      const Index n = around[i];
      if (!c.node_alive(n) || c.node_tet[n] == kNoIndex) continue;
      c.node_star(n, star);
      seen.clear(static_cast<std::size_t>(c.node_count()));
      seen.add(n);
      for (Index t : star)
        for (int k = 0; k < 4; ++k) {
          const Index u = c.tet(t)[k];
          if (seen.add(u)) add(out, targets, c.point(n), c.point(u), n, u);
        }
    }
  });
  if (workers == 1) {
    finish(found.front());
    return std::move(found.front());
  }
  // Each list sorted on its own thread, then merged: the one sort's order.
  parallel_chunks(found.size(), workers, 1, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t w = begin; w < end; ++w) std::sort(found[w].begin(), found[w].end());
  });
  std::vector<ShortEdge> out = std::move(found.front());
  for (std::size_t w = 1; w < found.size(); ++w) {
    const std::size_t middle = out.size();
    out.insert(out.end(), found[w].begin(), found[w].end());
    std::inplace_merge(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(middle), out.end());
  }
  drop_repeats(out);
  return out;
}

std::vector<ShortEdge> short_edges(const TriComplex& c, const EdgeTargets& targets, std::span<const Index> around) {
  std::vector<ShortEdge> out;
  if (around.empty()) {
    for (Index t = 0; t < c.slots(); ++t) {
      if (!c.alive(t)) continue;
      const auto& v = c.tri(t).nodes;
      for (int k = 0; k < 3; ++k) add(out, targets, c.point(v[k]), c.point(v[(k + 1) % 3]), v[k], v[(k + 1) % 3]);
    }
  } else {
    for (Index n : around) {
      if (!c.node_alive(n)) continue;
      for (Index t : c.triangles_around(n))
        for (Index u : c.tri(t).nodes)
          if (u != n) add(out, targets, c.point(n), c.point(u), n, u);
    }
  }
  finish(out);
  return out;
}

namespace {

bool too_long(const double* p, const double* q, Index a, Index b, const EdgeTargets& targets) {
  return targets.ratio(std::sqrt(dist2(p, q)), a, b) > targets.max_ratio();
}

}  // namespace

bool makes_long_edge(const TetComplex& c, const TetCollapse& col, const EdgeTargets& targets) {
  NodeMarks scratch;
  return makes_long_edge(c, col, targets, scratch);
}

bool makes_long_edge(const TetComplex& c, const TetCollapse& col, const EdgeTargets& targets, NodeMarks& marks) {
  // Each node of the filling once (a node is in several of its tets), the
  // edge's ring (kept among it) left out.
  marks.clear(static_cast<std::size_t>(c.node_count()));
  for (Index t : col.edge_tets)
    for (int k = 0; k < 4; ++k) marks.add(c.tet(t)[k]);
  for (const simplex::NewTet& t : col.filling)
    for (Index u : t.nodes)
      if (marks.add(u) && too_long(c.point(col.kept), c.point(u), col.kept, u, targets)) return true;
  return false;
}

bool makes_long_edge(const TetComplex& c, Index kept, const double* at, std::span<const Index> neighbours,
                     const EdgeTargets& targets) {
  for (Index u : neighbours)
    if (too_long(at, c.point(u), kept, u, targets) && dist2(at, c.point(u)) > dist2(c.point(kept), c.point(u)))
      return true;
  return false;
}

bool makes_long_edge(const TriComplex& c, const TriCollapse& col, const EdgeTargets& targets) {
  std::vector<Index> ring;
  for (const auto& v : col.old_triangles)
    if (std::find(v.begin(), v.end(), col.kept) != v.end()) ring.insert(ring.end(), v.begin(), v.end());
  std::sort(ring.begin(), ring.end());
  for (const auto& t : col.filling)
    for (Index u : t.nodes)
      if (u != col.kept && !std::binary_search(ring.begin(), ring.end(), u) &&
          too_long(c.point(col.kept), c.point(u), col.kept, u, targets))
        return true;
  return false;
}

}  // namespace pam::coarsen
