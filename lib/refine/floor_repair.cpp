#include "refine/floor_repair.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geom/predicates.h"
#include "simplex/node_candidates.h"
#include "simplex/simplex_geometry.h"
#include "simplex/star_figures.h"

namespace pam::refine {

using simplex::Point;
using simplex::QualityFloor;
using simplex::TetComplex;
using simplex::TetFigures;
using simplex::StarFigures;
using simplex::star_figures;
using simplex::star_figures_within;
using simplex::TetQualityCache;
using simplex::point_in_ball;
using simplex::shortest_star_edge;

namespace {

// One improving move of node v, or none: the best candidate of the balls,
// smallest first only when the larger ones found nothing.
bool improve_node(TetComplex& c, TetQualityCache& quality, Index v, const QualityFloor& floor,
                  const FloorRepairOptions& o, std::vector<Index>& star) {
  c.node_star(v, star);
  const StarFigures old = star_figures(c, star, &floor);
  if (!old.positive || old.failing == 0) return false;
  const double shortest = shortest_star_edge(c, v, star);
  const double re_cap = std::max(o.radius_edge_bound, old.worst_radius_edge);
  const double dihedral_keep = std::min(o.min_dihedral_bound, old.min_dihedral);
  std::mt19937 rng(o.seed * 2246822519u + static_cast<std::uint32_t>(v) * 3266489917u);
  double* x = c.coords.data() + 3 * static_cast<std::size_t>(v);
  const Point home{x[0], x[1], x[2]};
  Point best = home;
  StarFigures best_figures = old;
  for (double fraction : {0.3, 0.15, 0.05}) {
    const double radius = fraction * shortest;
    for (int i = 0; i < o.candidates; ++i) {
      const Point p = point_in_ball(rng, home, radius);
      for (int k = 0; k < 3; ++k) x[k] = p[k];
      // A candidate is of no use once its star is not positive or breaks
      // these: the measure stops at the first tet that shows it (most
      // candidates fail).
      bool within = false;
      const StarFigures s =
          star_figures_within(c, star, floor, {re_cap, dihedral_keep, best_figures.failing}, &within);
      if (!within) continue;
      if (s.failing < best_figures.failing || s.shortfall < best_figures.shortfall * (1 - 1e-9)) {
        best_figures = s;
        best = {x[0], x[1], x[2]};
      }
    }
    if (best != home) break;
  }
  for (int k = 0; k < 3; ++k) x[k] = best[k];
  if (best == home) return false;
  for (Index t : star) quality.forget(t);
  return true;
}

std::vector<Index> failing_tets(const TetComplex& c, TetQualityCache& quality, const QualityFloor& floor) {
  std::vector<Index> out;
  for (Index t = 0; t < c.tet_slots(); ++t)
    if (c.alive(t) && !floor.admits(quality.at(t))) out.push_back(t);
  return out;
}

}  // namespace

FloorRepairStats repair_floor(TetComplex& c, TetQualityCache& quality, const QualityFloor& floor,
                              const FloorRepairOptions& o) {
  FloorRepairStats st;
  std::vector<Index> list = failing_tets(c, quality, floor);
  st.failing_before = static_cast<std::int64_t>(list.size());
  st.failing_after = st.failing_before;
  if (list.empty() || st.failing_before > o.max_failing) return st;
  const std::vector<std::uint8_t> node_free = c.free_nodes();
  std::vector<Index> star;
  for (int pass = 0; pass < o.passes && !list.empty(); ++pass) {
    bool changed = false;
    for (Index t : list) {
      // Each free corner in turn, as long as it helps: a move lifts the tet
      // part of the way, the next from the new position further.
      for (int k = 0; k < 4; ++k) {
        if (!c.alive(t) || floor.admits(quality.at(t))) break;
        const Index v = c.tet(t)[k];
        if (!node_free[v]) continue;
        for (int step = 0; step < o.moves_per_node && improve_node(c, quality, v, floor, o, star); ++step) {
          ++st.moves;
          changed = true;
        }
      }
    }
    list = failing_tets(c, quality, floor);
    if (!changed) break;
  }
  st.failing_after = static_cast<std::int64_t>(list.size());
  return st;
}

}  // namespace pam::refine
