#include "refine/floor_repair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geom/predicates.h"
#include "simplex/simplex_test_support.h"
#include "simplex/star_figures.h"

namespace pam::refine {

using simplex::QualityFloor;
using simplex::TetComplex;
using simplex::TetFigures;
using simplex::TetQualityCache;
using simplex::floor_shortfall;

namespace {

// The input's floor, then one interior node pushed most of the way toward a
// neighbour (as an insertion without a floor can leave it): some of its tets
// are valid but below the input's worst figures.
struct DamagedBox {
  TetComplex c;
  QualityFloor floor;
  Index moved = kNoIndex;
  std::vector<double> input_coords;
};

DamagedBox damaged_box() {
  DamagedBox d{TetComplex::from_mesh(test::displaced_box(4, 0.15, 5)), {}, kNoIndex, {}};
  {
    TetQualityCache quality(d.c);
    d.floor = QualityFloor::of(d.c, quality, 2.0);
  }
  d.input_coords = d.c.coords;
  const std::vector<std::uint8_t> free = d.c.free_nodes();
  std::vector<Index> star;
  for (Index v = 0; v < d.c.node_count() && d.moved == kNoIndex; ++v) {
    if (!free[v]) continue;
    d.c.node_star(v, star);
    const Index w = d.c.tet(star[0])[0] != v ? d.c.tet(star[0])[0] : d.c.tet(star[0])[1];
    double* x = d.c.coords.data() + 3 * static_cast<std::size_t>(v);
    const double home[3] = {x[0], x[1], x[2]};
    for (double f : {0.6, 0.5, 0.4, 0.3}) {
      for (int k = 0; k < 3; ++k) x[k] = home[k] + f * (d.c.point(w)[k] - home[k]);
      bool positive = true, failing = false;
      for (Index t : star) {
        const Index* n = d.c.tet(t);
        const double *a = d.c.point(n[0]), *b = d.c.point(n[1]), *e = d.c.point(n[2]), *g = d.c.point(n[3]);
        positive = positive && orient3d(a, b, e, g) == Sign::Positive;
        failing = failing || floor_shortfall(d.floor, TetFigures::of(tet_metrics(a, b, e, g))) > 0;
      }
      if (positive && failing) {
        d.moved = v;
        break;
      }
    }
    if (d.moved == kNoIndex)
      for (int k = 0; k < 3; ++k) x[k] = home[k];
  }
  return d;
}

TEST(FloorRepair, MovesAFreeNodeBackAboveTheFloor) {
  DamagedBox d = damaged_box();
  ASSERT_NE(d.moved, kNoIndex);
  TetQualityCache quality(d.c);
  FloorRepairOptions o;
  o.radius_edge_bound = 2.0;
  const FloorRepairStats st = repair_floor(d.c, quality, d.floor, o);
  EXPECT_GE(st.failing_before, 1);
  EXPECT_EQ(st.failing_after, 0);
  EXPECT_GE(st.moves, 1);
  // Every tet positive and admitted; no node on a constrained triangle moved.
  const std::vector<std::uint8_t> free = d.c.free_nodes();
  for (Index t = 0; t < d.c.tet_slots(); ++t) {
    if (!d.c.alive(t)) continue;
    const Index* n = d.c.tet(t);
    const double *a = d.c.point(n[0]), *b = d.c.point(n[1]), *e = d.c.point(n[2]), *g = d.c.point(n[3]);
    ASSERT_EQ(orient3d(a, b, e, g), Sign::Positive) << t;
    EXPECT_EQ(floor_shortfall(d.floor, TetFigures::of(tet_metrics(a, b, e, g))), 0) << t;
  }
  for (Index v = 0; v < d.c.node_count(); ++v) {
    if (free[v]) continue;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(d.c.point(v)[k], d.input_coords[3 * v + k]) << v;
  }
}

// Over max_failing failing tets the floor is out of reach broadly: nothing
// is moved and the count is reported as it was.
TEST(FloorRepair, TooManyFailingTetsAreLeftAsTheyAre) {
  DamagedBox d = damaged_box();
  ASSERT_NE(d.moved, kNoIndex);
  const std::vector<double> before = d.c.coords;
  TetQualityCache quality(d.c);
  FloorRepairOptions o;
  o.max_failing = 1;
  const FloorRepairStats st = repair_floor(d.c, quality, d.floor, o);
  ASSERT_GT(st.failing_before, 1);
  EXPECT_EQ(st.failing_after, st.failing_before);
  EXPECT_EQ(st.moves, 0);
  EXPECT_EQ(d.c.coords, before);
}

TEST(FloorRepair, RerunsAreIdentical) {
  DamagedBox a = damaged_box(), b = damaged_box();
  TetQualityCache qa(a.c), qb(b.c);
  repair_floor(a.c, qa, a.floor, {});
  repair_floor(b.c, qb, b.floor, {});
  EXPECT_EQ(a.c.coords, b.c.coords);
}

TEST(FloorRepair, NothingToDoOnAnAdmittedMesh) {
  TetComplex c = TetComplex::from_mesh(test::displaced_box(3, 0.1, 2));
  TetQualityCache quality(c);
  const QualityFloor floor = QualityFloor::of(c, quality, 2.0);
  const std::vector<double> before = c.coords;
  const FloorRepairStats st = repair_floor(c, quality, floor, {});
  EXPECT_EQ(st.failing_before, 0);
  EXPECT_EQ(st.moves, 0);
  EXPECT_EQ(c.coords, before);
}

}  // namespace
}  // namespace pam::refine
