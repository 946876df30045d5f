#include "quality/simplex_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geom/vec3.h"

namespace pam {
namespace {

// Regular tetrahedron with edge 2 sqrt(2), positively oriented, exact in doubles.
const double kA[3] = {1, 1, 1}, kB[3] = {1, -1, -1}, kC[3] = {-1, -1, 1}, kD[3] = {-1, 1, -1};

TEST(QualitySimplexMetrics, RegularTetHasTheDocumentedIdealValues) {
  const TetMetrics m = tet_metrics(kA, kB, kC, kD);
  EXPECT_EQ(m.validity, Validity::Valid);
  EXPECT_NEAR(m.radius_edge, std::sqrt(6.0) / 4.0, 1e-12);
  EXPECT_NEAR(m.radius_ratio, 1.0, 1e-12);
  EXPECT_NEAR(m.aspect_ratio, 1.0, 1e-12);
  EXPECT_NEAR(m.mean_ratio, 1.0, 1e-12);
  EXPECT_NEAR(m.scaled_jacobian, 1.0, 1e-12);
  EXPECT_NEAR(m.edge_ratio, 1.0, 1e-12);
  EXPECT_NEAR(m.min_dihedral, std::acos(1.0 / 3.0) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(m.max_dihedral, std::acos(1.0 / 3.0) * 180.0 / M_PI, 1e-9);
  const double edge = 2.0 * std::sqrt(2.0);
  EXPECT_NEAR(m.volume, edge * edge * edge / (6.0 * std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(m.jacobian, 6.0 * m.volume, 1e-12);
}

TEST(QualitySimplexMetrics, InvertedTetHasNegativeJacobianAndIsFlagged) {
  const TetMetrics m = tet_metrics(kA, kB, kD, kC);
  EXPECT_EQ(m.validity, Validity::Inverted);
  EXPECT_LT(m.jacobian, 0);
  EXPECT_LT(m.scaled_jacobian, 0);
  EXPECT_LT(m.mean_ratio, 0);
  EXPECT_LT(m.volume, 0);
  EXPECT_NEAR(m.scaled_jacobian, -1.0, 1e-12);
  // Shape ratios do not depend on the orientation.
  EXPECT_NEAR(m.radius_edge, std::sqrt(6.0) / 4.0, 1e-12);
}

TEST(QualitySimplexMetrics, FlatTetIsDegenerateWithFiniteValues) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {1, 1, 0};
  const TetMetrics m = tet_metrics(a, b, c, d);
  EXPECT_EQ(m.validity, Validity::Degenerate);
  EXPECT_EQ(m.volume, 0);
  EXPECT_EQ(m.scaled_jacobian, 0);
  EXPECT_EQ(m.radius_ratio, kMetricMax);
  EXPECT_TRUE(std::isfinite(m.min_dihedral));
}

TEST(QualitySimplexMetrics, NearlyFlatInvertedTetStillReadsNegative) {
  // d lies a hair below the plane of a, b, c: the floating-point determinant
  // may round to zero, the exact predicate still says inverted.
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0.3, 0.3, -1e-300};
  const TetMetrics m = tet_metrics(a, b, c, d);
  EXPECT_EQ(m.validity, Validity::Inverted);
  EXPECT_LT(m.jacobian, 0);
  EXPECT_LT(m.scaled_jacobian, 0);
  EXPECT_LT(m.mean_ratio, 0);
  EXPECT_LT(m.volume, 0);
}

TEST(QualitySimplexMetrics, RightTetKnownValues) {
  // Corner tet of the unit cube: R = sqrt(3)/2, shortest edge 1.
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0, 0, 1};
  const TetMetrics m = tet_metrics(a, b, c, d);
  EXPECT_NEAR(m.radius_edge, std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(m.min_dihedral, std::acos(1.0 / std::sqrt(3.0)) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(m.max_dihedral, 90.0, 1e-9);
  EXPECT_NEAR(m.edge_ratio, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(m.volume, 1.0 / 6.0, 1e-15);
  // sqrt(2) det / max corner product: det 1, worst corner (at b) 1 * sqrt(2) * sqrt(2).
  EXPECT_NEAR(m.scaled_jacobian, std::sqrt(2.0) / 2.0, 1e-12);
}

TEST(QualitySimplexMetrics, EquilateralTriangleHasTheDocumentedIdealValues) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0.5, std::sqrt(3.0) / 2.0, 0};
  for (bool planar : {true, false}) {
    const TriangleMetrics m = triangle_metrics(a, b, c, planar);
    EXPECT_EQ(m.validity, Validity::Valid);
    EXPECT_NEAR(m.radius_edge, 1.0 / std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(m.min_angle, 60.0, 1e-9);
    EXPECT_NEAR(m.max_angle, 60.0, 1e-9);
    EXPECT_NEAR(m.aspect_ratio, 1.0, 1e-12);
    EXPECT_NEAR(m.scaled_jacobian, 1.0, 1e-12);
    EXPECT_NEAR(m.edge_ratio, 1.0, 1e-12);
    EXPECT_NEAR(m.area, std::sqrt(3.0) / 4.0, 1e-12);
  }
}

TEST(QualitySimplexMetrics, ClockwisePlanarTriangleIsInvertedSurfaceTriangleIsNot) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  const TriangleMetrics planar = triangle_metrics(a, c, b, true);
  EXPECT_EQ(planar.validity, Validity::Inverted);
  EXPECT_LT(planar.scaled_jacobian, 0);
  EXPECT_NEAR(planar.area, -0.5, 1e-15);
  const TriangleMetrics surface = triangle_metrics(a, c, b, false);
  EXPECT_EQ(surface.validity, Validity::Valid);
  EXPECT_GT(surface.scaled_jacobian, 0);
  EXPECT_NEAR(surface.max_angle, 90.0, 1e-9);
}

TEST(QualitySimplexMetrics, CollinearSurfaceTriangleIsDegenerate) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 1, 1}, c[3] = {2, 2, 2};
  const TriangleMetrics m = triangle_metrics(a, b, c, false);
  EXPECT_EQ(m.validity, Validity::Degenerate);
  EXPECT_EQ(m.area, 0);
  EXPECT_EQ(m.radius_edge, kMetricMax);
  EXPECT_NEAR(m.max_angle, 180.0, 1e-9);
}

TEST(QualitySimplexMetrics, MetricsAreInvariantUnderScalingAndTranslation) {
  const double a[3] = {0.1, 0.2, 0.3}, b[3] = {1.3, 0.1, 0.2}, c[3] = {0.4, 1.1, 0.1}, d[3] = {0.3, 0.5, 0.9};
  double a2[3], b2[3], c2[3], d2[3];
  for (int i = 0; i < 3; ++i) {
    a2[i] = 7 * a[i] + 3;
    b2[i] = 7 * b[i] + 3;
    c2[i] = 7 * c[i] + 3;
    d2[i] = 7 * d[i] + 3;
  }
  const TetMetrics m1 = tet_metrics(a, b, c, d), m2 = tet_metrics(a2, b2, c2, d2);
  EXPECT_NEAR(m1.radius_edge, m2.radius_edge, 1e-12);
  EXPECT_NEAR(m1.radius_ratio, m2.radius_ratio, 1e-12);
  EXPECT_NEAR(m1.aspect_ratio, m2.aspect_ratio, 1e-12);
  EXPECT_NEAR(m1.mean_ratio, m2.mean_ratio, 1e-12);
  EXPECT_NEAR(m1.scaled_jacobian, m2.scaled_jacobian, 1e-12);
  EXPECT_NEAR(m1.min_dihedral, m2.min_dihedral, 1e-9);
  EXPECT_NEAR(m2.volume, 343 * m1.volume, 1e-9);
  // Every shape ratio is at least its ideal value.
  EXPECT_GE(m1.radius_ratio, 1 - 1e-12);
  EXPECT_GE(m1.aspect_ratio, 1 - 1e-12);
  EXPECT_LE(m1.mean_ratio, 1 + 1e-12);
}

// The single-metric functions refine scans meshes with give tet_metrics'
// values bit for bit, on ordinary, flat, inverted and sliver tets, and the
// dihedral extremes picked by cosine are those of all six angles.
TEST(TetMetrics, SingleMetricFunctionsAgreeBitForBit) {
  const double base[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  int checked = 0, positive = 0;
  for (int k = 0; k < 500; ++k) {
    double p[4][3];
    for (int v = 0; v < 4; ++v)
      for (int i = 0; i < 3; ++i) p[v][i] = base[v][i] + 0.9 * std::sin(1.3 * k + 2.1 * v + 0.7 * i) * ((k % 4) ? 1 : 0.01);
    if (k % 50 == 0) std::copy(p[0], p[0] + 3, p[3]);  // a repeated corner: degenerate
    if (k % 50 == 1) for (int i = 0; i < 3; ++i) p[3][i] = (p[0][i] + p[1][i] + p[2][i]) / 3;  // flat
    const TetMetrics m = tet_metrics(p[0], p[1], p[2], p[3]);
    EXPECT_EQ(tet_radius_edge_only(p[0], p[1], p[2], p[3]), m.radius_edge) << k;
    EXPECT_EQ(tet_min_dihedral_only(p[0], p[1], p[2], p[3]), m.min_dihedral) << k;
    if (m.validity == Validity::Valid) {
      // The variants for a tet the caller found positive (coarsen, the flips).
      EXPECT_EQ(tet_radius_edge_only_of_positive(p[0], p[1], p[2], p[3]), m.radius_edge) << k;
      const TetMetrics q = tet_radius_and_min_dihedral_of_positive(p[0], p[1], p[2], p[3]);
      EXPECT_EQ(q.validity, Validity::Valid) << k;
      EXPECT_EQ(q.radius_edge, m.radius_edge) << k;
      EXPECT_EQ(q.min_dihedral, m.min_dihedral) << k;
      ++positive;
    }
    // Against all six angles measured one by one.
    static constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
    double lo = 180, hi = 0;
    for (const auto& e : kEdges) {
      double dir[3], r[3], s[3];
      for (int i = 0; i < 3; ++i) {
        dir[i] = p[e[1]][i] - p[e[0]][i];
        r[i] = p[e[2]][i] - p[e[0]][i];
        s[i] = p[e[3]][i] - p[e[0]][i];
      }
      auto cross = [](const double* a, const double* b, double* c) {
        c[0] = a[1] * b[2] - a[2] * b[1];
        c[1] = a[2] * b[0] - a[0] * b[2];
        c[2] = a[0] * b[1] - a[1] * b[0];
      };
      double n1[3], n2[3], x[3];
      cross(dir, r, n1);
      cross(dir, s, n2);
      cross(n1, n2, x);
      const double angle = std::atan2(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]),
                                      n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2]) * 180 / M_PI;
      lo = std::min(lo, angle);
      hi = std::max(hi, angle);
    }
    EXPECT_NEAR(m.min_dihedral, lo, 1e-9) << k;
    EXPECT_NEAR(m.max_dihedral, hi, 1e-9) << k;
    ++checked;
  }
  EXPECT_EQ(checked, 500);
  EXPECT_GT(positive, 100);
}

