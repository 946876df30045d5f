// Projection accuracy on curved faces (issue 3): points projected onto a
// cylinder face lie on the true cylinder to within the geometry mesh's
// chordal error. On a small gmsh cylinder and on the booster example.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "model/design_model.h"

namespace pam {
namespace {

// The face of `m` whose nodes all lie at distance `radius` from the z axis
// (within 1e-6 of the model size), the largest by area; 0 when none.
int cylinder_face(const DesignModel& m, double radius) {
  int best = 0;
  for (int f : m.ids(2)) {
    bool on = true;
    for (const auto& t : m.face_triangles(f))
      for (Index n : t) {
        const double* p = m.mesh().point(n);
        on = on && std::abs(std::hypot(p[0], p[1]) - radius) < 1e-6 * m.diagonal();
      }
    if (on && (!best || m.face_area(f) > m.face_area(best))) best = f;
  }
  return best;
}

// Largest distance of the face's triangles from the cylinder of `radius`:
// a chord spanning an angle a sags radius * (1 - cos(a / 2)).
double chordal_error(const DesignModel& m, int face, double radius) {
  double worst = 0;
  for (const auto& t : m.face_triangles(face)) {
    double lo = INFINITY, hi = -INFINITY, ref = NAN;
    for (Index n : t) {
      const double* p = m.mesh().point(n);
      double a = std::atan2(p[1], p[0]);
      if (std::isnan(ref)) ref = a;
      // Unwrap across the -pi/pi cut relative to the first node.
      while (a - ref > M_PI) a -= 2 * M_PI;
      while (a - ref < -M_PI) a += 2 * M_PI;
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    worst = std::max(worst, radius * (1 - std::cos((hi - lo) / 2)));
  }
  return worst;
}

void expect_projections_on_cylinder(const DesignModel& m, double radius, double z0, double z1) {
  int face = cylinder_face(m, radius);
  ASSERT_NE(face, 0) << "no cylinder face of radius " << radius;
  double tol = chordal_error(m, face, radius);
  ASSERT_GT(tol, 0);
  double worst = 0;
  int off_vertices = 0;
  for (int i = 0; i < 400; ++i) {
    // Deterministic points around the cylinder, inside and outside it.
    double a = 2 * M_PI * i / 400.0 + 0.013 * i;
    double r = radius * (0.8 + 0.4 * ((i * 37) % 100) / 100.0);
    double z = z0 + (z1 - z0) * (0.05 + 0.9 * ((i * 61) % 100) / 100.0);
    Projection p = m.project({2, face}, {r * std::cos(a), r * std::sin(a), z});
    double rho = std::hypot(p.point[0], p.point[1]);
    EXPECT_LE(rho, radius + 1e-9 * radius);
    worst = std::max(worst, radius - rho);
    if (radius - rho > 1e-3 * tol) ++off_vertices;
    EXPECT_GE(p.point[2], z0 - 1e-9);
    EXPECT_LE(p.point[2], z1 + 1e-9);
  }
  EXPECT_LE(worst, tol * (1 + 1e-9));
  // The test means something: most projections land inside triangles, off the true surface.
  EXPECT_GT(off_vertices, 200);
}

TEST(DesignModelCylinder, ProjectionLiesOnTheCylinderWithinTheChordalError) {
  DesignModel m = DesignModel::load(std::string(PAM_TEST_DATA) + "/model/cylinder.msh");
  EXPECT_EQ(m.ids(2).size(), 3u);
  int face = cylinder_face(m, 1.0);
  EXPECT_NEAR(m.face_area(face), 2 * M_PI * 2, 0.02 * 4 * M_PI);
  expect_projections_on_cylinder(m, 1.0, 0.0, 2.0);
  // A circle is a closed edge; arc length along it is uniform and wraps.
  for (int e : m.ids(1))
    if (m.edge_is_closed(e)) {
      // An inscribed polygon: shorter than the circle by about pi^3 / (3 n^2).
      EXPECT_LT(m.edge_length(e), 2 * M_PI);
      EXPECT_GT(m.edge_length(e), 2 * M_PI * 0.99);
      Vec3 a = m.point_at(e, 0.0), b = m.point_at(e, 1.0), c = m.point_at(e, 1.25), d = m.point_at(e, 0.25);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a[k], b[k], 1e-12);
        EXPECT_NEAR(c[k], d[k], 1e-12);
      }
      EXPECT_NEAR(m.parameter_of(e, d), 0.25, 1e-9);
    }
}

TEST(DesignModelCylinder, BoosterOuterCylinder) {
  std::string path = std::string(PAM_TEST_DATA) + "/../../examples/booster/out/model-old.msh";
  ASSERT_TRUE(std::filesystem::exists(path)) << "build it with: make -C examples booster";
  DesignModel m = DesignModel::load(path);
  expect_projections_on_cylinder(m, 10.0, 0.0, 8.0);
}

}  // namespace
}  // namespace pam
