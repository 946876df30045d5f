#include "refine/sliver_removal.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geom/predicates.h"
#include "model/design_model.h"
#include "quality/simplex_metrics.h"
#include "simplex/complex_classification.h"
#include "simplex/node_candidates.h"
#include "simplex/simplex_geometry.h"
#include "simplex/star_figures.h"

namespace pam::refine {

using simplex::FlipContext;
using simplex::FlipRule;
using simplex::Point;
using simplex::QualityFloor;
using simplex::StarFigures;
using simplex::classify_complex_nodes;
using simplex::TetComplex;
using simplex::TetQualityCache;
using simplex::point_in_ball;
using simplex::shortest_star_edge;
using simplex::star_figures;
using simplex::tet_min_dihedral;
using simplex::try_flips_of;

namespace {

// Where each boundary node may slide: {2, ref} on one face, {1, ref} inside
// one edge, when the model has that entity's geometry; dim -1 for a node
// that must stay (model vertices; free nodes too, which perturb() handles
// without a model).
std::vector<EntityKey> sliding_entities(const TetComplex& c, const MeshModel& model) {
  std::vector<EntityKey> on = classify_complex_nodes(c);
  for (EntityKey& e : on)
    if (e.dim < 1 || e.dim > 2 || e.id == 0 || !model.has(e) || !model.has_geometry(e)) e = {-1, 0};
  return on;
}

// Whether the star at the node's current position is a better one: every
// tet positive (exact orient3d) and admitted by the floor, each one's min
// dihedral above min_above and radius-edge at most re_cap; then *star_min
// is the star's smallest dihedral. The same answer as star_figures' figures
// compared with those bounds, from the same measures, but it stops at the
// first tet that fails: most candidates of a search fail, and a full
// measure of every tet of every candidate's star was most of refine's time
// on the pipeline's far-off copies (docs/refine.md). The answer does not
// depend on the order the tets are read in, so star[*first] is read first
// and, when a tet fails, *first becomes its place: the candidates of one
// search mostly fail at the same tet (stack xlarge: 9.4 of a star's 18.4
// tets read per candidate in star order).
bool better_star(const TetComplex& c, const std::vector<Index>& star, const QualityFloor* floor, double min_above,
                 double re_cap, double* star_min, std::size_t* first) {
  double lo = 180;
  const std::size_t n = star.size();
  const std::size_t start = *first < n ? *first : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t at = i == 0 ? start : (i <= start ? i - 1 : i);
    const Index* v = c.tet(star[at]);
    const double *a = c.point(v[0]), *b = c.point(v[1]), *d = c.point(v[2]), *e = c.point(v[3]);
    bool ok = orient3d(a, b, d, e) == Sign::Positive;
    if (ok) {
      // With a floor every figure is read, without one only these two (the
      // same values either way); the radius-edge and the min dihedral come
      // first, and a tet that fails one of them is not measured further.
      bool rejected = false;
      const TetMetrics m = tet_metrics_of_positive_unless(a, b, d, e, floor != nullptr, re_cap, min_above, &rejected);
      ok = !rejected && (!floor || floor->admits(simplex::TetFigures::of(m)));
      lo = std::min(lo, m.min_dihedral);
    }
    if (!ok) {
      *first = at;
      return false;
    }
  }
  *star_min = lo;
  return true;
}

// The perturbation search for node v: candidates in a ball around it, each
// passed through `place` (identity for a free node, the slide onto its
// entity for a boundary one). A local search: each round draws its
// candidates around the best position so far, and a round that finds no
// better one halves the ball, until the star's smallest dihedral reaches
// the bound or the rounds run out.
template <class Place>
bool perturb(TetComplex& c, Index v, const SliverOptions& o, std::vector<Index>& star, Place&& place) {
  c.node_star(v, star);
  const StarFigures old = star_figures(c, star, nullptr);
  double radius = 0.15 * shortest_star_edge(c, v, star);
  std::mt19937 rng(o.seed * 2654435761u + static_cast<std::uint32_t>(v));
  double* x = c.coords.data() + 3 * static_cast<std::size_t>(v);
  const Point home{x[0], x[1], x[2]};
  Point best = home;
  double best_min = old.min_dihedral;
  const double re_cap = std::max(o.radius_edge_bound, old.worst_radius_edge);
  std::size_t first = 0;  // the star's tet read first (better_star)
  for (int round = 0; round < o.rounds && best_min < o.min_dihedral; ++round) {
    const Point centre = best;
    bool improved = false;
    for (int i = 0; i < o.candidates; ++i) {
      const Point p = place(point_in_ball(rng, centre, radius));
      for (int k = 0; k < 3; ++k) x[k] = p[k];
      double star_min = 0;
      if (better_star(c, star, o.floor, best_min + 1e-9, re_cap, &star_min, &first)) {
        best_min = star_min;
        best = {x[0], x[1], x[2]};
        improved = true;
      }
    }
    if (!improved) radius *= 0.5;
  }
  for (int k = 0; k < 3; ++k) x[k] = best[k];
  if (best == home) return false;
  if (o.quality)
    for (Index t : star) o.quality->forget(t);
  return true;
}

std::vector<Index> slivers(const TetComplex& c, double min_dihedral, TetQualityCache* quality) {
  std::vector<std::pair<double, Index>> found;
  for (Index t = 0; t < c.tet_slots(); ++t) {
    if (!c.alive(t)) continue;
    const Index* v = c.tet(t);
    const double d = quality ? quality->at(t).min_dihedral
                             : tet_min_dihedral(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3]));
    if (d < min_dihedral) found.push_back({d, t});
  }
  std::sort(found.begin(), found.end());
  std::vector<Index> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

