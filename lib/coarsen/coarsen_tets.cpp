#include "coarsen/coarsen_tets.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <unordered_map>

#include "coarsen/collapse_candidates.h"
#include "coarsen/collapse_qualities.h"
#include "coarsen/collapse_relocation.h"
#include "coarsen/collapse_rules.h"
#include "coarsen/collapse_topology.h"
#include "coarsen/node_marks.h"
#include "geom/predicates.h"
#include "geom/vec3.h"
#include "quality/simplex_metrics.h"
#include "simplex/flips.h"
#include "simplex/quality_floor.h"
#include "simplex/star_figures.h"
#include "simplex/tet_complex.h"

namespace pam::coarsen {

using simplex::FlipContext;
using simplex::FlipRule;
using simplex::StarFigures;
using simplex::TetComplex;
using simplex::flip_until_stable;

namespace {

// The tets' figures through `cache` (the same values tet_radius_and_min_dihedral
// gives; the passes read them again from it).
CoarsenQuality measure(const TetComplex& c, const QualityBounds& b, std::map<Ref, long double>* volumes,
                       TetFiguresCache& cache) {
  CoarsenQuality q;
  for (Index t = 0; t < c.tet_slots(); ++t) {
    if (!c.alive(t)) continue;
    const Index* v = c.tet(t);
    const double *p0 = c.point(v[0]), *p1 = c.point(v[1]), *p2 = c.point(v[2]), *p3 = c.point(v[3]);
    ++q.elements;
    const TetFiguresCache::Figures& m = cache.of(c, t);
    if (!m.positive) ++q.inverted;
    q.worst_radius_edge = std::max(q.worst_radius_edge, m.radius_edge);
    q.min_dihedral = std::min(q.min_dihedral, m.min_dihedral);
    if (m.radius_edge > b.radius_edge) ++q.over_radius_edge;
    if (m.min_dihedral < b.min_dihedral) ++q.under_min_dihedral;
    if (!volumes) continue;
    if (m.positive) {
      // tet_metrics' volume of a positive tet, as it computes it, without its other figures.
      const Vec3 a = to_vec3(p0);
      (*volumes)[c.tet_refs[t]] += 1.0 * (std::fabs(det3(to_vec3(p1) - a, to_vec3(p2) - a, to_vec3(p3) - a)) / 6.0);
    } else {
      (*volumes)[c.tet_refs[t]] += tet_metrics(p0, p1, p2, p3).volume;
    }
  }
  for (Index s = 0; s < static_cast<Index>(c.triangles.size()); ++s)
    if (c.triangles[s].alive)
      q.worst_triangle_radius_edge = std::max(q.worst_triangle_radius_edge, cache.triangle_radius_edge(c, s));
  return q;
}

// One direction of a candidate, evaluated.
struct Attempt {
  bool edge = true;  // false: the two nodes are no longer joined (an earlier collapse); nothing is counted
  Rejection why = Rejection::None;
  TetCollapse col;
  CavityFigures after;
  // A relocated collapse: the survivor goes to `to` (collapse_relocation.h),
  // and the nodes of its own tets are touched too.
  bool relocated = false;
  std::array<double, 3> to{};
  std::vector<Index> kept_neighbours;
  // The new tets' figures as the cache would measure them: the filling's
  // (and, relocated, then those of kept_tets, the survivor's own tets at
  // `to`), remembered for the tets the collapse makes.
  std::vector<TetFiguresCache::Figures> figures;
  std::vector<Index> kept_tets;
  // The filling's tet that refused the collapse onto the end (inverted or
  // past the limits; the filling's size: none), which the relocated
  // attempt tests first.
  std::size_t refused_tet = 0;
  // The nodes of the tet that refused this direction when the candidate was
  // last evaluated (kNoIndex: none known): tested first again.
  std::array<Index, 4> hint{kNoIndex, kNoIndex, kNoIndex, kNoIndex};
};

class TetCoarsener {
 public:
  TetCoarsener(TetComplex& c, const NodeClasses& classes, const EdgeTargets& targets, const QualityBounds& bounds,
               const CavityFigures& mesh, CoarsenStats& stats, std::vector<Index>& merged_into,
               const MeshModel* model, bool relocate, TetFiguresCache& figures)
      : c_(c), classes_(classes), targets_(targets), bounds_(bounds), mesh_(mesh), stats_(stats),
        merged_into_(merged_into), model_(model), relocate_(relocate), tet_figures_(figures),
        stars_(static_cast<std::size_t>(c.node_count())),
        star_epoch_(static_cast<std::size_t>(c.node_count()), kNoEpoch),
        changed_at_(static_cast<std::size_t>(c.node_count()), 0) {}

