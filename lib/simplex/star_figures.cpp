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

StarFigures star_figures(const TetComplex& c, std::span<const Index> star, const QualityFloor* floor) {
  StarFigures s;
  for (Index t : star) {
    const Index* v = c.tet(t);
    const double *a = c.point(v[0]), *b = c.point(v[1]), *d = c.point(v[2]), *e = c.point(v[3]);
    if (orient3d(a, b, d, e) != Sign::Positive) {
      s.positive = false;
      return s;
    }
    // Without a floor only the radius-edge and min dihedral are read: the
    // same values from the cheaper measure.
    const TetFigures m = TetFigures::of(floor ? tet_metrics(a, b, d, e) : tet_radius_and_min_dihedral(a, b, d, e));
    if (floor && !floor->admits(m)) {
      ++s.failing;
      s.shortfall += floor_shortfall(*floor, m);
    }
    s.min_dihedral = std::min(s.min_dihedral, m.min_dihedral);
    s.worst_radius_edge = std::max(s.worst_radius_edge, m.radius_edge);
  }
  return s;
}

StarFigures star_figures_within(const TetComplex& c, std::span<const Index> star, const QualityFloor& floor,
                                const StarLimits& limits, bool* within) {
  StarFigures s;
  *within = false;
  for (Index t : star) {
    const Index* v = c.tet(t);
    const double *a = c.point(v[0]), *b = c.point(v[1]), *d = c.point(v[2]), *e = c.point(v[3]);
    if (orient3d(a, b, d, e) != Sign::Positive) {
      s.positive = false;
      return s;
    }
    const TetFigures m = TetFigures::of(tet_metrics_of_positive(a, b, d, e));
    if (!floor.admits(m)) {
      ++s.failing;
      s.shortfall += floor_shortfall(floor, m);
    }
    s.min_dihedral = std::min(s.min_dihedral, m.min_dihedral);
    s.worst_radius_edge = std::max(s.worst_radius_edge, m.radius_edge);
    if (s.worst_radius_edge > limits.max_radius_edge || s.min_dihedral < limits.min_dihedral ||
        s.failing > limits.max_failing)
      return s;
  }
  *within = true;
  return s;
}

}  // namespace pam::simplex
