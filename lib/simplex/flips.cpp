#include "simplex/flips.h"

#include <algorithm>
#include <array>
#include <deque>
#include <span>

#include "geom/predicates.h"
#include "quality/simplex_metrics.h"
#include "simplex/simplex_geometry.h"

namespace pam::simplex {

namespace {

struct Shape {
  double worst_radius_edge = 0;
  double min_dihedral = 180;
};

// tet_metrics' radius-edge and min dihedral (the same values, without the
// figures no rule reads); with_dihedral false: the radius-edge alone, as
// FlipRule::Quality reads (min_dihedral stays 180).
template <class Tets>
Shape shape_of(const TetComplex& c, const Tets& tets, bool with_dihedral = true) {
  Shape s;
  for (const auto& v : tets) {
    if (!with_dihedral) {
      s.worst_radius_edge =
          std::max(s.worst_radius_edge, tet_radius_edge_only(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])));
      continue;
    }
    const TetMetrics m = tet_radius_and_min_dihedral(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3]));
    s.worst_radius_edge = std::max(s.worst_radius_edge, m.radius_edge);
    s.min_dihedral = std::min(s.min_dihedral, m.min_dihedral);
  }
  return s;
}

std::array<Index, 4> nodes_of(const TetComplex& c, Index t) {
  const Index* v = c.tet(t);
  return {v[0], v[1], v[2], v[3]};
}

bool positive(const TetComplex& c, const std::array<Index, 4>& v) {
  return orient3d(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])) == Sign::Positive;
}

// before_tets: the live tets `before` lists, in its order; the new tets
// `after` are positive (the flips test every one with the exact orient3d
// first).
bool accept(const TetComplex& c, std::span<const Index> before_tets, std::span<const std::array<Index, 4>> before,
            std::span<const std::array<Index, 4>> after, bool not_delaunay, const FlipContext& ctx) {
  // The quality rule's own test first, the cheapest and the one that
  // refuses most (each test reads only the tets, so the order changes no
  // answer).
  if (ctx.rule == FlipRule::Quality) {
    // The new tets' worst radius-edge under the old one's, measured up to
    // the first new tet that settles it.
    double old_worst = 0;
    if (ctx.radius_edge_of) {
      for (Index t : before_tets) old_worst = std::max(old_worst, ctx.radius_edge_of(t));
    } else {
      old_worst = shape_of(c, before, false).worst_radius_edge;
    }
    const double limit = old_worst * (1 - 1e-9);
    double worst = 0;
    for (const auto& v : after) {
      worst = std::max(worst, tet_radius_edge_only_of_positive(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])));
      if (worst >= limit) return false;
    }
    if (!(worst < limit)) return false;
  }
  if (ctx.floor)
    for (const auto& v : after)
      if (!ctx.floor->admits(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3]))) return false;
  if (ctx.allows_tet)
    for (const auto& v : after)
      if (!ctx.allows_tet(v)) return false;
  if (ctx.rule == FlipRule::Delaunay) return not_delaunay;
  if (ctx.rule == FlipRule::Quality) return true;  // tested above
  const Shape b = shape_of(c, before), a = shape_of(c, after);
  return a.min_dihedral > b.min_dihedral + 1e-9 &&
         a.worst_radius_edge <= std::max(ctx.radius_edge_bound, b.worst_radius_edge);
}

bool apply(TetComplex& c, std::span<const Index> old_tets, std::span<const std::array<Index, 4>> after, Ref ref,
           Index origin, FlipContext& ctx) {
  std::vector<NewTet>& nt = ctx.new_tets;
  nt.clear();
  for (const auto& v : after) nt.push_back({v, ref, origin});
  ctx.created.clear();
  return c.replace(old_tets, nt, {}, {}, &ctx.created);
}

}  // namespace

bool try_flip32(TetComplex& c, Index t, int i, int j, FlipContext& ctx);

