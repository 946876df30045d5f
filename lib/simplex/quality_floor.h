#pragma once
// The quality floor every refine operation must respect (Omega_h's rule:
// compute the would-be tets first, apply only when they pass). The floor is
// the input mesh's worst value of each reported tet metric, so no operation
// can make a reported worst figure worse than the input's:
//   min dihedral   >= the input's smallest min dihedral
//   max dihedral   <= the input's largest max dihedral
//   mean ratio     >= the input's smallest mean ratio
//   scaled Jacobian>= the input's smallest scaled Jacobian
//   radius-edge    <= max(B, the input's largest radius-edge)
// (a new tet over B but under the input's worst is allowed: it is queued and
// refined again). A tet that passes is "admitted".
//
// That strict floor can leave a bad tet with no admissible operation (a
// uniformly stretched grid: every tet is the input's worst, with a 90 degree
// max dihedral no insertion keeps). For such a tet refine falls back to the
// relaxed floor: min dihedral >= min(D, the input's worst), max dihedral <=
// max(the input's worst, 180 - 3 D), radius-edge as above, no mean-ratio or
// Jacobian limit; the report counts these insertions.

#include <span>

#include "quality/simplex_metrics.h"
#include "simplex/tet_complex.h"
#include "simplex/tet_quality_cache.h"

namespace pam::simplex {

struct QualityFloor {
  double max_radius_edge = kMetricMax;
  double min_dihedral = 0;
  double max_dihedral = 180;
  double min_mean_ratio = 0;
  double min_scaled_jacobian = -1;

  // Figures: TetMetrics, or the TetFigures a TetQualityCache keeps.
  template <class Figures>
  bool admits(const Figures& m) const {
    return m.radius_edge <= max_radius_edge && m.min_dihedral >= min_dihedral && m.max_dihedral <= max_dihedral &&
           m.mean_ratio >= min_mean_ratio && m.scaled_jacobian >= min_scaled_jacobian;
  }
  bool admits(const double* a, const double* b, const double* c, const double* d) const {
    // With no max-dihedral, mean-ratio or Jacobian limit a tet that is not
    // inverted passes those three whatever it is (a dihedral is at most 180,
    // the other two are >= 0), so its radius-edge and min dihedral, the
    // values tet_metrics has, decide alone (coarsen's flips: a dihedral floor).
    if (max_dihedral >= 180 && min_mean_ratio <= 0 && min_scaled_jacobian <= 0) {
      const TetMetrics m = tet_radius_and_min_dihedral(a, b, c, d);
      if (m.validity != Validity::Inverted) return m.radius_edge <= max_radius_edge && m.min_dihedral >= min_dihedral;
    }
    return admits(tet_metrics(a, b, c, d));
  }

  // No limit at all (every positive tet passes).
  static QualityFloor none() { return {}; }
  // The worst of every metric over the complex's live tets; radius-edge
  // relaxed up to radius_edge_bound.
  static QualityFloor of(const TetComplex& c, double radius_edge_bound);
  // The same from figures already measured.
  static QualityFloor of(const TetComplex& c, TetQualityCache& quality, double radius_edge_bound);
  // The fallback: min dihedral >= min(D, strict), max dihedral <=
  // max(strict, 180 - 3 D), radius-edge as strict, no other limit.
  QualityFloor relaxed(double min_dihedral_bound) const;
};

}  // namespace pam::simplex
