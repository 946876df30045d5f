#include "simplex/quality_floor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "simplex/simplex_test_support.h"

namespace pam::simplex {
namespace {

TEST(QualityFloor, IsTheInputsWorst) {
  const Mesh m = test::stretched_displaced_box();
  const TetComplex c = TetComplex::from_mesh(m);
  const QualityFloor f = QualityFloor::of(c, 2.0);
  const test::Worst w = test::worst_of(m);
  EXPECT_EQ(f.min_dihedral, w.min_dihedral);
  EXPECT_EQ(f.max_dihedral, w.max_dihedral);
  EXPECT_EQ(f.min_mean_ratio, w.mean_ratio);
  EXPECT_EQ(f.max_radius_edge, std::max(2.0, w.radius_edge));
  // Every input tet is admitted; a flat one is not.
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    EXPECT_TRUE(f.admits(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])));
  }
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, d[3] = {0, 1, 0}, s[3] = {1, 1, 0.01};
  EXPECT_FALSE(f.admits(a, b, d, s));
  const QualityFloor r = f.relaxed(5.0);
  EXPECT_EQ(r.min_dihedral, std::min(5.0, f.min_dihedral));
  EXPECT_EQ(r.max_radius_edge, f.max_radius_edge);
}

}  // namespace
}  // namespace pam::simplex
