#pragma once
// Inexact constructions on triangles in 3D (a planar mesh has z = 0) for the
// triangle refinement: normals, circumcentres, barycentric coordinates in the
// triangle's plane, corner angles, diametral circles. Decisions a planar mesh
// must not get wrong go through lib/geom/predicates.h instead.

#include <array>
#include <cmath>

#include "model/vec3.h"

namespace pam::refine {

inline Vec3 to_vec(const double* p) { return {p[0], p[1], p[2]}; }

// (b - a) x (c - a): twice the area, along the right-hand normal.
inline Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) { return cross(b - a, c - a); }

inline Vec3 unit(const Vec3& v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : Vec3{0, 0, 0};
}

// Centre of the circle through the corners, in their plane. Non-finite for
// a flat triangle.
inline Vec3 triangle_circumcentre(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a, n = cross(u, v);
  const double d = 2 * dot(n, n);
  const Vec3 w = dot(u, u) * cross(v, n) + dot(v, v) * cross(n, u);
  return a + (1.0 / d) * w;
}

// Barycentric coordinates of p's projection onto the triangle's plane.
inline std::array<double, 3> barycentric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  const Vec3 n = triangle_normal(a, b, c);
  const double area2 = dot(n, n);
  const double la = dot(cross(b - p, c - p), n) / area2;
  const double lb = dot(cross(c - p, a - p), n) / area2;
  return {la, lb, 1 - la - lb};
}

// Angle at corner a of triangle (a, b, c), radians.
inline double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  return std::atan2(norm(cross(u, v)), dot(u, v));
}

// True when p lies strictly inside the circle (sphere) having ab as diameter:
// the angle apb is obtuse.
inline bool inside_diametral_circle(const Vec3& a, const Vec3& b, const Vec3& p) {
  return dot(a - p, b - p) < 0;
}

}  // namespace pam::refine
