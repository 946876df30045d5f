#pragma once
// The few 3-vector operations the metric kernels need, kept inline so that the
// kernels stay branch-light loops over plain doubles.

#include <cmath>

namespace pam::quality_detail {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 vec(const double* p) { return {p[0], p[1], p[2]}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm2(Vec3 a) { return dot(a, a); }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
inline double triple(Vec3 a, Vec3 b, Vec3 c) { return dot(a, cross(b, c)); }

// Angle between two vectors in radians, accurate near 0 and pi (atan2 of the
// cross and dot products rather than acos of a rounded cosine).
inline double angle_between(Vec3 a, Vec3 b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

constexpr double kDegreesPerRadian = 57.29577951308232;

}  // namespace pam::quality_detail
