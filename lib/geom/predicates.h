#pragma once
// Exact geometric predicates (CGAL's Exact_predicates_inexact_constructions_kernel:
// filtered floating point, falling back to exact arithmetic when the sign is
// uncertain). Kept behind this small API so that CGAL's headers are compiled
// in one translation unit only. Inexact variants, where needed, are named so.

namespace pam {

enum class Sign : int { Negative = -1, Zero = 0, Positive = 1 };

// Sign of the orientation of tetrahedron (a, b, c, d): Positive when d lies
// on the positive side of plane (a, b, c), i.e. det[b-a, c-a, d-a] > 0
// (the VTK/MEDIT convention for a correctly oriented tetrahedron).
Sign orient3d(const double* a, const double* b, const double* c, const double* d);

// Sign of det[b-a, c-a] for points in the xy plane (z ignored):
// Positive for counter-clockwise (a, b, c).
Sign orient2d(const double* a, const double* b, const double* c);

// Sign of the in-sphere test: Positive when e lies strictly inside the sphere
// through a, b, c, d (which must be positively oriented), Zero on it.
Sign insphere(const double* a, const double* b, const double* c, const double* d, const double* e);

// In-circle in the xy plane: Positive when d lies strictly inside the circle
// through the counter-clockwise a, b, c.
Sign incircle(const double* a, const double* b, const double* c, const double* d);

// True when a, b, c are collinear (exactly), in 3D.
bool collinear3d(const double* a, const double* b, const double* c);

}  // namespace pam
