#include "smooth/tet_patch.h"

#include <cmath>
#include <limits>

#include "smooth/cube_root.h"

namespace pam::smooth {

bool TetPatch::build(const Mesh& mesh, const SmoothingDomain& domain, Index node) {
  tets_.clear();
  if (domain.frame() != OrientationFrame::Volume) return false;
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  x0_ = to_vec3(mesh.point(node));
  tets_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const ElementView v = domain.view(mesh, elems[i]);
    if (v.type != ElementType::Tetrahedron) {
      tets_.clear();
      return false;
    }
    Vec3 p[4];
    int local = -1;
    for (int k = 0; k < 4; ++k) {
      p[k] = to_vec3(mesh.point(v.nodes[k]));
      if (v.nodes[k] == node) local = k;
    }
    if (local < 0) {
      tets_.clear();
      return false;
    }
    // det = (p1 - p0) . ((p2 - p0) x (p3 - p0)), as corner_jacobians forms it.
    const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
    Tet t;
    t.det0 = det3(e1, e2, e3);
    const Vec3 g1 = cross(e2, e3), g2 = cross(e3, e1), g3 = cross(e1, e2);
    switch (local) {
      case 0: t.g = -1.0 * (g1 + g2 + g3); break;
      case 1: t.g = g1; break;
      case 2: t.g = g2; break;
      default: t.g = g3; break;
    }
    Vec3 q[3];
    int j = 0;
    for (int k = 0; k < 4; ++k)
      if (k != local) q[j++] = p[k];
    const Vec3 r0 = x0_ - q[0], r1 = x0_ - q[1], r2 = x0_ - q[2];
    t.r = r0 + r1 + r2;
    t.f0 = squared_norm(q[1] - q[0]) + squared_norm(q[2] - q[0]) + squared_norm(q[2] - q[1]) + squared_norm(r0) +
           squared_norm(r1) + squared_norm(r2);
    tets_.push_back(t);
  }
  return true;
}

double TetPatch::distortion(const Vec3& x) const {
  const Vec3 dx = x - x0_;
  const double dx3 = 3.0 * squared_norm(dx);
  double sum = 0;
  for (const Tet& t : tets_) {
    const double d = t.det0 + dot(t.g, dx);
    if (!(d > 0)) return std::numeric_limits<double>::infinity();
    const double f = t.f0 + 2.0 * dot(t.r, dx) + dx3;
    // eta = f / (12 (3V)^(2/3)) with 3V = d / 2, as inverse_mean_ratio.
    const double eta = f / (12.0 * cube_root(0.25 * d * d));
    sum += eta * eta;
  }
  return sum;
}

Vec3 TetPatch::distortion_gradient(const Vec3& x) const {
  const Vec3 dx = x - x0_;
  const double dx3 = 3.0 * squared_norm(dx);
  Vec3 sum{0, 0, 0};
  for (const Tet& t : tets_) {
    const double d = t.det0 + dot(t.g, dx);
    if (!(d > 0)) {
      const double inf = std::numeric_limits<double>::infinity();
      return {inf, inf, inf};
    }
    const double f = t.f0 + 2.0 * dot(t.r, dx) + dx3;
    const double eta = f / (12.0 * cube_root(0.25 * d * d));
    const Vec3 df = 2.0 * (3.0 * dx + t.r);
    // d eta = eta (df / f - (2/3) dd / d); the patch sums d(eta^2) = 2 eta d eta.
    const Vec3 deta = eta * ((1.0 / f) * df - (2.0 / 3.0 / d) * t.g);
    sum = sum + (2.0 * eta) * deta;
  }
  return sum;
}

bool TetPatch::distortion_derivatives(const Vec3& x, double* value, Vec3* gradient, double hessian[3][3]) const {
  const Vec3 dx = x - x0_;
  const double dx3 = 3.0 * squared_norm(dx);
  const Vec3 dx_3 = 3.0 * dx;
  double sum = 0;
  Vec3 grad{0, 0, 0};
  double h[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (const Tet& t : tets_) {
    const double d = t.det0 + dot(t.g, dx);
    if (!(d > 0)) return false;
    const double f = t.f0 + 2.0 * dot(t.r, dx) + dx3;
    const double eta = f / (12.0 * cube_root(0.25 * d * d));
    const double phi = eta * eta;
    // With u = grad ln eta = df / f - (2/3) g / d and
    // L = hess ln eta = 6 I / f - df df^T / f^2 + (2/3) g g^T / d^2,
    // phi = eta^2 has gradient 2 phi u and Hessian 2 phi (2 u u^T + L).
    const Vec3 df = 2.0 * (dx_3 + t.r);
    const Vec3 u = (1.0 / f) * df - (2.0 / 3.0 / d) * t.g;
    sum += phi;
    grad = grad + (2.0 * phi) * u;
    const double inv_f2 = 1.0 / (f * f), gd = 2.0 / 3.0 / (d * d);
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        const double l = (i == j ? 6.0 / f : 0.0) - df[i] * df[j] * inv_f2 + gd * t.g[i] * t.g[j];
        h[i][j] += 2.0 * phi * (2.0 * u[i] * u[j] + l);
      }
  }
  *value = sum;
  *gradient = grad;
  // The upper triangle, mirrored: symmetric to the last bit.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) hessian[i][j] = i <= j ? h[i][j] : h[j][i];
  return true;
}

}  // namespace pam::smooth
