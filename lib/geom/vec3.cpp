#include "geom/vec3.h"

#include <algorithm>

namespace pam {

double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, Vec3* on_p, Vec3* on_q) {
  // Closest points of two segments: minimise |p0 + s d1 - q0 - t d2| over
  // [0,1]^2, clamping s and t in turn.
  Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0, t = 0;
  const double eps = 1e-300;
  if (a <= eps && e <= eps) {
    if (on_p) *on_p = p0;
    if (on_q) *on_q = q0;
    return norm(r);
  }
  if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    double c = dot(d1, r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      double b = dot(d1, d2);
      double denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  Vec3 cp = p0 + s * d1, cq = q0 + t * d2;
  if (on_p) *on_p = cp;
  if (on_q) *on_q = cq;
  return distance(cp, cq);
}

}  // namespace pam
