#pragma once
// Quality of one tetrahedron or one triangle from its node coordinates.
// Definitions follow Verdict (Stimpson et al., "The Verdict Geometric Quality
// Library", SAND2007-1751) where Verdict has the metric; docs/metrics.md gives
// every formula, its range and ideal value.
//
// Values that Verdict would report as infinite (a shape ratio of a flat
// element) are clamped to kMetricMax, as Verdict clamps to VERDICT_DBL_MAX, so
// that every value can be written to JSON and VTK.

#include "quality/element_validity.h"

namespace pam {

constexpr double kMetricMax = 1e30;

// a, b, c, d: the four corners (3 doubles each) in VTK/MEDIT order, which is
// positively oriented when det[b-a, c-a, d-a] > 0.
struct TetMetrics {
  double radius_edge = 0;      // circumradius / shortest edge (regular: sqrt(6)/4)
  double radius_ratio = 0;     // circumradius / (3 inradius) (regular: 1)
  double aspect_ratio = 0;     // longest edge / (2 sqrt(6) inradius) (regular: 1)
  double mean_ratio = 0;       // 12 (3|V|)^(2/3) / sum of squared edges, signed (regular: 1)
  double scaled_jacobian = 0;  // sqrt(2) det / max corner edge-length product (regular: 1)
  double jacobian = 0;         // det[b-a, c-a, d-a] = 6 V
  double min_dihedral = 0;     // degrees (regular: 70.53)
  double max_dihedral = 0;     // degrees (regular: 70.53)
  double edge_ratio = 0;       // longest / shortest edge (regular: 1)
  double volume = 0;           // signed
  Validity validity = Validity::Valid;
};

TetMetrics tet_metrics(const double* a, const double* b, const double* c, const double* d);
// The same for a tet the caller has found positive with the exact orient3d
// (validity Valid): the predicate is not evaluated again (sliver
// perturbation tests every candidate's tets first).
TetMetrics tet_metrics_of_positive(const double* a, const double* b, const double* c, const double* d);
// One metric of tet_metrics, the same value, for loops over whole meshes
// that need only it (refine's scans for bad tets and slivers).
double tet_radius_edge_only(const double* a, const double* b, const double* c, const double* d);
// The same for a tet the caller has found positive with the exact orient3d:
// the predicate is not evaluated again (the flips test every new tet first).
double tet_radius_edge_only_of_positive(const double* a, const double* b, const double* c, const double* d);
double tet_min_dihedral_only(const double* a, const double* b, const double* c, const double* d);
// validity, radius_edge, edge_ratio and the dihedral extremes of tet_metrics,
// the same values, and nothing else (the other fields stay 0): for callers
// that ask only for these, such as smoothing's guard, which checks the gate's
// radius-edge and dihedral bounds on every move.
TetMetrics tet_radius_and_angles(const double* a, const double* b, const double* c, const double* d);
// The same without the largest dihedral (max_dihedral stays 0): one arc
// tangent fewer, for callers that bound only the smallest (coarsen).
TetMetrics tet_radius_and_min_dihedral(const double* a, const double* b, const double* c, const double* d);
// The same for a tet the caller has found positive with the exact orient3d
// (validity Valid): the predicate is not evaluated again. Coarsen tests every
// new tet's orientation before it measures any.
TetMetrics tet_radius_and_min_dihedral_of_positive(const double* a, const double* b, const double* c, const double* d);
// For a search that rejects a positive tet over a radius-edge cap or with a
// min dihedral at most a bound (sliver perturbation, most of whose
// candidates fail): tet_metrics_of_positive (all) or
// tet_radius_and_min_dihedral_of_positive (!all), the same values, but
// measured in that order and stopped at the first of the two the tet
// fails, with *rejected set; then only the figures measured so far are set.
TetMetrics tet_metrics_of_positive_unless(const double* a, const double* b, const double* c, const double* d, bool all,
                                          double max_radius_edge, double min_dihedral_above, bool* rejected);

// planar: the triangle lies in the xy plane of a 2D mesh and has an orientation
// (counter-clockwise positive, decided by exact orient2d); a triangle on a 3D
// surface has none, and its signed quantities are then non-negative.
struct TriangleMetrics {
  double radius_edge = 0;      // circumradius / shortest edge (equilateral: 1/sqrt(3))
  double min_angle = 0;        // degrees (equilateral: 60)
  double max_angle = 0;        // degrees (equilateral: 60)
  double aspect_ratio = 0;     // longest edge * perimeter / (4 sqrt(3) area) (equilateral: 1)
  double scaled_jacobian = 0;  // 2/sqrt(3) * 2A / max corner edge-length product (equilateral: 1)
  double edge_ratio = 0;       // longest / shortest edge (equilateral: 1)
  double area = 0;             // signed for planar triangles
  Validity validity = Validity::Valid;
};

TriangleMetrics triangle_metrics(const double* a, const double* b, const double* c, bool planar);
// triangle_metrics' radius_edge, the same value, without its angles' arc
// tangents (coarsen measures the constrained triangles of every cavity).
double triangle_radius_edge_only(const double* a, const double* b, const double* c, bool planar);

}  // namespace pam
