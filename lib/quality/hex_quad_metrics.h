#pragma once
// Quality of one quadrilateral or one hexahedron from its node coordinates,
// with Verdict's definitions (corner Jacobians, principal axes at the centre).
// docs/metrics.md gives every formula, its range and ideal value.

#include "quality/element_validity.h"

namespace pam {

// p: 4 corners in VTK/MEDIT order (3 doubles each).
// planar: the quad lies in the xy plane of a 2D mesh; its corners are then
// oriented against +z with exact orient2d. A quad on a 3D surface is measured
// against its own centre normal (Verdict's choice), which has no global sign.
struct QuadMetrics {
  double scaled_jacobian = 0;  // min corner Jacobian / product of its two edges (square: 1)
  double shape = 0;            // min 2 J_i / (l_i^2 + l_{i-1}^2) (square: 1)
  double skew = 0;             // |cos| between the principal axes (square: 0)
  double condition = 0;        // max corner (|a|^2 + |b|^2) / (2 J_i) (square: 1)
  double edge_ratio = 0;       // longest / shortest edge (square: 1)
  double taper = 0;            // |cross derivative| / shorter principal axis (square: 0)
  double stretch = 0;          // sqrt(2) shortest edge / longest diagonal (square: 1)
  double jacobian = 0;         // min corner Jacobian (twice the corner triangle area)
  double area = 0;             // mean of the corner Jacobians (signed for planar quads)
  Validity validity = Validity::Valid;
};

QuadMetrics quad_metrics(const double* const p[4], bool planar);

// p: 8 corners in VTK/MEDIT order (bottom 0-3, top 4-7 above them).
struct HexMetrics {
  double scaled_jacobian = 0;  // min over 8 corners and centre of det / edge-length product (cube: 1)
  double shape = 0;            // min corner 3 det^(2/3) / |J|_F^2 (cube: 1)
  double skew = 0;             // max |cos| between principal axes (cube: 0)
  double condition = 0;        // max corner Frobenius condition number / 3 (cube: 1)
  double edge_ratio = 0;       // longest / shortest of the 12 edges (cube: 1)
  double taper = 0;            // max cross-derivative / principal-axis ratio (cube: 0)
  double stretch = 0;          // sqrt(3) shortest edge / longest diagonal (cube: 1)
  double jacobian = 0;         // min over corners and centre of det J (unit cube: 1)
  double volume = 0;           // 24-tetrahedron decomposition through face and cell centres
  Validity validity = Validity::Valid;
};

HexMetrics hex_metrics(const double* const p[8]);

// The corner frames Verdict uses: for corner i, the neighbours (a, b, c) such
// that det[a - i, b - i, c - i] > 0 for a valid hexahedron.
extern const int kHexCornerFrames[8][4];

}  // namespace pam
