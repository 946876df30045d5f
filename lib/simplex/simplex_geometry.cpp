#include "simplex/simplex_geometry.h"

#include <algorithm>
#include <cmath>

#include "quality/simplex_metrics.h"

namespace pam::simplex {

namespace {

Point sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point cross(const Point& u, const Point& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}
double dot(const Point& u, const Point& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }

}  // namespace

Point tet_circumcenter(const double* a, const double* b, const double* c, const double* d) {
  const Point u = sub(b, a), v = sub(c, a), w = sub(d, a);
  const Point vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  const double den = 2.0 * dot(u, vw);
  const double lu = dot(u, u), lv = dot(v, v), lw = dot(w, w);
  Point r;
  for (int i = 0; i < 3; ++i) r[i] = a[i] + (lu * vw[i] + lv * wu[i] + lw * uv[i]) / den;
  return r;
}

Point triangle_circumcenter(const double* a, const double* b, const double* c) {
  const Point u = sub(b, a), v = sub(c, a);
  const Point w = cross(u, v);
  const double lu = dot(u, u), lv = dot(v, v);
  const Point m{lu * v[0] - lv * u[0], lu * v[1] - lv * u[1], lu * v[2] - lv * u[2]};
  const Point x = cross(m, w);
  const double den = 2.0 * dot(w, w);
  return {a[0] + x[0] / den, a[1] + x[1] / den, a[2] + x[2] / den};
}

double tet_radius_edge(const double* a, const double* b, const double* c, const double* d) {
  return tet_radius_edge_only(a, b, c, d);
}

double tet_min_dihedral(const double* a, const double* b, const double* c, const double* d) {
  return tet_min_dihedral_only(a, b, c, d);
}

double tet_longest_edge(const double* a, const double* b, const double* c, const double* d) {
  const double m = std::max({dist2(a, b), dist2(a, c), dist2(a, d), dist2(b, c), dist2(b, d), dist2(c, d)});
  return std::sqrt(m);
}

double tet_shortest_edge(const double* a, const double* b, const double* c, const double* d) {
  const double m = std::min({dist2(a, b), dist2(a, c), dist2(a, d), dist2(b, c), dist2(b, d), dist2(c, d)});
  return std::sqrt(m);
}

std::array<double, 4> tet_barycentric(const double* a, const double* b, const double* c, const double* d,
                                      const double* p) {
  auto vol = [](const double* x, const double* y, const double* z, const double* q) {
    return dot(sub(y, x), cross(sub(z, x), sub(q, x)));
  };
  const double v = vol(a, b, c, d);
  return {vol(p, b, c, d) / v, vol(a, p, c, d) / v, vol(a, b, p, d) / v, vol(a, b, c, p) / v};
}

std::array<double, 3> triangle_barycentric(const double* a, const double* b, const double* c, const double* p) {
  const Point n = cross(sub(b, a), sub(c, a));
  const double nn = dot(n, n);
  const double la = dot(n, cross(sub(c, b), sub(p, b))) / nn;
  const double lb = dot(n, cross(sub(a, c), sub(p, c))) / nn;
  return {la, lb, 1.0 - la - lb};
}

bool inside_diametral_ball(const double* a, const double* b, const double* p) {
  // p sees ab at an obtuse angle exactly when it is inside the ball.
  return dot(sub(a, p), sub(b, p)) < 0.0;
}

bool inside_equatorial_sphere(const double* a, const double* b, const double* c, const double* p) {
  const Point cc = triangle_circumcenter(a, b, c);
  return dist2(cc.data(), p) < dist2(cc.data(), a) * (1.0 - 1e-12);
}

}  // namespace pam::simplex