bool try_flip23(TetComplex& c, Index t, int k, FlipContext& ctx) {
  if (!c.alive(t) || c.face_constrained(t, k)) return false;
  const Index n = c.neighbor(t, k);
  if (n == kNoIndex || c.tet_refs[n] != c.tet_refs[t]) return false;
  const auto tv = nodes_of(c, t);
  const auto nv = nodes_of(c, n);
  const Index d = tv[k];
  Index e = kNoIndex;
  for (Index x : nv)
    if (std::find(tv.begin(), tv.end(), x) == tv.end()) e = x;
  if (e == kNoIndex) return false;
  // Only the Delaunay rule reads the insphere test.
  const bool not_delaunay =
      ctx.rule == FlipRule::Delaunay &&
      insphere(c.point(tv[0]), c.point(tv[1]), c.point(tv[2]), c.point(tv[3]), c.point(e)) == Sign::Positive;
  // In step 1 a Delaunay face is left alone: only faces that are not locally
  // Delaunay are flipped, which is what guarantees the flipping ends.
  if (ctx.rule == FlipRule::Delaunay && !not_delaunay) return false;
  // At most three new tets: fixed arrays, not vectors (a flip is tried on
  // every face of every tet a pass made, and most are refused).
  std::array<std::array<Index, 4>, 3> after;
  std::size_t made = 0;
  int reflex = -1;
  for (int i = 0; i < 4; ++i) {
    if (i == k) continue;
    auto v = tv;
    v[i] = e;
    if (!positive(c, v)) {
      if (reflex >= 0) return false;
      reflex = i;
      continue;
    }
    after[made++] = v;
  }
  if (reflex >= 0) {
    // Segment de passes beside the face, across the edge of the face that
    // misses tv[reflex]: with three tets around that edge, the 3-2 flip of
    // it removes the face instead (Joe's flip algorithm).
    if (ctx.rule != FlipRule::Delaunay) return false;
    int i = -1, j = -1;
    for (int s = 0; s < 4; ++s)
      if (s != k && s != reflex) (i < 0 ? i : j) = s;
    return try_flip32(c, t, i, j, ctx);
  }
  if (c.edge_constrained(d, e)) return false;
  const Index olds[2] = {t, n};
  const std::array<std::array<Index, 4>, 2> before{tv, nv};
  const std::span<const std::array<Index, 4>> new_tets(after.data(), made);
  if (!accept(c, olds, before, new_tets, not_delaunay, ctx)) return false;
  if (!apply(c, olds, new_tets, c.tet_refs[t], c.tet_origin[t], ctx)) return false;
  ++ctx.counts.flip23;
  return true;
}

bool try_flip32(TetComplex& c, Index t, int i, int j, FlipContext& ctx) {
  if (!c.alive(t)) return false;
  const Index a = c.tet(t)[i], b = c.tet(t)[j];
  if (c.edge_constrained(a, b)) return false;
  std::vector<Index>& star = ctx.edge_star;
  c.edge_star(a, b, t, false, star, 3);
  if (star.size() != 3) return false;
  // The ring must close inside the region: each star tet's two faces around
  // the edge lead to other star tets through free faces.
  std::array<Index, 3> ring{};
  int r = 0;
  for (Index s : star) {
    if (c.tet_refs[s] != c.tet_refs[t]) return false;
    const int sa = c.slot_of(s, a), sb = c.slot_of(s, b);
    for (int k = 0; k < 4; ++k) {
      if (k == sa || k == sb) continue;
      const Index n = c.neighbor(s, k);
      if (n == kNoIndex || c.face_constrained(s, k) || std::find(star.begin(), star.end(), n) == star.end())
        return false;
    }
    for (int k = 0; k < 4; ++k) {
      const Index x = c.tet(s)[k];
      if (x != a && x != b && std::find(ring.begin(), ring.begin() + r, x) == ring.begin() + r) {
        if (r == 3) return false;
        ring[r++] = x;
      }
    }
  }
  if (r != 3) return false;
  // The two new tets share the ring's triangle, with a and b on either
  // side of it. With both on one side (a ring that does not go round the
  // segment ab, which positive star tets allow) each new tet can still be
  // turned positive, but they overlap: the mesh folds, and later flips
  // there made duplicate tets (booster stretched 3x, in sliver removal).
  std::array<Index, 4> ta{ring[0], ring[1], ring[2], a}, tb{ring[0], ring[1], ring[2], b};
  const Sign sa = orient3d(c.point(ring[0]), c.point(ring[1]), c.point(ring[2]), c.point(a));
  const Sign sb = orient3d(c.point(ring[0]), c.point(ring[1]), c.point(ring[2]), c.point(b));
  if (sa == Sign::Zero || sb == Sign::Zero || sa == sb) return false;
  if (sa != Sign::Positive) std::swap(ta[0], ta[1]);
  if (sb != Sign::Positive) std::swap(tb[0], tb[1]);
  const std::array<std::array<Index, 4>, 3> before{nodes_of(c, star[0]), nodes_of(c, star[1]), nodes_of(c, star[2])};
  const std::array<std::array<Index, 4>, 2> after{ta, tb};
  if (!accept(c, star, before, after, true, ctx)) return false;
  if (!apply(c, star, after, c.tet_refs[t], c.tet_origin[t], ctx)) return false;
  ++ctx.counts.flip32;
  return true;
}

