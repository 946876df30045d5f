#pragma once
// The library's one 3-vector: a point or a direction as three doubles, and the
// small arithmetic on it that geometry code everywhere needs (inexact
// constructions; decisions that need exactness use geom/predicates.h). Inline
// so that the metric and smoothing kernels stay branch-light loops over plain
// doubles; every operation is written out component by component, so its
// rounding is fixed by this file.

#include <array>
#include <cmath>

namespace pam {

using Vec3 = std::array<double, 3>;

inline Vec3 to_vec3(const double* p) { return {p[0], p[1], p[2]}; }

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double squared_norm(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(a - b); }
// det[a, b, c] with a, b, c as columns: six times the signed volume of the
// tetrahedron (origin, a, b, c).
inline double det3(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }
// a / |a|, or the zero vector for a zero a.
inline Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : Vec3{0, 0, 0};
}

// Angle between two vectors in radians, accurate near 0 and pi (atan2 of the
// cross and dot products rather than acos of a rounded cosine).
inline double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

constexpr double kDegreesPerRadian = 57.29577951308232;

// Smallest distance between segments [p0,p1] and [q0,q1]; the closest
// points go to *on_p and *on_q when given.
double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, Vec3* on_p = nullptr,
                        Vec3* on_q = nullptr);

}  // namespace pam
