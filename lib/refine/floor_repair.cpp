#include "refine/floor_repair.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geom/predicates.h"
#include "refine/node_candidates.h"
#include "refine/simplex_geometry.h"

namespace pam::refine {
namespace {

// The star of a node measured at the node's current position.
struct StarFigures {
  bool valid = true;            // every tet positive (exact)
  std::int64_t failing = 0;     // tets the floor does not admit
  double shortfall = 0;         // their total shortfall
  double worst_radius_edge = 0;
};

StarFigures measure_star(const TetComplex& c, const std::vector<Index>& star, const QualityFloor& floor) {
  StarFigures s;
  for (Index t : star) {
    const Index* v = c.tet(t);
    const double *a = c.point(v[0]), *b = c.point(v[1]), *d = c.point(v[2]), *e = c.point(v[3]);
    if (orient3d(a, b, d, e) != Sign::Positive) {
      s.valid = false;
      return s;
    }
    const TetFigures m = TetFigures::of(tet_metrics(a, b, d, e));
    const double short_by = floor_shortfall(floor, m);
    if (short_by > 0) {
      ++s.failing;
      s.shortfall += short_by;
    }
    s.worst_radius_edge = std::max(s.worst_radius_edge, m.radius_edge);
  }
  return s;
}

// One improving move of node v, or none: the best candidate of the balls,
// smallest first only when the larger ones found nothing.
bool improve_node(TetComplex& c, TetQualityCache& quality, Index v, const QualityFloor& floor,
                  const FloorRepairOptions& o, std::vector<Index>& star) {
  c.node_star(v, star);
  const StarFigures old = measure_star(c, star, floor);
  if (!old.valid || old.failing == 0) return false;
  const double shortest = shortest_star_edge(c, v, star);
  const double re_cap = std::max(o.radius_edge_bound, old.worst_radius_edge);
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
      const StarFigures s = measure_star(c, star, floor);
      if (!s.valid || s.worst_radius_edge > re_cap || s.failing > best_figures.failing) continue;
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

double floor_shortfall(const QualityFloor& f, const TetFigures& m) {
  auto below = [](double value, double bound, double scale) {
    return value < bound ? (bound - value) / std::max(scale, 1e-12) : 0.0;
  };
  double s = 0;
  s += below(f.max_radius_edge, m.radius_edge, f.max_radius_edge);  // radius-edge over its bound
  s += below(m.min_dihedral, f.min_dihedral, f.min_dihedral);
  s += below(f.max_dihedral, m.max_dihedral, 180 - f.max_dihedral);
  s += below(m.mean_ratio, f.min_mean_ratio, f.min_mean_ratio);
  s += below(m.scaled_jacobian, f.min_scaled_jacobian, std::abs(f.min_scaled_jacobian));
  return s;
}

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
