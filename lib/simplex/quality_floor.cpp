#include "simplex/quality_floor.h"

#include <algorithm>

namespace pam::simplex {

QualityFloor QualityFloor::of(const TetComplex& c, double radius_edge_bound) {
  TetQualityCache quality(c);
  return of(c, quality, radius_edge_bound);
}

QualityFloor QualityFloor::of(const TetComplex& c, TetQualityCache& quality, double radius_edge_bound) {
  QualityFloor f;
  f.max_radius_edge = 0;
  f.min_dihedral = 180;
  f.max_dihedral = 0;
  f.min_mean_ratio = 1;
  f.min_scaled_jacobian = 1;
  for (Index t = 0; t < c.tet_slots(); ++t) {
    if (!c.alive(t)) continue;
    const TetFigures& m = quality.at(t);
    f.max_radius_edge = std::max(f.max_radius_edge, m.radius_edge);
    f.min_dihedral = std::min(f.min_dihedral, m.min_dihedral);
    f.max_dihedral = std::max(f.max_dihedral, m.max_dihedral);
    f.min_mean_ratio = std::min(f.min_mean_ratio, m.mean_ratio);
    f.min_scaled_jacobian = std::min(f.min_scaled_jacobian, m.scaled_jacobian);
  }
  f.max_radius_edge = std::max(f.max_radius_edge, radius_edge_bound);
  return f;
}

QualityFloor QualityFloor::relaxed(double d) const {
  QualityFloor f;
  f.max_radius_edge = max_radius_edge;
  f.min_dihedral = std::min(d, min_dihedral);
  f.max_dihedral = std::max(max_dihedral, 180 - 3 * d);
  return f;
}

}  // namespace pam::simplex