  // Tries removed -> kept; the attempt says why not.
  void evaluate(Index removed, Index kept, Attempt& at) {
    at.why = Rejection::None;
    at.relocated = false;
    at.refused_tet = static_cast<std::size_t>(-1);
    // The rules first: a vertex never moves, and the others need only the
    // edge's tets, so most refusals cost no collapse.
    if (classes_.entity[static_cast<std::size_t>(removed)].dim == 0) {
      at.edge = true;
      at.why = Rejection::Vertex;
      return;
    }
    at.edge = tet_collapse_star(c_, removed, kept, star_of(removed), at.col);
    if (!at.edge) return;
    // The edge's entity does not depend on the direction either.
    if (!edge_known_) {
      edge_ = edge_entity(c_, removed, kept, at.col.edge_tets);
      edge_known_ = true;
    }
    const EntityKey edge = edge_;
    at.why = check_collapse_class(classes_.entity[static_cast<std::size_t>(removed)],
                                  classes_.entity[static_cast<std::size_t>(kept)], edge);
    if (at.why != Rejection::None) return;
    tet_collapse_filling(c_, at.col);
    for (const simplex::NewTet& t : at.col.filling)
      if (exposes_boundary_entity(classes_, t.nodes)) {
        at.why = Rejection::Exposure;
        return;
      }
    // A face or volume node has no constrained segment: the classification
    // puts every segment's ends on model edges or vertices, and a collapse
    // moves segments only onto a node already on one (rule (b)).
    const bool without_segments = classes_.entity[static_cast<std::size_t>(removed)].dim >= 2;
    tet_collapse_pieces(c_, at.col, without_segments);
    if (tets_link_ < 0) tets_link_ = link_check_.holds(c_, removed, kept, star_of(removed), star_of(kept)) ? 1 : 0;
    if (tets_link_ == 0 || !tet_link_condition_constrained(c_, at.col, star_of(kept), without_segments)) {
      at.why = Rejection::Link;
      return;
    }
    if (makes_long_edge(c_, at.col, targets_, marks_)) {
      at.why = Rejection::LongEdge;
      return;
    }
    // The tet that refused last time, where the filling has it again: its
    // orientation and figures are tested before the others' (the same
    // answers: every one must pass).
    std::size_t hinted = static_cast<std::size_t>(-1);
    if (at.hint[0] != kNoIndex)
      for (std::size_t i = 0; i < at.col.filling.size() && hinted == static_cast<std::size_t>(-1); ++i)
        if (at.col.filling[i].nodes == at.hint) hinted = i;
    if (hinted != static_cast<std::size_t>(-1)) {
      const auto& v = at.col.filling[hinted].nodes;
      if (orient3d(c_.point(v[0]), c_.point(v[1]), c_.point(v[2]), c_.point(v[3])) != Sign::Positive) {
        at.refused_tet = hinted;
        at.why = Rejection::Inverted;
        try_relocated(at);
        return;
      }
    }
    if (!filling_positive(c_, at.col, &at.refused_tet)) {
      at.why = Rejection::Inverted;
      try_relocated(at);
      return;
    }
    // The old cavity's figures first: measuring the new elements stops at
    // the first one past what the rule allows.
    const CavityFigures before = figures_before(c_, at.col, tet_figures_);
    const CavityFigures limits = improving ? improves_limits(before, bounds_) : admits_limits(before, bounds_, mesh_);
    if (!figures_after_within(c_, at.col, limits, at.after, &at.figures, &at.refused_tet, hinted) ||
        (improving ? !improves(before, at.after, bounds_) : !admits(before, at.after, bounds_, mesh_)))
      at.why = Rejection::Quality;
    if (at.why == Rejection::Quality) try_relocated(at);
  }