// The measure that stops at a radius-edge cap or a min-dihedral bound gives
// tet_metrics_of_positive's figures (or the two-figure variant's) bit for
// bit when it does not stop, and stops exactly when the full figures fail
// one of the two, on random positive tets (some nearly flat) against caps
// and bounds around their own figures.
TEST(TetMetrics, MeasureUnlessStopsExactlyWhereTheFullFiguresFail) {
  const double base[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  int stopped = 0, measured = 0;
  for (int k = 0; k < 400; ++k) {
    double p[4][3];
    for (int v = 0; v < 4; ++v)
      for (int i = 0; i < 3; ++i) p[v][i] = base[v][i] + 0.9 * std::sin(1.7 * k + 2.3 * v + 0.5 * i) * ((k % 4) ? 1 : 0.02);
    const TetMetrics m = tet_metrics(p[0], p[1], p[2], p[3]);
    if (m.validity != Validity::Valid) continue;
    const TetMetrics two = tet_radius_and_min_dihedral_of_positive(p[0], p[1], p[2], p[3]);
    for (double cap : {0.5 * m.radius_edge, m.radius_edge, 2 * m.radius_edge})
      for (double above : {0.0, 0.5 * m.min_dihedral, m.min_dihedral, 1.5 * m.min_dihedral})
        for (bool all : {true, false}) {
          bool rejected = false;
          const TetMetrics u = tet_metrics_of_positive_unless(p[0], p[1], p[2], p[3], all, cap, above, &rejected);
          ASSERT_EQ(rejected, m.radius_edge > cap || m.min_dihedral <= above) << k;
          if (rejected) {
            ++stopped;
            continue;
          }
          ++measured;
          const TetMetrics& want = all ? m : two;
          EXPECT_EQ(u.validity, want.validity) << k;
          EXPECT_EQ(u.radius_edge, want.radius_edge) << k;
          EXPECT_EQ(u.min_dihedral, want.min_dihedral) << k;
          EXPECT_EQ(u.max_dihedral, want.max_dihedral) << k;
          EXPECT_EQ(u.edge_ratio, want.edge_ratio) << k;
          EXPECT_EQ(u.mean_ratio, want.mean_ratio) << k;
          EXPECT_EQ(u.scaled_jacobian, want.scaled_jacobian) << k;
          EXPECT_EQ(u.radius_ratio, want.radius_ratio) << k;
          EXPECT_EQ(u.aspect_ratio, want.aspect_ratio) << k;
          EXPECT_EQ(u.volume, want.volume) << k;
          EXPECT_EQ(u.jacobian, want.jacobian) << k;
        }
  }
  EXPECT_GT(stopped, 1000);
  EXPECT_GT(measured, 1000);
}

// The dihedral extremes from the core's shared cross products are, bit for
// bit, what measuring each edge's two face normals from its own points
// gives (the angle picked by cosine, the first on a tie, then its atan2;
// all six where a normal vanishes), and the radius-edge what the
// circumradius's own cross products give: on random tets, on grid tets
// whose vectors have zero components (where a shared product differs in
// the sign of a zero), and on flat and degenerate ones.
TEST(TetMetrics, DihedralExtremesFromSharedNormalsAreTheEdgesOwn) {
  static constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  const auto reference = [](const double (*p)[3], double& lo, double& hi) {
    Vec3 n1s[6], n2s[6];
    int smallest = 0, largest = 0;
    double cos_max = -2, cos_min = 2;
    bool degenerate = false;
    for (int i = 0; i < 6; ++i) {
      const auto& e = kEdges[i];
      const Vec3 a = to_vec3(p[e[0]]);
      const Vec3 dir = to_vec3(p[e[1]]) - a;
      n1s[i] = cross(dir, to_vec3(p[e[2]]) - a);
      n2s[i] = cross(dir, to_vec3(p[e[3]]) - a);
      const double s = norm(cross(n1s[i], n2s[i])), c = dot(n1s[i], n2s[i]);
      const double h = std::sqrt(s * s + c * c);
      degenerate = degenerate || !(h > 0);
      const double cosine = h > 0 ? c / h : 1.0;
      if (cosine > cos_max) cos_max = cosine, smallest = i;
      if (cosine < cos_min) cos_min = cosine, largest = i;
    }
    lo = 180.0, hi = 0.0;
    for (int i = 0; i < 6; ++i) {
      if (!degenerate && i != smallest && i != largest) continue;
      const double angle = angle_between(n1s[i], n2s[i]) * kDegreesPerRadian;
      if (degenerate || i == smallest) lo = std::min(lo, angle);
      if (degenerate || i == largest) hi = std::max(hi, angle);
    }
  };
  int checked = 0, grid = 0, degenerate = 0, valid = 0;
  for (int k = 0; k < 3000; ++k) {
    double p[4][3];
    if (k % 3 == 0) {
      // Small integer coordinates: right angles, ties and zero components.
      for (int v = 0; v < 4; ++v)
        for (int i = 0; i < 3; ++i) p[v][i] = static_cast<double>((k * 7 + v * 5 + i * 3 + (k / 3) * (v + i)) % 3);
      ++grid;
    } else {
      for (int v = 0; v < 4; ++v)
        for (int i = 0; i < 3; ++i) p[v][i] = std::sin(1.7 * k + 2.3 * v + 0.9 * i) * ((k % 5) ? 1.0 : 1e-3);
      if (k % 97 == 1) for (int i = 0; i < 3; ++i) p[3][i] = (p[0][i] + p[1][i] + p[2][i]) / 3;  // flat
    }
    double lo = 0, hi = 0;
    reference(p, lo, hi);
    const TetMetrics m = tet_metrics(p[0], p[1], p[2], p[3]);
    if (m.validity == Validity::Degenerate) ++degenerate;
    if (m.validity == Validity::Valid) {
      // The radius-edge with the circumradius's own three cross products
      // (the core shares them with the determinant and the dihedrals).
      const Vec3 a = to_vec3(p[0]), b = to_vec3(p[1]), c = to_vec3(p[2]), d = to_vec3(p[3]);
      const Vec3 u = b - a, v = c - a, w = d - a;
      const double lmin = std::min({norm(u), norm(v), norm(w), norm(c - b), norm(d - b), norm(d - c)});
      const double abs_det = std::fabs(det3(u, v, w));
      const Vec3 num = squared_norm(u) * cross(v, w) + squared_norm(v) * cross(w, u) + squared_norm(w) * cross(u, v);
      const double radius_edge =
          abs_det > 0 && lmin > 0 ? std::min(norm(num) / (2.0 * abs_det) / lmin, kMetricMax) : kMetricMax;
      EXPECT_EQ(m.radius_edge, radius_edge) << k;
      ++valid;
    }
    EXPECT_EQ(m.min_dihedral, lo) << k;
    EXPECT_EQ(m.max_dihedral, hi) << k;
    EXPECT_EQ(tet_radius_and_min_dihedral(p[0], p[1], p[2], p[3]).min_dihedral, lo) << k;
    EXPECT_EQ(tet_min_dihedral_only(p[0], p[1], p[2], p[3]), lo) << k;
    ++checked;
  }
  EXPECT_EQ(checked, 3000);
  EXPECT_GT(grid, 500);
  EXPECT_GT(degenerate, 10);
  EXPECT_GT(valid, 500);
}

// triangle_radius_edge_only gives triangle_metrics' radius-edge bit for
// bit, planar or on a surface, valid, inverted, flat or degenerate.
TEST(TriangleMetrics, RadiusEdgeOnlyAgreesBitForBit) {
  int flat = 0;
  for (int k = 0; k < 1000; ++k) {
    double p[3][3];
    for (int v = 0; v < 3; ++v)
      for (int i = 0; i < 3; ++i) p[v][i] = std::sin(1.1 * k + 2.9 * v + 0.4 * i);
    if (k % 40 == 0) for (int i = 0; i < 3; ++i) p[2][i] = (p[0][i] + p[1][i]) / 2;  // collinear
    if (k % 40 == 1) std::copy(p[0], p[0] + 3, p[1]);                             // repeated corner
    for (const bool planar : {true, false}) {
      double q[3][3];
      for (int v = 0; v < 3; ++v)
        for (int i = 0; i < 3; ++i) q[v][i] = planar && i == 2 ? 0.0 : p[v][i];
      const TriangleMetrics m = triangle_metrics(q[0], q[1], q[2], planar);
      if (m.validity == Validity::Degenerate) ++flat;
      EXPECT_EQ(triangle_radius_edge_only(q[0], q[1], q[2], planar), m.radius_edge) << k << " " << planar;
    }
  }
  EXPECT_GT(flat, 20);
}

}  // namespace
}  // namespace pam
