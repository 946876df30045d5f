#pragma once
// Constructions on tets and triangles (in 3D; a planar mesh has z = 0) that
// the editing operations need besides the quality metrics (lib/quality):
// circumcentres, diametral balls, barycentric coordinates, normals and
// corner angles. All inexact: decisions that must not be wrong (orientation,
// in-sphere) go through lib/geom/predicates.h.

#include <array>

#include "geom/vec3.h"

namespace pam::simplex {

using Point = Vec3;

inline Point to_point(const double* p) { return {p[0], p[1], p[2]}; }
inline double dist2(const double* a, const double* b) {
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

// Centre of the sphere through the four corners. A flat tet gives non-finite
// coordinates.
Point tet_circumcenter(const double* a, const double* b, const double* c, const double* d);

// Centre of the circle through the three corners, in their plane. A flat
// triangle gives non-finite coordinates.
Point triangle_circumcenter(const double* a, const double* b, const double* c);
inline Point triangle_circumcenter(const Vec3& a, const Vec3& b, const Vec3& c) {
  return triangle_circumcenter(a.data(), b.data(), c.data());
}

// Radius-edge ratio of a tet, from the quality library's definition.
double tet_radius_edge(const double* a, const double* b, const double* c, const double* d);
// Smallest dihedral angle of a tet in degrees, from the quality library.
double tet_min_dihedral(const double* a, const double* b, const double* c, const double* d);
// Longest and shortest edge lengths.
double tet_longest_edge(const double* a, const double* b, const double* c, const double* d);
double tet_shortest_edge(const double* a, const double* b, const double* c, const double* d);

// Barycentric coordinates of p in the tet (sum 1; negative outside).
std::array<double, 4> tet_barycentric(const double* a, const double* b, const double* c, const double* d,
                                      const double* p);
// Barycentric coordinates of p's projection onto the triangle's plane.
std::array<double, 3> triangle_barycentric(const double* a, const double* b, const double* c, const double* p);
inline std::array<double, 3> triangle_barycentric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  return triangle_barycentric(a.data(), b.data(), c.data(), p.data());
}

// (b - a) x (c - a): twice the area, along the right-hand normal.
inline Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) { return cross(b - a, c - a); }

// Angle at corner a of triangle (a, b, c), radians.
inline double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c) { return angle_between(b - a, c - a); }

// True when p lies strictly inside the sphere (in the plane: the circle)
// having segment ab as diameter: the angle apb is obtuse.
bool inside_diametral_ball(const double* a, const double* b, const double* p);
inline bool inside_diametral_ball(const Vec3& a, const Vec3& b, const Vec3& p) {
  return inside_diametral_ball(a.data(), b.data(), p.data());
}
// True when p lies strictly inside the smallest sphere through the triangle's
// corners (its equatorial sphere), Shewchuk's encroachment of a subfacet.
bool inside_equatorial_sphere(const double* a, const double* b, const double* c, const double* p);

}  // namespace pam::simplex