  // Where the collapse onto the end failed on the new elements alone, the
  // same collapse onto the edge's midpoint; at.why stays as it was when
  // that fails too.
  void try_relocated(Attempt& at) {
    // Settled by the other direction: its tets failed, and these are the
    // same tets, the survivor at the same point, against the same limits
    // (tets_after_within), so they fail again; or it succeeded, and this
    // direction's relocated collapse, with the same tets' figures, would
    // not be the better one (collapse() keeps the first on a tie).
    if (!relocate_ || relocation_settled_) return;
    // The midpoint and its projection do not depend on the direction: the
    // candidate's second direction takes the first's.
    if (!relocation_known_) {
      relocation_ = relocation_point(c_, classes_, model_, at.col.removed, at.col.kept);
      relocation_known_ = true;
    }
    const std::optional<std::array<double, 3>>& to = relocation_;
    if (!to) return;
    kept_star(c_, at.col, star_of(at.col.kept), kept_star_);
    if (makes_long_edge(c_, at.col.kept, to->data(), kept_star_.neighbours, targets_)) return;
    // As evaluate's figures: the old cavity's first, then the new one's,
    // stopping at the first element past what the rule allows.
    const CavityFigures before = figures_before(c_, at.col, kept_star_, tet_figures_);
    const CavityFigures limits = improving ? improves_limits(before, bounds_) : admits_limits(before, bounds_, mesh_);
    CavityFigures after;
    if (!tets_after_within(c_, at.col, kept_star_, *to, limits, after, &relocated_figures_, at.refused_tet)) {
      relocation_settled_ = true;
      return;
    }
    if (!triangles_after_within(c_, at.col, kept_star_, *to, limits, after)) return;
    if (improving ? !improves(before, after, bounds_) : !admits(before, after, bounds_, mesh_)) return;
    relocation_settled_ = true;
    at.why = Rejection::None;
    at.after = after;
    at.relocated = true;
    at.to = *to;
    at.kept_neighbours = kept_star_.neighbours;
    at.figures.swap(relocated_figures_);
    at.kept_tets = kept_star_.tets;
  }

  // When set, a collapse must make its cavity better where it fails the
  // bounds (the quality pass), not merely keep within them.
  bool improving = false;

  // A live tet's figures, measured once while none of its nodes moves (a
  // relocated collapse forgets those of the survivor's tets).
  const TetFiguresCache::Figures& tet_figures(Index t) { return tet_figures_.of(c_, t); }

  // The stars of `nodes` changed outside collapse() (flips): their
  // candidates are evaluated again.
  void stars_changed(std::span<const Index> nodes) {
    ++epoch_;
    for (Index n : nodes) changed_at_[static_cast<std::size_t>(n)] = epoch_;
  }