// What a node's perturbation search reads: its star's tets (their nodes,
// in the order node_star gives them) and where those nodes are. perturb()
// is a function of exactly this (its generator is seeded by the node id,
// the floor and bounds are the call's), so a node whose search found no
// better place and whose star reads the same again would find none again.
void star_signature(const TetComplex& c, const std::vector<Index>& star, std::vector<double>& out) {
  out.clear();
  for (Index t : star) {
    const Index* v = c.tet(t);
    for (int k = 0; k < 4; ++k) {
      out.push_back(static_cast<double>(v[k]));
      const double* x = c.point(v[k]);
      out.insert(out.end(), x, x + 3);
    }
  }
}

}  // namespace

bool FailedSearches::run(const TetComplex& c, Index v, std::vector<Index>& star, const std::function<bool()>& search) {
  c.node_star(v, star);
  star_signature(c, star, now_);
  auto it = failed_.find(v);
  if (it != failed_.end() && it->second == now_) return false;
  if (search()) {
    if (it != failed_.end()) failed_.erase(it);
    return true;
  }
  failed_[v] = now_;
  return false;
}

std::vector<Index> sliver_tets(const TetComplex& c, TetQualityCache& quality, double min_dihedral) {
  return slivers(c, min_dihedral, &quality);
}

std::int64_t count_slivers(const TetComplex& c, double min_dihedral) {
  return static_cast<std::int64_t>(slivers(c, min_dihedral, nullptr).size());
}

std::int64_t count_slivers(const TetComplex& c, TetQualityCache& quality, double min_dihedral) {
  return static_cast<std::int64_t>(slivers(c, min_dihedral, &quality).size());
}

SliverStats remove_slivers(TetComplex& c, const SliverOptions& o) {
  SliverStats st;
  const std::vector<std::uint8_t> node_free = c.free_nodes();
  const std::vector<EntityKey> slide_on = o.model ? sliding_entities(c, *o.model) : std::vector<EntityKey>{};
  const auto stay = [](const Point& p) { return p; };

  FlipContext ctx;
  ctx.rule = FlipRule::Dihedral;
  ctx.radius_edge_bound = o.radius_edge_bound;
  ctx.min_dihedral_bound = o.min_dihedral;
  ctx.floor = o.floor;
  std::vector<Index> list = slivers(c, o.min_dihedral, o.quality);
  st.slivers_before = static_cast<std::int64_t>(list.size());
  std::vector<Index> star;
  FailedSearches own;
  FailedSearches& failed = o.failed ? *o.failed : own;
  for (int pass = 0; pass < 6 && !list.empty(); ++pass) {
    bool changed = false;
    for (Index t : list) {
      if (!c.alive(t)) continue;
      if (try_flips_of(c, t, ctx)) {
        changed = true;
        continue;
      }
      // Its free nodes, one after another while it is still a sliver.
      const auto still_sliver = [&] {
        const Index* v = c.tet(t);
        return tet_min_dihedral(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])) < o.min_dihedral;
      };
      bool moved = false;
      for (int k = 0; k < 4 && still_sliver(); ++k) {
        const Index v = c.tet(t)[k];
        if (!node_free[v]) continue;
        moved = failed.run(c, v, star, [&] { return perturb(c, v, o, star, stay); }) || moved;
      }
      // Only then, when none of them could move, its boundary nodes,
      // sliding on their entities.
      for (int k = 0; k < 4 && !moved && !slide_on.empty() && still_sliver(); ++k) {
        const Index v = c.tet(t)[k];
        const EntityKey e = slide_on[static_cast<std::size_t>(v)];
        if (e.dim < 1) continue;
        const auto slide = [&](const Point& p) {
          const Projection pr = o.model->project(e, Vec3{p[0], p[1], p[2]});
          return Point{pr.point[0], pr.point[1], pr.point[2]};
        };
        if (failed.run(c, v, star, [&] { return perturb(c, v, o, star, slide); })) {
          ++st.boundary_perturbations;
          moved = true;
        }
      }
      if (moved) {
        ++st.perturbations;
        changed = true;
      }
    }
    list = slivers(c, o.min_dihedral, o.quality);
    if (!changed) break;
  }
  st.flips = ctx.counts;
  st.slivers_after = static_cast<std::int64_t>(list.size());
  return st;
}

}  // namespace pam::refine
