#include "quality/simplex_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.h"
#include "geom/vec3.h"

namespace pam {

namespace {

double clamp_max(double v) { return std::min(v, kMetricMax); }

// Ratio that Verdict would call infinite when the denominator vanishes.
double ratio_or_max(double num, double den) {
  if (!(den > 0)) return kMetricMax;
  return clamp_max(num / den);
}

}  // namespace

namespace {

// The quantities of a tet every metric starts from; tet_metrics and the
// single-metric functions below share them, so a metric has one definition.
struct TetCore {
  const double* pts[4];  // the corners as given (the degenerate dihedrals read them)
  Vec3 u, v, w, bc, bd, cd;  // edges from a; the other three
  Vec3 uv, uw, vw;           // u x v, u x w, v x w: the determinant's, the circumradius's and the dihedrals'
  double l2[6];
  double lmin, lmax;
  double det;      // det3(u, v, w), as rounded
  double abs_det;  // |det|, 0 when the exact predicate says degenerate
  double sign;     // -1 for an inverted tet
  Validity validity;
};

// known_positive: the caller has the exact predicate's answer already (Positive).
TetCore tet_core(const double* pa, const double* pb, const double* pc, const double* pd, bool known_positive = false) {
  TetCore k;
  const Vec3 a = to_vec3(pa), b = to_vec3(pb), c = to_vec3(pc), d = to_vec3(pd);
  k.pts[0] = pa, k.pts[1] = pb, k.pts[2] = pc, k.pts[3] = pd;
  k.u = b - a, k.v = c - a, k.w = d - a;
  k.bc = c - b, k.bd = d - b, k.cd = d - c;
  const double l2[6] = {squared_norm(k.u),  squared_norm(k.v),  squared_norm(k.w),
                        squared_norm(k.bc), squared_norm(k.bd), squared_norm(k.cd)};
  for (int i = 0; i < 6; ++i) k.l2[i] = l2[i];
  // The shortest and longest edge as the smallest and largest of the six
  // lengths: sqrt is correctly rounded and monotone, so the root of the
  // smallest square is the smallest root (metrics_of takes the six roots).
  k.lmin = std::sqrt(*std::min_element(k.l2, k.l2 + 6));
  k.lmax = std::sqrt(*std::max_element(k.l2, k.l2 + 6));
  k.uv = cross(k.u, k.v), k.uw = cross(k.u, k.w), k.vw = cross(k.v, k.w);
  k.det = dot(k.u, k.vw);  // det3(u, v, w), as it computes it
  const Sign orientation = known_positive ? Sign::Positive : orient3d(pa, pb, pc, pd);
  k.validity = orientation == Sign::Negative ? Validity::Inverted
               : orientation == Sign::Zero   ? Validity::Degenerate
                                             : Validity::Valid;
  // The sign comes from the exact predicate; the magnitude from floating
  // point. A rounded det of the wrong sign (a near-flat tet) must not let an
  // inverted element look valid.
  k.abs_det = k.validity == Validity::Degenerate ? 0 : std::fabs(k.det);
  k.sign = k.validity == Validity::Inverted ? -1.0 : 1.0;
  return k;
}

double circumradius_of(const TetCore& k) {
  // Circumcentre offset from a: (|u|^2 v x w + |v|^2 w x u + |w|^2 u x v) / (2 det).
  // w x u is -(u x w) exactly but for the sign of a zero component, which
  // the norm does not see (a zero term adds nothing to a non-zero one).
  const Vec3 wu{-k.uw[0], -k.uw[1], -k.uw[2]};
  const Vec3 num = k.l2[0] * k.vw + k.l2[1] * wu + k.l2[2] * k.uv;
  return norm(num) / (2.0 * k.abs_det);
}

double radius_edge_of(const TetCore& k) {
  return k.abs_det > 0 ? ratio_or_max(circumradius_of(k), k.lmin) : kMetricMax;
}

// Smallest and largest dihedral angles, in degrees. The angle at edge
// (p, q) between the faces through r and s is the angle between the normals
// e x (r - p) and e x (s - p), atan2(|n1 x n2|, n1 . n2); it falls as its
// cosine rises, so the extremes are picked by cosine and only those two go
// through atan2 (refine measures every tet it touches).
constexpr int kDihedralEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                      {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

// The same, each normal computed from the points as its edge gives it: the
// case where a normal vanishes, where atan2(0, +-0) is 0 or 180 by the sign
// of a zero, which no cosine orders; all six are measured as they are.
void dihedral_extremes_degenerate(const TetCore& k, double* dmin, double* dmax) {
  const Vec3 pts[4] = {to_vec3(k.pts[0]), to_vec3(k.pts[1]), to_vec3(k.pts[2]), to_vec3(k.pts[3])};
  double lo = 180.0, hi = 0.0;
  for (const auto& e : kDihedralEdges) {
    const Vec3 dir = pts[e[1]] - pts[e[0]];
    const double angle =
        angle_between(cross(dir, pts[e[2]] - pts[e[0]]), cross(dir, pts[e[3]] - pts[e[0]])) * kDegreesPerRadian;
    lo = std::min(lo, angle);
    hi = std::max(hi, angle);
  }
  if (dmin) *dmin = lo;
  if (dmax) *dmax = hi;
}

// Which edges have the smallest and largest dihedral angle, picked by
// cosine, with the two numbers atan2 takes for each; degenerate when a
// normal vanishes (then dihedral_extremes_degenerate measures them).
struct DihedralPick {
  double sine_min = 0, cosine_min = 0, sine_max = 0, cosine_max = 0;
  bool degenerate = false;
};

DihedralPick pick_dihedrals(const TetCore& k) {
  // The twelve normals from eight cross products of the core's edge
  // vectors: each edge's own e x (r - p) is one of them or its negation,
  // exactly (IEEE subtraction and products are symmetric; P0 - P1 is
  // -(P1 - P0)), but for the sign of a zero component. That sign changes
  // no |n1 x n2| and at most the sign of a zero n1 . n2, and atan2(s, +-0)
  // is 90 degrees for s > 0; s and the dot both zero is the degenerate
  // case, measured from the points as before. A negated normal negates
  // the dot and leaves |n1 x n2|, so each edge takes the unsigned products
  // and the sign of its dot:
  //   (0,1): u x v, u x w;       (0,2): -(u x v), v x w;   (0,3): -(u x w), -(v x w);
  //   (1,2): -(bc x u), bc x bd; (1,3): -(bd x u), -(bc x bd); (2,3): -(cd x v), -(cd x bc).
  const Vec3 &uv = k.uv, &uw = k.uw, &vw = k.vw;
  const Vec3 bcu = cross(k.bc, k.u), bcbd = cross(k.bc, k.bd), bdu = cross(k.bd, k.u);
  const Vec3 cdv = cross(k.cd, k.v), cdbc = cross(k.cd, k.bc);
  double sines[6], cosines[6];
  int smallest = 0, largest = 0;
  double cos_max = -2, cos_min = 2;
  bool degenerate = false;
  // Edge i with the unsigned products x, y (the dot negated when one of
  // its normals is): written out per edge, which the compiler unrolls.
  const auto edge = [&](int i, const Vec3& x, const Vec3& y, bool negated) {
    const double s = norm(cross(x, y));
    const double d = dot(x, y);
    const double c = negated ? -d : d;
    const double h = std::sqrt(s * s + c * c);
    degenerate = degenerate || !(h > 0);
    sines[i] = s;
    cosines[i] = c;
    const double cosine = h > 0 ? c / h : 1.0;
    if (cosine > cos_max) cos_max = cosine, smallest = i;
    if (cosine < cos_min) cos_min = cosine, largest = i;
  };
  edge(0, uv, uw, false);
  edge(1, uv, vw, true);
  edge(2, uw, vw, false);
  edge(3, bcu, bcbd, true);
  edge(4, bdu, bcbd, false);
  edge(5, cdv, cdbc, false);
  return {sines[smallest], cosines[smallest], sines[largest], cosines[largest], degenerate};
}

// angle_between's atan2 of the same two numbers.
double min_dihedral_of(const TetCore& k, const DihedralPick& p) {
  if (p.degenerate) {
    double d = 0;
    dihedral_extremes_degenerate(k, &d, nullptr);
    return d;
  }
  return std::min(180.0, std::atan2(p.sine_min, p.cosine_min) * kDegreesPerRadian);
}

double max_dihedral_of(const TetCore& k, const DihedralPick& p) {
  if (p.degenerate) {
    double d = 0;
    dihedral_extremes_degenerate(k, nullptr, &d);
    return d;
  }
  return std::max(0.0, std::atan2(p.sine_max, p.cosine_max) * kDegreesPerRadian);
}

void dihedral_extremes(const TetCore& k, double* dmin, double* dmax) {
  const DihedralPick p = pick_dihedrals(k);
  if (p.degenerate) return dihedral_extremes_degenerate(k, dmin, dmax);
  if (dmin) *dmin = min_dihedral_of(k, p);
  if (dmax) *dmax = max_dihedral_of(k, p);
}

// Every figure of tet_metrics from a tet's core but the dihedral angles.
TetMetrics metrics_but_dihedrals_of(const TetCore& k) {
  TetMetrics m;
  const double* l2 = k.l2;
  double l[6];
  for (int i = 0; i < 6; ++i) l[i] = std::sqrt(l2[i]);
  m.validity = k.validity;
  const double abs_det = k.abs_det;
  const double sign = k.sign;
  const double abs_volume = abs_det / 6.0;

  m.jacobian = sign * abs_det;
  m.volume = sign * abs_volume;
  m.edge_ratio = ratio_or_max(k.lmax, k.lmin);

  // Face areas (|cross| = twice the area) for the inradius r = 3V / A.
  const double twice_area_sum =
      norm(cross(k.u, k.v)) + norm(cross(k.u, k.w)) + norm(cross(k.v, k.w)) + norm(cross(k.bc, k.bd));
  const double area_sum = 0.5 * twice_area_sum;

  if (abs_det > 0) {
    const double circumradius = circumradius_of(k);
    const double inradius = 3.0 * abs_volume / area_sum;
    m.radius_edge = radius_edge_of(k);
    m.radius_ratio = ratio_or_max(circumradius, 3.0 * inradius);
    m.aspect_ratio = ratio_or_max(k.lmax, 2.0 * std::sqrt(6.0) * inradius);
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
  return m;
}

// Every figure of tet_metrics from a tet's core.
TetMetrics metrics_of(const TetCore& k) {
  TetMetrics m = metrics_but_dihedrals_of(k);
  dihedral_extremes(k, &m.min_dihedral, &m.max_dihedral);
  return m;
}

}  // namespace

TetMetrics tet_metrics(const double* a, const double* b, const double* c, const double* d) {
  return metrics_of(tet_core(a, b, c, d));
}

TetMetrics tet_metrics_of_positive(const double* a, const double* b, const double* c, const double* d) {
  return metrics_of(tet_core(a, b, c, d, true));
}

double tet_radius_edge_only(const double* a, const double* b, const double* c, const double* d) {
  return radius_edge_of(tet_core(a, b, c, d));
}

double tet_radius_edge_only_of_positive(const double* a, const double* b, const double* c, const double* d) {
  return radius_edge_of(tet_core(a, b, c, d, true));
}

TetMetrics tet_radius_and_angles(const double* a, const double* b, const double* c, const double* d) {
  const TetCore k = tet_core(a, b, c, d);
  TetMetrics m;
  m.validity = k.validity;
  m.edge_ratio = ratio_or_max(k.lmax, k.lmin);
  m.radius_edge = k.abs_det > 0 ? radius_edge_of(k) : kMetricMax;
  dihedral_extremes(k, &m.min_dihedral, &m.max_dihedral);
  return m;
}

namespace {

TetMetrics radius_and_min_dihedral_of(const TetCore& k) {
  TetMetrics m;
  m.validity = k.validity;
  m.edge_ratio = ratio_or_max(k.lmax, k.lmin);
  m.radius_edge = k.abs_det > 0 ? radius_edge_of(k) : kMetricMax;
  dihedral_extremes(k, &m.min_dihedral, nullptr);
  return m;
}

}  // namespace

TetMetrics tet_radius_and_min_dihedral(const double* a, const double* b, const double* c, const double* d) {
  return radius_and_min_dihedral_of(tet_core(a, b, c, d));
}

TetMetrics tet_radius_and_min_dihedral_of_positive(const double* a, const double* b, const double* c, const double* d) {
  return radius_and_min_dihedral_of(tet_core(a, b, c, d, true));
}

TetMetrics tet_metrics_of_positive_unless(const double* a, const double* b, const double* c, const double* d, bool all,
                                          double max_radius_edge, double min_dihedral_above, bool* rejected) {
  const TetCore k = tet_core(a, b, c, d, true);
  TetMetrics m;
  m.validity = k.validity;
  // As metrics_of and radius_and_min_dihedral_of have it: radius_edge_of
  // is kMetricMax for a flat tet too.
  m.radius_edge = radius_edge_of(k);
  *rejected = true;
  if (m.radius_edge > max_radius_edge) return m;
  const DihedralPick p = pick_dihedrals(k);
  m.min_dihedral = min_dihedral_of(k, p);
  if (m.min_dihedral <= min_dihedral_above) return m;
  *rejected = false;
  if (!all) {
    m.edge_ratio = ratio_or_max(k.lmax, k.lmin);
    return m;
  }
  const double min_dihedral = m.min_dihedral;
  m = metrics_but_dihedrals_of(k);
  m.min_dihedral = min_dihedral;
  m.max_dihedral = max_dihedral_of(k, p);
  return m;
}

double tet_min_dihedral_only(const double* a, const double* b, const double* c, const double* d) {
  double dmin = 0;
  dihedral_extremes(tet_core(a, b, c, d), &dmin, nullptr);
  return dmin;
}

namespace {

// The quantities of a triangle its metrics start from (as TetCore for tets).
struct TriangleCore {
  Vec3 a, b, c;
  Vec3 ab, ac, bc;
  double lab, lac, lbc, lmin, lmax;
  double twice_area;  // unsigned; 0 when the exact predicate says degenerate
  double area;
  double sign;  // -1 for an inverted planar triangle
  Validity validity;
};

TriangleCore triangle_core(const double* pa, const double* pb, const double* pc, bool planar) {
  TriangleCore k;
  k.a = to_vec3(pa), k.b = to_vec3(pb), k.c = to_vec3(pc);
  k.ab = k.b - k.a, k.ac = k.c - k.a, k.bc = k.c - k.b;
  k.lab = norm(k.ab), k.lac = norm(k.ac), k.lbc = norm(k.bc);
  k.lmin = std::min({k.lab, k.lac, k.lbc});
  k.lmax = std::max({k.lab, k.lac, k.lbc});
  k.sign = 1.0;
  if (planar) {
    const Sign s = orient2d(pa, pb, pc);
    k.validity = s == Sign::Negative ? Validity::Inverted : s == Sign::Zero ? Validity::Degenerate : Validity::Valid;
    k.twice_area = std::fabs(k.ab[0] * k.ac[1] - k.ab[1] * k.ac[0]);
    if (k.validity == Validity::Inverted) k.sign = -1.0;
  } else {
    k.validity = collinear3d(pa, pb, pc) ? Validity::Degenerate : Validity::Valid;
    k.twice_area = norm(cross(k.ab, k.ac));
  }
  if (k.validity == Validity::Degenerate) k.twice_area = 0;
  k.area = 0.5 * k.twice_area;
  return k;
}

double triangle_radius_edge_of(const TriangleCore& k) {
  if (!(k.area > 0)) return kMetricMax;
  const double circumradius = k.lab * k.lac * k.lbc / (4.0 * k.area);
  return ratio_or_max(circumradius, k.lmin);
}

}  // namespace

TriangleMetrics triangle_metrics(const double* pa, const double* pb, const double* pc, bool planar) {
  TriangleMetrics m;
  const TriangleCore k = triangle_core(pa, pb, pc, planar);
  const Vec3 &a = k.a, &b = k.b, &c = k.c;
  const Vec3 &ab = k.ab, &ac = k.ac, &bc = k.bc;
  const double lab = k.lab, lac = k.lac, lbc = k.lbc;
  const double lmin = k.lmin, lmax = k.lmax;
  const double twice_area = k.twice_area, area = k.area, sign = k.sign;
  m.validity = k.validity;
  m.area = sign * area;
  m.edge_ratio = ratio_or_max(lmax, lmin);

  const double angle_a = angle_between(ab, ac);
  const double angle_b = angle_between(a - b, bc);
  const double angle_c = angle_between(a - c, b - c);
  m.min_angle = std::min({angle_a, angle_b, angle_c}) * kDegreesPerRadian;
  m.max_angle = std::max({angle_a, angle_b, angle_c}) * kDegreesPerRadian;

  if (area > 0) {
    m.radius_edge = triangle_radius_edge_of(k);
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

double triangle_radius_edge_only(const double* a, const double* b, const double* c, bool planar) {
  return triangle_radius_edge_of(triangle_core(a, b, c, planar));
}

}  // namespace pam
