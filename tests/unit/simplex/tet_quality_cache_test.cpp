#include "simplex/tet_quality_cache.h"

#include <gtest/gtest.h>

#include "simplex/simplex_test_support.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {
namespace {

void expect_same(const TetFigures& got, const TetMetrics& want) {
  EXPECT_EQ(got.radius_edge, want.radius_edge);
  EXPECT_EQ(got.min_dihedral, want.min_dihedral);
  EXPECT_EQ(got.max_dihedral, want.max_dihedral);
  EXPECT_EQ(got.mean_ratio, want.mean_ratio);
  EXPECT_EQ(got.scaled_jacobian, want.scaled_jacobian);
  EXPECT_EQ(got.volume, want.volume);
  EXPECT_EQ(got.validity, want.validity);
}

TetMetrics metrics_of(const TetComplex& c, Index t) {
  const Index* v = c.tet(t);
  return tet_metrics(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3]));
}

TEST(TetQualityCache, HoldsTetMetricsOfEveryTet) {
  const TetComplex c = TetComplex::from_mesh(test::displaced_box(3, 0.2, 5));
  TetQualityCache q(c);
  for (Index t = 0; t < c.tet_slots(); ++t) expect_same(q.at(t), metrics_of(c, t));
}

TEST(TetQualityCache, RemeasuresForgottenTetsAndKeepsTheirInputFigures) {
  TetComplex c = TetComplex::from_mesh(test::displaced_box(3, 0.2, 5));
  TetQualityCache q(c);
  const Index t = 7;
  const TetMetrics before = metrics_of(c, t);
  q.at(t);
  c.coords[3 * static_cast<std::size_t>(c.tet(t)[0])] += 0.05;
  q.forget(t);
  expect_same(q.at(t), metrics_of(c, t));
  EXPECT_NE(q.at(t).volume, before.volume);
  expect_same(q.input(t), before);
  // A second move does not overwrite what the input had.
  c.coords[3 * static_cast<std::size_t>(c.tet(t)[0])] += 0.05;
  q.forget(t);
  q.at(t);
  expect_same(q.input(t), before);
}

}  // namespace
}  // namespace pam::simplex
