#include "quality/hex_quad_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.h"
#include "geom/vec3.h"
#include "quality/simplex_metrics.h"

namespace pam {

const int kHexCornerFrames[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                    {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};

namespace {

double ratio_or_max(double num, double den) {
  if (!(den > 0)) return kMetricMax;
  return std::min(num / den, kMetricMax);
}

// Makes the signed Jacobian-type values agree with the exact validity: an
// inverted element never shows a non-negative Jacobian, a degenerate one
// never a positive one.
void match_sign(Validity validity, double& value) {
  // A rounded zero still has to read as negative: the smallest normal double.
  if (validity == Validity::Inverted && value >= 0) value = value > 0 ? -value : -std::numeric_limits<double>::min();
  if (validity == Validity::Degenerate && value > 0) value = 0;
}

}  // namespace

QuadMetrics quad_metrics(const double* const p[4], bool planar) {
  QuadMetrics m;
  Vec3 x[4];
  for (int i = 0; i < 4; ++i) x[i] = to_vec3(p[i]);
  const Vec3 e[4] = {x[1] - x[0], x[2] - x[1], x[3] - x[2], x[0] - x[3]};
  double l2[4], l[4];
  for (int i = 0; i < 4; ++i) {
    l2[i] = squared_norm(e[i]);
    l[i] = std::sqrt(l2[i]);
  }
  const double lmin = std::min({l[0], l[1], l[2], l[3]});
  const double lmax = std::max({l[0], l[1], l[2], l[3]});

  // Corner i lies between edge i-1 (incoming) and edge i (outgoing).
  const Vec3 corner_normal[4] = {cross(e[3], e[0]), cross(e[0], e[1]), cross(e[1], e[2]), cross(e[2], e[3])};
  const Vec3 axis1 = x[1] + x[2] - x[3] - x[0];
  const Vec3 axis2 = x[2] + x[3] - x[0] - x[1];
  Vec3 ref{0, 0, 1};
  bool has_normal = true;
  if (!planar) {
    const Vec3 n = cross(e[0] - e[2], e[1] - e[3]);
    const double len = norm(n);
    has_normal = len > 0;
    ref = has_normal ? (1.0 / len) * n : Vec3{0, 0, 0};
  }
  double alpha[4];
  for (int i = 0; i < 4; ++i) alpha[i] = dot(ref, corner_normal[i]);

  if (planar) {
    bool inverted = false, degenerate = false;
    for (int i = 0; i < 4; ++i) {
      const Sign s = orient2d(p[(i + 3) % 4], p[i], p[(i + 1) % 4]);
      inverted |= s == Sign::Negative;
      degenerate |= s == Sign::Zero;
    }
    m.validity = inverted ? Validity::Inverted : degenerate ? Validity::Degenerate : Validity::Valid;
  } else {
    bool degenerate = !has_normal;
    for (int i = 0; i < 4; ++i) degenerate |= collinear3d(p[(i + 3) % 4], p[i], p[(i + 1) % 4]);
    const double amin = std::min({alpha[0], alpha[1], alpha[2], alpha[3]});
    m.validity = degenerate ? Validity::Degenerate : amin < 0 ? Validity::Inverted : Validity::Valid;
  }

  m.jacobian = std::min({alpha[0], alpha[1], alpha[2], alpha[3]});
  m.area = 0.25 * (alpha[0] + alpha[1] + alpha[2] + alpha[3]);
  m.edge_ratio = ratio_or_max(lmax, lmin);

  if (lmin > 0) {
    double sj = kMetricMax, shape = kMetricMax;
    for (int i = 0; i < 4; ++i) {
      const int prev = (i + 3) % 4;
      sj = std::min(sj, alpha[i] / (l[i] * l[prev]));
      shape = std::min(shape, 2.0 * alpha[i] / (l2[i] + l2[prev]));
    }
    m.scaled_jacobian = sj;
    m.shape = shape > 0 ? shape : 0;
  } else {
    m.scaled_jacobian = 0;
    m.shape = 0;
  }

  double condition = 0;
  for (int i = 0; i < 4; ++i) {
    const int prev = (i + 3) % 4;
    condition = std::max(condition, alpha[i] > 0 ? (l2[i] + l2[prev]) / (2.0 * alpha[i]) : kMetricMax);
  }
  m.condition = std::min(condition, kMetricMax);

  const double len1 = norm(axis1), len2 = norm(axis2);
  m.skew = (len1 > 0 && len2 > 0) ? std::fabs(dot(axis1, axis2)) / (len1 * len2) : 0;
  const Vec3 cross_derivative = x[0] + x[2] - x[1] - x[3];
  m.taper = ratio_or_max(norm(cross_derivative), std::min(len1, len2));
  const double diagonal = std::max(norm(x[2] - x[0]), norm(x[3] - x[1]));
  m.stretch = diagonal > 0 ? std::sqrt(2.0) * lmin / diagonal : kMetricMax;

  match_sign(m.validity, m.jacobian);
  match_sign(m.validity, m.scaled_jacobian);
  if (m.validity != Validity::Valid) m.shape = 0;
  return m;
}

HexMetrics hex_metrics(const double* const p[8]) {
  HexMetrics m;
  Vec3 x[8];
  for (int i = 0; i < 8; ++i) x[i] = to_vec3(p[i]);

  bool inverted = false, degenerate = false;
  for (const auto& f : kHexCornerFrames) {
    const Sign s = orient3d(p[f[0]], p[f[1]], p[f[2]], p[f[3]]);
    inverted |= s == Sign::Negative;
    degenerate |= s == Sign::Zero;
  }
  m.validity = inverted ? Validity::Inverted : degenerate ? Validity::Degenerate : Validity::Valid;

  static constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                        {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  double lmin = kMetricMax, lmax = 0;
  for (const auto& e : kEdges) {
    const double len = norm(x[e[1]] - x[e[0]]);
    lmin = std::min(lmin, len);
    lmax = std::max(lmax, len);
  }
  m.edge_ratio = ratio_or_max(lmax, lmin);
  const double diagonal = std::max({norm(x[6] - x[0]), norm(x[4] - x[2]), norm(x[7] - x[1]), norm(x[5] - x[3])});
  m.stretch = diagonal > 0 ? std::sqrt(3.0) * lmin / diagonal : kMetricMax;

  // Principal axes at the centre (sums of the four parallel edges).
  const Vec3 axis1 = (x[1] + x[2] + x[5] + x[6]) - (x[0] + x[3] + x[4] + x[7]);
  const Vec3 axis2 = (x[2] + x[3] + x[6] + x[7]) - (x[0] + x[1] + x[4] + x[5]);
  const Vec3 axis3 = (x[4] + x[5] + x[6] + x[7]) - (x[0] + x[1] + x[2] + x[3]);
  const Vec3 cross12 = (x[0] + x[2] + x[4] + x[6]) - (x[1] + x[3] + x[5] + x[7]);
  const Vec3 cross13 = (x[0] + x[3] + x[5] + x[6]) - (x[1] + x[2] + x[4] + x[7]);
  const Vec3 cross23 = (x[0] + x[1] + x[6] + x[7]) - (x[2] + x[3] + x[4] + x[5]);
  const double a1 = norm(axis1), a2 = norm(axis2), a3 = norm(axis3);

  if (a1 > 0 && a2 > 0 && a3 > 0) {
    m.skew = std::max({std::fabs(dot(axis1, axis2)) / (a1 * a2), std::fabs(dot(axis1, axis3)) / (a1 * a3),
                       std::fabs(dot(axis2, axis3)) / (a2 * a3)});
  } else {
    m.skew = kMetricMax;
  }
  m.taper = std::max({ratio_or_max(norm(cross12), std::min(a1, a2)), ratio_or_max(norm(cross13), std::min(a1, a3)),
                      ratio_or_max(norm(cross23), std::min(a2, a3))});

  // Jacobians at the centre (axes are twice the derivative, hence / 64 for a
  // determinant comparable with the corners') and at the eight corners.
  const double centre_det = det3(axis1, axis2, axis3);
  double jacobian = centre_det / 64.0;
  double scaled = (a1 > 0 && a2 > 0 && a3 > 0) ? centre_det / (a1 * a2 * a3) : 0;
  double shape = kMetricMax;
  double condition = 0;
  bool zero_edge = !(a1 > 0 && a2 > 0 && a3 > 0);
  for (const auto& f : kHexCornerFrames) {
    const Vec3 u = x[f[1]] - x[f[0]], v = x[f[2]] - x[f[0]], w = x[f[3]] - x[f[0]];
    const double det = det3(u, v, w);
    const double lu2 = squared_norm(u), lv2 = squared_norm(v), lw2 = squared_norm(w);
    jacobian = std::min(jacobian, det);
    if (lu2 > 0 && lv2 > 0 && lw2 > 0) {
      scaled = std::min(scaled, det / std::sqrt(lu2 * lv2 * lw2));
    } else {
      zero_edge = true;
    }
    const double frob2 = lu2 + lv2 + lw2;
    shape = std::min(shape, det > 0 ? 3.0 * std::cbrt(det * det) / frob2 : 0.0);
    if (det > 0) {
      const double cof2 = squared_norm(cross(u, v)) + squared_norm(cross(v, w)) + squared_norm(cross(w, u));
      condition = std::max(condition, std::sqrt(frob2 * cof2) / det / 3.0);
    } else {
      condition = kMetricMax;
    }
  }
  m.jacobian = jacobian;
  m.scaled_jacobian = zero_edge ? 0 : scaled;
  m.shape = shape;
  m.condition = std::min(condition, kMetricMax);

  // Volume: each face split into four triangles around its centre, each
  // coned to the cell centre. Faces are listed with outward normals.
  static constexpr int kFaces[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                                       {3, 0, 4, 7}, {3, 2, 1, 0}, {4, 5, 6, 7}};
  Vec3 centre{0, 0, 0};
  for (const Vec3& q : x) centre = centre + q;
  centre = 0.125 * centre;
  double six_volume = 0;
  for (const auto& f : kFaces) {
    const Vec3 fc = 0.25 * (x[f[0]] + x[f[1]] + x[f[2]] + x[f[3]]);
    for (int s = 0; s < 4; ++s)
      six_volume += det3(x[f[s]] - centre, x[f[(s + 1) % 4]] - centre, fc - centre);
  }
  m.volume = six_volume / 6.0;

  match_sign(m.validity, m.jacobian);
  match_sign(m.validity, m.scaled_jacobian);
  return m;
}

}  // namespace pam