bool try_edge_removal(TetComplex& c, Index t, int i, int j, FlipContext& ctx) {
  if (ctx.rule != FlipRule::Dihedral || !c.alive(t)) return false;
  const Index a = c.tet(t)[i], b = c.tet(t)[j];
  if (c.edge_constrained(a, b)) return false;
  std::vector<Index>& star = ctx.edge_star;
  c.edge_star(a, b, t, false, star);
  const int n = static_cast<int>(star.size());
  if (n < 4 || n > kMaxEdgeRemovalRing) return false;
  // The ring must close inside the region (as for 3-2), and each star tet
  // gives the two ring nodes it spans.
  std::array<std::array<Index, 2>, kMaxEdgeRemovalRing> span{};
  for (int s = 0; s < n; ++s) {
    const Index st = star[static_cast<std::size_t>(s)];
    if (c.tet_refs[st] != c.tet_refs[t]) return false;
    const int sa = c.slot_of(st, a), sb = c.slot_of(st, b);
    int r = 0;
    for (int k = 0; k < 4; ++k) {
      if (k == sa || k == sb) continue;
      const Index nb = c.neighbor(st, k);
      if (nb == kNoIndex || c.face_constrained(st, k) || std::find(star.begin(), star.end(), nb) == star.end())
        return false;
      span[static_cast<std::size_t>(s)][static_cast<std::size_t>(r++)] = c.tet(st)[k];
    }
  }
  // The ring in order around the edge: each node is shared by the spans of
  // two star tets.
  std::array<Index, kMaxEdgeRemovalRing> ring{};
  ring[0] = span[0][0];
  ring[1] = span[0][1];
  int prev = 0;
  for (int k = 2; k < n; ++k) {
    int next = -1;
    for (int s = 0; s < n && next < 0; ++s)
      if (s != prev && (span[static_cast<std::size_t>(s)][0] == ring[static_cast<std::size_t>(k - 1)] ||
                        span[static_cast<std::size_t>(s)][1] == ring[static_cast<std::size_t>(k - 1)]))
        next = s;
    if (next < 0) return false;
    const auto& sp = span[static_cast<std::size_t>(next)];
    ring[static_cast<std::size_t>(k)] = sp[0] == ring[static_cast<std::size_t>(k - 1)] ? sp[1] : sp[0];
    prev = next;
  }
  for (int k = 0; k < n; ++k)
    for (int m = k + 1; m < n; ++m)
      if (ring[static_cast<std::size_t>(k)] == ring[static_cast<std::size_t>(m)]) return false;
  // Orient the ring so that orient3d(a, b, r_k, r_k+1) is negative for every
  // consecutive pair (each is a star tet, so none is zero); then a triangle
  // (r_p, r_q, r_r), p < q < r, has a on its positive side and b on its
  // negative side when the new tets are valid.
  const auto pt = [&](int k) { return c.point(ring[static_cast<std::size_t>(k)]); };
  if (orient3d(c.point(a), c.point(b), pt(0), pt(1)) == Sign::Positive) std::reverse(ring.begin() + 1, ring.begin() + n);
  for (int k = 0; k < n; ++k)
    if (orient3d(c.point(a), c.point(b), pt(k), pt((k + 1) % n)) != Sign::Negative) return false;

  std::vector<std::array<Index, 4>> before;
  for (Index st : star) before.push_back(nodes_of(c, st));
  const Shape old = shape_of(c, before);
  const double cap = std::max(ctx.radius_edge_bound, old.worst_radius_edge);
  // The worst min dihedral of the two tets over ring triangle (p, q, r),
  // -1 when one is not valid, fails the floor or exceeds the cap.
  double tri[kMaxEdgeRemovalRing][kMaxEdgeRemovalRing][kMaxEdgeRemovalRing];
  for (int p = 0; p < n; ++p)
    for (int q = p + 1; q < n; ++q)
      for (int r = q + 1; r < n; ++r) {
        double& v = tri[p][q][r];
        v = -1;
        if (orient3d(pt(p), pt(q), pt(r), c.point(a)) != Sign::Positive ||
            orient3d(pt(p), pt(q), pt(r), c.point(b)) != Sign::Negative)
          continue;
        const TetMetrics ma = tet_metrics(pt(p), pt(q), pt(r), c.point(a));
        const TetMetrics mb = tet_metrics(pt(q), pt(p), pt(r), c.point(b));
        if (ma.radius_edge > cap || mb.radius_edge > cap) continue;
        if (ctx.floor && (!ctx.floor->admits(ma) || !ctx.floor->admits(mb))) continue;
        if (ctx.allows_tet && (!ctx.allows_tet({ring[static_cast<std::size_t>(p)], ring[static_cast<std::size_t>(q)],
                                                ring[static_cast<std::size_t>(r)], a}) ||
                               !ctx.allows_tet({ring[static_cast<std::size_t>(q)], ring[static_cast<std::size_t>(p)],
                                                ring[static_cast<std::size_t>(r)], b})))
          continue;
        v = std::min(ma.min_dihedral, mb.min_dihedral);
      }
  // best[p][r]: the best worst min dihedral over triangulations of the ring
  // polygon p..r (closed by the segment p-r); split[p][r] the apex on p-r.
  double best[kMaxEdgeRemovalRing][kMaxEdgeRemovalRing];
  int split[kMaxEdgeRemovalRing][kMaxEdgeRemovalRing];
  for (int p = 0; p + 1 < n; ++p) best[p][p + 1] = 180;
  for (int len = 2; len < n; ++len)
    for (int p = 0; p + len < n; ++p) {
      const int r = p + len;
      best[p][r] = -1;
      split[p][r] = -1;
      for (int q = p + 1; q < r; ++q) {
        const double v = std::min({best[p][q], best[q][r], tri[p][q][r]});
        if (v > best[p][r]) {
          best[p][r] = v;
          split[p][r] = q;
        }
      }
    }
  if (!(best[0][n - 1] > old.min_dihedral + 1e-9)) return false;
  std::vector<std::array<Index, 4>> after;
  std::vector<std::array<int, 2>> ranges_to_split{{0, n - 1}};
  while (!ranges_to_split.empty()) {
    const auto [p, r] = ranges_to_split.back();
    ranges_to_split.pop_back();
    if (r - p < 2) continue;
    const int q = split[p][r];
    const Index np = ring[static_cast<std::size_t>(p)], nq = ring[static_cast<std::size_t>(q)],
                nr = ring[static_cast<std::size_t>(r)];
    after.push_back({np, nq, nr, a});
    after.push_back({nq, np, nr, b});
    ranges_to_split.push_back({p, q});
    ranges_to_split.push_back({q, r});
  }
  if (!apply(c, star, after, c.tet_refs[t], c.tet_origin[t], ctx)) return false;
  ++ctx.counts.edge_removal;
  return true;
}

