#include "quality/simplex_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.h"
#include "quality/vec3.h"

namespace pam {

using namespace quality_detail;

namespace {

double clamp_max(double v) { return std::min(v, kMetricMax); }

// Ratio that Verdict would call infinite when the denominator vanishes.
double ratio_or_max(double num, double den) {
  if (!(den > 0)) return kMetricMax;
  return clamp_max(num / den);
}

}  // namespace

TetMetrics tet_metrics(const double* pa, const double* pb, const double* pc, const double* pd) {
  TetMetrics m;
  const Vec3 a = vec(pa), b = vec(pb), c = vec(pc), d = vec(pd);
  const Vec3 u = b - a, v = c - a, w = d - a;            // edges from a
  const Vec3 bc = c - b, bd = d - b, cd = d - c;          // the other three
  const double l2[6] = {norm2(u), norm2(v), norm2(w), norm2(bc), norm2(bd), norm2(cd)};
  double l[6];
  for (int i = 0; i < 6; ++i) l[i] = std::sqrt(l2[i]);
  const double lmin = *std::min_element(l, l + 6);
  const double lmax = *std::max_element(l, l + 6);

  const double det = triple(u, v, w);
  const Sign orientation = orient3d(pa, pb, pc, pd);
  m.validity = orientation == Sign::Negative ? Validity::Inverted
               : orientation == Sign::Zero   ? Validity::Degenerate
                                             : Validity::Valid;
  // The sign comes from the exact predicate; the magnitude from floating
  // point. A rounded det of the wrong sign (a near-flat tet) must not let an
  // inverted element look valid.
  double abs_det = std::fabs(det);
  if (m.validity == Validity::Degenerate) abs_det = 0;
  const double sign = m.validity == Validity::Inverted ? -1.0 : 1.0;
  const double abs_volume = abs_det / 6.0;

  m.jacobian = sign * abs_det;
  m.volume = sign * abs_volume;
  m.edge_ratio = ratio_or_max(lmax, lmin);

  // Face areas (|cross| = twice the area) for the inradius r = 3V / A.
  const double twice_area_sum = norm(cross(u, v)) + norm(cross(u, w)) + norm(cross(v, w)) + norm(cross(bc, bd));
  const double area_sum = 0.5 * twice_area_sum;

  // Circumcentre offset from a: (|u|^2 v x w + |v|^2 w x u + |w|^2 u x v) / (2 det).
  const Vec3 num = l2[0] * cross(v, w) + l2[1] * cross(w, u) + l2[2] * cross(u, v);
  const double num_len = norm(num);

  if (abs_det > 0) {
    const double circumradius = num_len / (2.0 * abs_det);
    const double inradius = 3.0 * abs_volume / area_sum;
    m.radius_edge = ratio_or_max(circumradius, lmin);
    m.radius_ratio = ratio_or_max(circumradius, 3.0 * inradius);
    m.aspect_ratio = ratio_or_max(lmax, 2.0 * std::sqrt(6.0) * inradius);
    const double sum_l2 = l2[0] + l2[1] + l2[2] + l2[3] + l2[4] + l2[5];
    m.mean_ratio = sign * 12.0 * std::cbrt(3.0 * abs_volume * 3.0 * abs_volume) / sum_l2;
    // Edge-length products at each corner (Verdict's scaled Jacobian).
    const double corner[4] = {l[0] * l[1] * l[2], l[0] * l[3] * l[4], l[1] * l[3] * l[5], l[2] * l[4] * l[5]};
    double lp = *std::max_element(corner, corner + 4);
    lp = std::max(lp, abs_det);
    m.scaled_jacobian = sign * std::sqrt(2.0) * abs_det / lp;
  } else {
    m.radius_edge = kMetricMax;
    m.radius_ratio = kMetricMax;
    m.aspect_ratio = kMetricMax;
    m.mean_ratio = 0;
    m.scaled_jacobian = 0;
  }
  if (m.validity == Validity::Inverted) {
    // Exactly inverted but (nearly) flat in floating point, where a value can
    // round or underflow to zero: it still has to read as negative, so that an
    // inverted element never passes a "jacobian > 0" gate.
    for (double* v : {&m.jacobian, &m.volume, &m.mean_ratio, &m.scaled_jacobian})
      if (!(*v < 0)) *v = -std::numeric_limits<double>::min();
  }

  // Dihedral angle at edge (p, q) between the faces through r and s: the
  // angle between the normals e x (r - p) and e x (s - p), both perpendicular
  // to the edge.
  const Vec3 pts[4] = {a, b, c, d};
  static constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                       {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  double dmin = 180.0, dmax = 0.0;
  for (const auto& e : kEdges) {
    const Vec3 dir = pts[e[1]] - pts[e[0]];
    const Vec3 n1 = cross(dir, pts[e[2]] - pts[e[0]]);
    const Vec3 n2 = cross(dir, pts[e[3]] - pts[e[0]]);
    const double angle = angle_between(n1, n2) * kDegreesPerRadian;
    dmin = std::min(dmin, angle);
    dmax = std::max(dmax, angle);
  }
  m.min_dihedral = dmin;
  m.max_dihedral = dmax;
  return m;
}

TriangleMetrics triangle_metrics(const double* pa, const double* pb, const double* pc, bool planar) {
  TriangleMetrics m;
  const Vec3 a = vec(pa), b = vec(pb), c = vec(pc);
  const Vec3 ab = b - a, ac = c - a, bc = c - b;
  const double lab = norm(ab), lac = norm(ac), lbc = norm(bc);
  const double lmin = std::min({lab, lac, lbc});
  const double lmax = std::max({lab, lac, lbc});

  double twice_area;  // unsigned
  double sign = 1.0;
  if (planar) {
    const Sign s = orient2d(pa, pb, pc);
    m.validity = s == Sign::Negative ? Validity::Inverted : s == Sign::Zero ? Validity::Degenerate : Validity::Valid;
    twice_area = std::fabs(ab.x * ac.y - ab.y * ac.x);
    if (m.validity == Validity::Inverted) sign = -1.0;
  } else {
    m.validity = collinear3d(pa, pb, pc) ? Validity::Degenerate : Validity::Valid;
    twice_area = norm(cross(ab, ac));
  }
  if (m.validity == Validity::Degenerate) twice_area = 0;
  const double area = 0.5 * twice_area;
  m.area = sign * area;
  m.edge_ratio = ratio_or_max(lmax, lmin);

  const double angle_a = angle_between(ab, ac);
  const double angle_b = angle_between(a - b, bc);
  const double angle_c = angle_between(a - c, b - c);
  m.min_angle = std::min({angle_a, angle_b, angle_c}) * kDegreesPerRadian;
  m.max_angle = std::max({angle_a, angle_b, angle_c}) * kDegreesPerRadian;

  if (area > 0) {
    const double circumradius = lab * lac * lbc / (4.0 * area);
    m.radius_edge = ratio_or_max(circumradius, lmin);
    m.aspect_ratio = ratio_or_max(lmax * (lab + lac + lbc), 4.0 * std::sqrt(3.0) * area);
    const double corner = std::max({lab * lac, lab * lbc, lac * lbc});
    m.scaled_jacobian = sign * (2.0 / std::sqrt(3.0)) * twice_area / corner;
  } else {
    m.radius_edge = kMetricMax;
    m.aspect_ratio = kMetricMax;
    m.scaled_jacobian = 0;
  }
  if (m.validity == Validity::Inverted)
    for (double* v : {&m.area, &m.scaled_jacobian})
      if (!(*v < 0)) *v = -std::numeric_limits<double>::min();
  return m;
}

}  // namespace pam