  // Collapses the edge in its better direction; false, counting why, when
  // neither passes. touched gets the nodes whose star changed.
  //
  // A refusal depends only on the two nodes' stars (their tets, the
  // constrained pieces on their faces) and on their nodes' positions, which
  // only a relocated collapse moves (it marks every node of the survivor's
  // tets changed): while neither star has changed since, the same candidate is
  // refused again for the same reason, so it is counted again without being
  // evaluated (the report counts attempts).
  bool collapse(Index a, Index b, std::vector<Index>& touched, std::vector<Index>& created) {
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
                              static_cast<std::uint32_t>(b);
    const auto known = refusals_.find(key);
    if (known != refusals_.end() && known->second.improving == improving &&
        changed_at_[static_cast<std::size_t>(a)] <= known->second.epoch &&
        changed_at_[static_cast<std::size_t>(b)] <= known->second.epoch) {
      if (known->second.counted) ++stats_.rejected[static_cast<int>(known->second.why)];
      return false;
    }
    const std::array<Index, 4> none{kNoIndex, kNoIndex, kNoIndex, kNoIndex};
    first_.hint = known != refusals_.end() ? known->second.first_tet : none;
    second_.hint = known != refusals_.end() ? known->second.second_tet : none;
    const auto refuse = [&](bool counted, Rejection why) {
      if (counted) ++stats_.rejected[static_cast<int>(why)];
      refusals_[key] = Refusal{epoch_, why, counted, improving, refused_nodes(first_), refused_nodes(second_)};
      return false;
    };
    tets_link_ = -1;
    relocation_known_ = false;
    relocation_settled_ = false;
    edge_known_ = false;
    evaluate(a, b, first_);
    if (!first_.edge) {
      second_.edge = false;  // not evaluated: no hint of it to keep
      return refuse(false, Rejection::None);
    }
    evaluate(b, a, second_);
    Attempt* best = nullptr;
    if (first_.why == Rejection::None && second_.why == Rejection::None) {
      const auto better = [](const CavityFigures& x, const CavityFigures& y) {
        if (x.min_dihedral != y.min_dihedral) return x.min_dihedral > y.min_dihedral;
        return x.worst_radius_edge < y.worst_radius_edge;
      };
      best = better(second_.after, first_.after) ? &second_ : &first_;
    } else if (first_.why == Rejection::None) {
      best = &first_;
    } else if (second_.why == Rejection::None) {
      best = &second_;
    }
    if (!best) return refuse(true, std::max(first_.why, second_.why));
    const TetCollapse& col = best->col;
    const std::size_t before = created.size();
    if (!c_.remove_node(col.removed, col.star, col.filling, col.new_triangles, col.old_triangles, col.new_edges,
                        &created)) {
      // The pieces did not fit the tets around the cavity, which are not in
      // the two stars: not remembered.
      created.resize(before);
      ++stats_.rejected[static_cast<int>(Rejection::Link)];
      return false;
    }
    ++epoch_;
    for (Index t : col.star)
      for (int k = 0; k < 4; ++k) changed_at_[static_cast<std::size_t>(c_.tet(t)[k])] = epoch_;
    ++stats_.collapses_by_dim[static_cast<std::size_t>(classes_.entity[static_cast<std::size_t>(col.removed)].dim)];
    merged_into_[static_cast<std::size_t>(col.removed)] = col.kept;
    if (best->relocated) {
      std::copy(best->to.begin(), best->to.end(), c_.coords.begin() + 3 * static_cast<std::ptrdiff_t>(col.kept));
      ++stats_.relocated_collapses;
      // Every tet at the survivor changed shape: their figures are measured
      // again, and every candidate at one of their nodes evaluated again.
      c_.node_star(col.kept, moved_star_);
      for (Index t : moved_star_) {
        tet_figures_.forget(t);
        for (int k = 0; k < 4; ++k)
          if (const Index tri = c_.face_triangle(t, k); tri != kNoIndex) tet_figures_.forget_triangle(tri);
        for (int k = 0; k < 4; ++k) changed_at_[static_cast<std::size_t>(c_.tet(t)[k])] = epoch_;
      }
      touched.insert(touched.end(), best->kept_neighbours.begin(), best->kept_neighbours.end());
      // The survivor's own tets at their new shape, as measured (moved_star_
      // holds them and the tets just made).
      for (std::size_t i = 0; i < best->kept_tets.size(); ++i)
        tet_figures_.remember(best->kept_tets[i], best->figures[col.filling.size() + i]);
    }
    // The tets just made, in the filling's order, as measured.
    for (std::size_t i = 0; i < col.filling.size(); ++i) tet_figures_.remember(created[before + i], best->figures[i]);
    for (Index t : col.star)
      for (int k = 0; k < 4; ++k) {
        const Index u = c_.tet(t)[k];
        if (u != col.removed) touched.push_back(u);
      }
    return true;
  }

