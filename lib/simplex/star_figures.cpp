#include "simplex/star_figures.h"

#include <algorithm>
#include <cmath>

#include "geom/predicates.h"
#include "quality/simplex_metrics.h"

namespace pam::simplex {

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

namespace {

// The corners of tet t, and whether it is positive (exact orient3d).
bool positive_corners(const TetComplex& c, Index t, const double* (&p)[4]) {
  const Index* v = c.tet(t);
  for (int k = 0; k < 4; ++k) p[k] = c.point(v[k]);
  return orient3d(p[0], p[1], p[2], p[3]) == Sign::Positive;
}

// One tet's figures taken into the star's: against the floor when there is
// one, and into the worst radius-edge and smallest dihedral.
void take_in(StarFigures& s, const TetFigures& m, const QualityFloor* floor) {
  if (floor && !floor->admits(m)) {
    ++s.failing;
    s.shortfall += floor_shortfall(*floor, m);
  }
  s.min_dihedral = std::min(s.min_dihedral, m.min_dihedral);
  s.worst_radius_edge = std::max(s.worst_radius_edge, m.radius_edge);
}

}  // namespace

StarFigures star_figures(const TetComplex& c, std::span<const Index> star, const QualityFloor* floor) {
  StarFigures s;
  for (Index t : star) {
    const double* p[4];
    if (!positive_corners(c, t, p)) {
      s.positive = false;
      return s;
    }
    const double *a = p[0], *b = p[1], *d = p[2], *e = p[3];
    // Without a floor only the radius-edge and min dihedral are read: the
    // same values from the cheaper measure.
    take_in(s, TetFigures::of(floor ? tet_metrics(a, b, d, e) : tet_radius_and_min_dihedral(a, b, d, e)), floor);
  }
  return s;
}

StarFigures star_figures_within(const TetComplex& c, std::span<const Index> star, const QualityFloor& floor,
                                const StarLimits& limits, bool* within) {
  StarFigures s;
  *within = false;
  for (Index t : star) {
    const double* p[4];
    if (!positive_corners(c, t, p)) {
      s.positive = false;
      return s;
    }
    take_in(s, TetFigures::of(tet_metrics_of_positive(p[0], p[1], p[2], p[3])), &floor);
    if (s.worst_radius_edge > limits.max_radius_edge || s.min_dihedral < limits.min_dihedral ||
        s.failing > limits.max_failing)
      return s;
  }
  *within = true;
  return s;
}

}  // namespace pam::simplex
