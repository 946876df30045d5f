#pragma once
// A node's star measured at the node's current position: what every
// node-moving operation (sliver perturbation, the floor repair, smoothing
// a collapse's survivor) compares before and after a candidate move.

#include <cstdint>
#include <span>

#include "simplex/quality_floor.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {

struct StarFigures {
  bool positive = true;       // every tet positive (exact orient3d); nothing else is measured when not
  std::int64_t failing = 0;   // with a floor: tets it does not admit
  double shortfall = 0;       // with a floor: their total floor_shortfall
  double min_dihedral = 180;  // degrees
  double worst_radius_edge = 0;
};

// How far a tet's figures are below the floor: the sum over the floor's
// metrics of the shortfall, each relative to its bound's scale; 0 when the
// floor admits the tet.
double floor_shortfall(const QualityFloor& floor, const TetFigures& m);

// floor may be null (no floor: failing and shortfall stay 0).
StarFigures star_figures(const TetComplex& c, std::span<const Index> star, const QualityFloor* floor);

// What a candidate's star must keep to be of use to a search (the floor
// repair's): a star breaks them with a tet over max_radius_edge or with a
// min dihedral under min_dihedral, or with more than max_failing tets the
// floor does not admit.
struct StarLimits {
  double max_radius_edge = kMetricMax;
  double min_dihedral = 0;
  std::int64_t max_failing = INT64_MAX;
};

// star_figures, read in the same order, but it stops at the first tet
// after which the star is not positive or breaks the limits: then
// *within is false and the figures are those of the tets read so far.
// Each limit can only be broken further by the tets after, so whether the
// star keeps them is what the full figures would say; when it does, the
// figures are star_figures' own.
StarFigures star_figures_within(const TetComplex& c, std::span<const Index> star, const QualityFloor& floor,
                                const StarLimits& limits, bool* within);

}  // namespace pam::simplex