bool try_flips_of(TetComplex& c, Index t, FlipContext& ctx) {
  for (int k = 0; k < 4; ++k)
    if (try_flip23(c, t, k, ctx)) return true;
  // Delaunay flipping reaches its 3-2 flips through reflex faces (above).
  if (ctx.rule == FlipRule::Delaunay) return false;
  static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (const auto& e : kEdges)
    if (try_flip32(c, t, e[0], e[1], ctx)) return true;
  for (const auto& e : kEdges)
    if (try_edge_removal(c, t, e[0], e[1], ctx)) return true;
  return false;
}

std::int64_t flip_until_stable(TetComplex& c, std::vector<Index> start, FlipContext& ctx, std::int64_t max_flips,
                               bool cascade) {
  std::deque<Index> work;
  if (start.empty()) {
    for (Index t = 0; t < c.tet_slots(); ++t)
      if (c.alive(t)) work.push_back(t);
  } else {
    work.assign(start.begin(), start.end());
  }
  std::int64_t done = 0;
  while (!work.empty() && done < max_flips) {
    const Index t = work.front();
    work.pop_front();
    if (!c.alive(t)) continue;
    if (try_flips_of(c, t, ctx)) {
      ++done;
      if (cascade)
        for (Index n : ctx.created) work.push_back(n);
    }
  }
  return done;
}

}  // namespace pam::simplex