 private:
  TetComplex& c_;
  const NodeClasses& classes_;
  const EdgeTargets& targets_;
  const QualityBounds& bounds_;
  const CavityFigures& mesh_;
  CoarsenStats& stats_;
  std::vector<Index>& merged_into_;
  const MeshModel* model_;
  bool relocate_;
  Attempt first_, second_;
  KeptStar kept_star_;
  std::vector<TetFiguresCache::Figures> relocated_figures_;
  NodeMarks marks_;
  std::vector<Index> moved_star_;
  TetFiguresCache& tet_figures_;  // valid while no node moves (smooth_touched forgets what it moves)
  // What the two directions of the candidate being evaluated share: the
  // link condition on the tets, which does not depend on the direction (-1
  // not known yet, 0 fails, 1 holds).
  int tets_link_ = -1;
  TetLinkCheck link_check_;
  bool edge_known_ = false;  // and the entity the edge lies on
  EntityKey edge_;
  bool relocation_known_ = false;  // and where the survivor of a relocated collapse goes
  std::optional<std::array<double, 3>> relocation_;
  bool relocation_settled_ = false;  // and whether one direction's relocated collapse settled both
  // Per node, its star as node_star last gave it and the epoch then: while
  // the node's star has not changed, node_star gives the same tets in the
  // same order (found from the same node_tet), and a node has several short
  // edges, evaluated at different times.
  std::vector<std::vector<Index>> stars_;
  std::vector<std::uint64_t> star_epoch_;  // kNoEpoch: not computed
  static constexpr std::uint64_t kNoEpoch = ~std::uint64_t{0};
  const std::vector<Index>& star_of(Index n) {
    const std::size_t i = static_cast<std::size_t>(n);
    if (star_epoch_[i] == kNoEpoch || changed_at_[i] > star_epoch_[i]) {
      c_.node_star(n, stars_[i]);
      star_epoch_[i] = epoch_;
    }
    return stars_[i];
  }
  // A refused candidate (removed, kept), when it was evaluated and why.
  struct Refusal {
    std::uint64_t epoch = 0;
    Rejection why = Rejection::None;
    bool counted = false;  // false: the nodes were not joined, nothing counted
    bool improving = false;
    // Per direction, the nodes of the filling tet that refused it (inverted
    // or past the limits; kNoIndex: none), the hint for the next evaluation.
    std::array<Index, 4> first_tet{kNoIndex, kNoIndex, kNoIndex, kNoIndex};
    std::array<Index, 4> second_tet{kNoIndex, kNoIndex, kNoIndex, kNoIndex};
  };
  static std::array<Index, 4> refused_nodes(const Attempt& at) {
    if (!at.edge || at.refused_tet >= at.col.filling.size()) return {kNoIndex, kNoIndex, kNoIndex, kNoIndex};
    return at.col.filling[at.refused_tet].nodes;
  }
  std::unordered_map<std::uint64_t, Refusal> refusals_;
  // Per node, the epoch of the last change of its star (0: never changed).
  std::vector<std::uint64_t> changed_at_;
  std::uint64_t epoch_ = 0;
};

// Moves each touched node that lies on no constrained piece to the mean of
// its neighbours when its star's smallest dihedral rises and the worst
// radius-edge stays within max(B, its old value). Returns the moves.
// The figures of the tets of a node it moves are forgotten in `figures`.
std::int64_t smooth_touched(TetComplex& c, const std::vector<Index>& nodes, const QualityBounds& b,
                            TetFiguresCache& figures) {
  const std::vector<std::uint8_t> free = c.free_nodes();
  std::vector<Index> star, neighbours;
  std::vector<TetFiguresCache::Figures> moved;
  std::int64_t moves = 0;
  for (int sweep = 0; sweep < 2; ++sweep)
    for (Index v : nodes) {
      if (!c.node_alive(v) || !free[static_cast<std::size_t>(v)] || c.node_tet[v] == kNoIndex) continue;
      c.node_star(v, star);
      neighbours.clear();
      for (Index t : star)
        for (int k = 0; k < 4; ++k)
          if (c.tet(t)[k] != v) neighbours.push_back(c.tet(t)[k]);
      std::sort(neighbours.begin(), neighbours.end());
      neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
      double centre[3] = {0, 0, 0};
      for (Index u : neighbours)
        for (int k = 0; k < 3; ++k) centre[k] += c.point(u)[k] / static_cast<double>(neighbours.size());
      // The star's figures as star_figures gives them, from `figures`.
      StarFigures old;
      for (Index t : star) {
        const TetFiguresCache::Figures& m = figures.of(c, t);
        if (!m.positive) {
          old.positive = false;
          break;
        }
        old.min_dihedral = std::min(old.min_dihedral, m.min_dihedral);
        old.worst_radius_edge = std::max(old.worst_radius_edge, m.radius_edge);
      }
      double* x = c.coords.data() + 3 * static_cast<std::size_t>(v);
      const double home[3] = {x[0], x[1], x[2]};
      for (int k = 0; k < 3; ++k) x[k] = centre[k];
      // Better: every tet positive, with a smallest dihedral over the old
      // star's and a radius-edge within max(B, its old worst); the star is
      // measured as star_figures does, every orientation first, and up to
      // the first tet that says no (the same answer).
      const double floor = old.min_dihedral + 1e-9;
      const double cap = std::max(b.radius_edge, old.worst_radius_edge);
      bool better = true;
      for (std::size_t i = 0; i < star.size() && better; ++i) {
        const Index* w = c.tet(star[i]);
        better = orient3d(c.point(w[0]), c.point(w[1]), c.point(w[2]), c.point(w[3])) == Sign::Positive;
      }
      moved.clear();
      for (std::size_t i = 0; i < star.size() && better; ++i) {
        const Index* w = c.tet(star[i]);
        const TetMetrics m = tet_radius_and_min_dihedral_of_positive(c.point(w[0]), c.point(w[1]), c.point(w[2]),
                                                                     c.point(w[3]));
        better = m.min_dihedral > floor && m.radius_edge <= cap;
        moved.push_back({true, m.radius_edge, m.min_dihedral});
      }
      if (better) {
        ++moves;
        // The star's figures at the new position, as the cache would measure them.
        for (std::size_t i = 0; i < star.size(); ++i) figures.remember(star[i], moved[i]);
      } else {
        for (int k = 0; k < 3; ++k) x[k] = home[k];
      }
    }
  return moves;
}

// sort_unique's result (ascending, each node once) with the repeats dropped
// by marks first: a pass's touched nodes hold each node many times over, and
// sorting them all cost more than the marks.
void sort_distinct(std::vector<Index>& nodes, NodeMarks& marks, std::size_t node_count) {
  marks.clear(node_count);
  std::size_t kept = 0;
  for (Index n : nodes)
    if (marks.add(n)) nodes[kept++] = n;
  nodes.resize(kept);
  std::sort(nodes.begin(), nodes.end());
}

// The nodes of the tets flips made or killed since the complex had
// `first_new` slots and these live tets.
std::vector<Index> flipped_nodes(const TetComplex& c, const std::vector<std::uint8_t>& alive_before, Index first_new) {
  std::vector<Index> nodes;
  for (Index t = 0; t < c.tet_slots(); ++t)
    if (t >= first_new || (alive_before[static_cast<std::size_t>(t)] && !c.alive(t)))
      for (int k = 0; k < 4; ++k) nodes.push_back(c.tet(t)[k]);
  return nodes;
}

}  // namespace

CoarsenResult coarsen_tets(const Mesh& mesh, const MeshModel* model, const CoarsenOptions& o) {
  CoarsenResult out;
  CoarsenStats& st = out.stats;
  st.tets = true;
  const EdgeTargets targets = coarsen_targets(mesh, o);
  TetComplex c = TetComplex::from_mesh(mesh, o.threads);
  const NodeClasses classes = node_classes(c, mesh);
  const QualityBounds bounds{o.radius_edge, o.min_dihedral};
  std::map<Ref, long double> volume_before, volume_after;
  // Each tet's figures are measured once while no node moves: the first
  // measure's serve the passes.
  TetFiguresCache figures;
  st.quality_before = measure(c, bounds, &volume_before, figures);
  st.nodes_before = c.node_count();

  std::vector<Index>& merged_into = out.merged_into;
  merged_into.assign(static_cast<std::size_t>(c.node_count()), kNoIndex);
  CavityFigures input_figures;
  input_figures.worst_radius_edge = st.quality_before.worst_radius_edge;
  input_figures.min_dihedral = st.quality_before.min_dihedral;
  input_figures.worst_triangle_radius_edge = st.quality_before.worst_triangle_radius_edge;
  TetCoarsener coarsener(c, classes, targets, bounds, input_figures, st, merged_into, model, o.relocate, figures);
  std::vector<Index> around, touched, created, all_touched;
  NodeMarks distinct;
  FlipContext flips;
  flips.rule = FlipRule::Quality;
  flips.radius_edge_bound = o.radius_edge;
  // A flip that lowers the worst radius-edge may still make a sliver: its
  // new tets keep the input's smallest dihedral or D, whichever is lower.
  simplex::QualityFloor flip_floor = simplex::QualityFloor::none();
  flip_floor.min_dihedral = std::min(o.min_dihedral, st.quality_before.min_dihedral);
  flips.floor = &flip_floor;
  flips.allows_tet = [&classes](const std::array<Index, 4>& v) { return !exposes_boundary_entity(classes, v); };
  // The old tets' radius-edge from the run's cache (the same value).
  flips.radius_edge_of = [&coarsener](Index t) { return coarsener.tet_figures(t).radius_edge; };
  // Flips of what a pass made where they lower the worst radius-edge: they
  // also change which edges a refused collapse would make, so the next pass
  // tries those again. The nodes of the flips' tets join `touched`.
  const auto flip_what_the_pass_made = [&]() {
    if (!o.swap) return;
    std::vector<Index> start;
    for (Index t : created)
      if (c.alive(t)) start.push_back(t);
    const Index first_new = c.tet_slots();
    const std::vector<std::uint8_t> alive_before = c.tet_alive;
    flip_until_stable(c, start, flips, 10 * static_cast<std::int64_t>(start.size()) + 100);
    for (Index t = first_new; t < c.tet_slots(); ++t)
      if (c.alive(t))
        for (int k = 0; k < 4; ++k) touched.push_back(c.tet(t)[k]);
    coarsener.stars_changed(flipped_nodes(c, alive_before, first_new));
  };
  for (int pass = 0; pass < o.max_passes; ++pass) {
    const std::vector<ShortEdge> candidates = short_edges(c, targets, around, o.threads);
    if (pass == 0) st.short_before = static_cast<std::int64_t>(candidates.size());
    if (candidates.empty()) break;
    ++st.passes;
    touched.clear();
    created.clear();
    std::int64_t applied = 0;
    for (const ShortEdge& e : candidates) {
      if (!c.node_alive(e.a) || !c.node_alive(e.b)) continue;
      if (coarsener.collapse(e.a, e.b, touched, created)) ++applied;
    }
    if (o.on_pass)
      o.on_pass({false, st.passes, static_cast<std::int64_t>(candidates.size()), applied, c.live_tet_count()});
    if (applied == 0) break;
    flip_what_the_pass_made();
    sort_distinct(touched, distinct, static_cast<std::size_t>(c.node_count()));
    around.clear();
    for (Index n : touched)
      if (c.node_alive(n)) around.push_back(n);
    all_touched.insert(all_touched.end(), around.begin(), around.end());
  }
  // The quality pass: where the copy was pressed, the short edges' passes
  // leave tets past the bounds that the pressing made (flat, or with a
  // short edge across them); collapsing such a tet's edges that are still
  // below their target, where the collapse makes the cavity better, removes
  // what refine would otherwise split. An edge that did not shrink (its
  // target is its own original length) is never one of them.
  coarsener.improving = true;
  std::vector<ShortEdge> bad_edges;
  // After the first pass only the tets at a node the last pass touched are
  // looked at again: the others' collapses were refused on cavities that
  // have not changed.
  std::vector<std::uint8_t> changed;
  for (int pass = 0; pass < o.max_passes && o.quality_pass; ++pass) {
    bad_edges.clear();
    for (Index t = 0; t < c.tet_slots(); ++t) {
      if (!c.alive(t)) continue;
      const Index* v = c.tet(t);
      if (pass > 0 && !changed[static_cast<std::size_t>(v[0])] && !changed[static_cast<std::size_t>(v[1])] &&
          !changed[static_cast<std::size_t>(v[2])] && !changed[static_cast<std::size_t>(v[3])])
        continue;
      const TetFiguresCache::Figures& m = coarsener.tet_figures(t);
      if (m.radius_edge <= bounds.radius_edge && m.min_dihedral >= bounds.min_dihedral) continue;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const Index a = std::min(v[i], v[j]), b = std::max(v[i], v[j]);
          const double* pa = c.point(a);
          const double* pb = c.point(b);
          const double length = std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                                          (pa[2] - pb[2]) * (pa[2] - pb[2]));
          const double r = targets.ratio(length, a, b);
          if (r < 1) bad_edges.push_back({r, a, b});
        }
    }
    std::sort(bad_edges.begin(), bad_edges.end());
    bad_edges.erase(std::unique(bad_edges.begin(), bad_edges.end(),
                                [](const ShortEdge& x, const ShortEdge& y) { return x.a == y.a && x.b == y.b; }),
                    bad_edges.end());
    if (bad_edges.empty()) break;
    touched.clear();
    created.clear();
    std::int64_t applied = 0;
    for (const ShortEdge& e : bad_edges) {
      if (!c.node_alive(e.a) || !c.node_alive(e.b)) continue;
      if (coarsener.collapse(e.a, e.b, touched, created)) ++applied;
    }
    st.quality_collapses += applied;
    if (o.on_pass) o.on_pass({true, pass + 1, static_cast<std::int64_t>(bad_edges.size()), applied, c.live_tet_count()});
    if (applied == 0) break;
    flip_what_the_pass_made();
    sort_distinct(touched, distinct, static_cast<std::size_t>(c.node_count()));
    changed.assign(static_cast<std::size_t>(c.node_count()), 0);
    for (Index n : touched)
      if (c.node_alive(n)) {
        all_touched.push_back(n);
        changed[static_cast<std::size_t>(n)] = 1;
      }
  }
  st.flips = flips.counts.total();
  sort_distinct(all_touched, distinct, static_cast<std::size_t>(c.node_count()));

  if (o.smooth) st.smoothing_moves = smooth_touched(c, all_touched, bounds, figures);

  st.short_after = static_cast<std::int64_t>(short_edges(c, targets, {}, o.threads).size());
  st.target_met = st.short_after == 0;
  st.quality_after = measure(c, bounds, &volume_after, figures);
  for (const auto& [ref, v] : volume_before) st.regions.push_back({ref, static_cast<double>(v), static_cast<double>(volume_after[ref])});
  for (const RegionMeasure& r : st.regions)
    st.max_relative_region_change = std::max(st.max_relative_region_change, std::abs(r.relative_change()));
  for (Index t = 0; t < c.input_tets; ++t)
    if (c.alive(t)) ++st.kept;
  st.removed = c.input_tets - st.kept;
  st.created = c.live_tet_count() - st.kept;

  out.mesh = c.to_mesh(mesh, &out.element_source, &out.old_to_new);
  st.nodes_after = static_cast<std::int64_t>(out.mesh.node_count());
  // A node merged into one that merged later ends in the last survivor.
  for (std::size_t n = 0; n < merged_into.size(); ++n) {
    Index m = merged_into[n];
    while (m != kNoIndex && merged_into[static_cast<std::size_t>(m)] != kNoIndex) m = merged_into[static_cast<std::size_t>(m)];
    merged_into[n] = m;
  }
  return out;
}

}  // namespace pam::coarsen
