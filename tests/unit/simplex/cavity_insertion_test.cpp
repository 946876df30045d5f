#include "simplex/cavity_insertion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "simplex/simplex_geometry.h"
#include "simplex/simplex_test_support.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {
namespace {

// An interior tet of a displaced box (no face on the boundary) and its centroid.
struct Interior {
  TetComplex c;
  Index tet = kNoIndex;
  Point centroid{};
};

Interior interior_tet() {
  Interior in;
  in.c = TetComplex::from_mesh(test::displaced_box(4, 0.2, 5));
  for (Index t = 0; t < in.c.tet_slots() && in.tet == kNoIndex; ++t) {
    bool inside = true;
    for (int k = 0; k < 4; ++k) inside = inside && in.c.neighbor(t, k) != kNoIndex && in.c.face_triangle(t, k) == kNoIndex;
    if (inside) in.tet = t;
  }
  EXPECT_NE(in.tet, kNoIndex);
  const Index* v = in.c.tet(in.tet);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) in.centroid[i] += 0.25 * in.c.point(v[k])[i];
  return in;
}

// The distance from p to the nearest node of the tets a dry run would make.
double nearest_new_neighbour(TetComplex& c, const CavityRequest& rq) {
  CavityWorkspace ws;
  CavityResult r;
  CavityRequest dry = rq;
  dry.dry_run = true;
  EXPECT_TRUE(insert_point(c, dry, ws, r));
  double least = INFINITY;
  for (const NewTet& nt : ws.new_tets)
    for (Index v : nt.nodes)
      if (v < c.node_count()) least = std::min(least, std::sqrt(dist2(c.point(v), rq.point.data())));
  return least;
}

TEST(CavityInsertion, MinEdgeRefusesAPointTooNearANodeOfItsCavity) {
  Interior in = interior_tet();
  CavityRequest rq;
  rq.point = in.centroid;
  rq.forced = {in.tet};
  const double nearest = nearest_new_neighbour(in.c, rq);
  ASSERT_TRUE(std::isfinite(nearest));
  ASSERT_GT(nearest, 0);
  const Index nodes = in.c.node_count();
  const Index slots = in.c.tet_slots();

  // Just over the nearest new edge: refused, dry or not, and nothing changes.
  rq.min_edge = 1.001 * nearest;
  CavityWorkspace ws;
  CavityResult r;
  rq.dry_run = true;
  EXPECT_FALSE(insert_point(in.c, rq, ws, r));
  rq.dry_run = false;
  EXPECT_FALSE(insert_point(in.c, rq, ws, r));
  EXPECT_EQ(in.c.node_count(), nodes);
  EXPECT_EQ(in.c.tet_slots(), slots);
  EXPECT_TRUE(in.c.alive(in.tet));

  // Just under it: inserted.
  rq.min_edge = 0.999 * nearest;
  ASSERT_TRUE(insert_point(in.c, rq, ws, r));
  EXPECT_EQ(in.c.node_count(), nodes + 1);
  EXPECT_FALSE(in.c.alive(in.tet));
}

TEST(CavityInsertion, CreatedMetricsAreTheCreatedTetsOwn) {
  // Insertions at the centroids of tets, every other one under a loose
  // floor (some cavities shrink to keep it): each created tet's metrics as the insertion gives
  // them are tet_metrics of the tet as the complex now has it, bit for bit.
  Interior in = interior_tet();
  QualityFloor floor = QualityFloor::none();
  floor.min_dihedral = 12;
  CavityWorkspace ws;
  int inserted = 0;
  for (Index t = 0; t < in.c.tet_slots() && inserted < 20; t += 5) {
    if (!in.c.alive(t)) continue;
    const Index* v = in.c.tet(t);
    CavityRequest rq;
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) rq.point[i] += 0.25 * in.c.point(v[k])[i];
    rq.forced = {t};
    rq.floor = t % 2 ? &floor : nullptr;
    CavityResult r;
    if (!insert_point(in.c, rq, ws, r)) continue;
    ++inserted;
    ASSERT_EQ(r.created_metrics.size(), r.created.size());
    for (std::size_t i = 0; i < r.created.size(); ++i) {
      const Index* u = in.c.tet(r.created[i]);
      const TetMetrics m = tet_metrics(in.c.point(u[0]), in.c.point(u[1]), in.c.point(u[2]), in.c.point(u[3]));
      const TetMetrics& got = r.created_metrics[i];
      EXPECT_EQ(got.radius_edge, m.radius_edge);
      EXPECT_EQ(got.min_dihedral, m.min_dihedral);
      EXPECT_EQ(got.max_dihedral, m.max_dihedral);
      EXPECT_EQ(got.mean_ratio, m.mean_ratio);
      EXPECT_EQ(got.scaled_jacobian, m.scaled_jacobian);
      EXPECT_EQ(got.volume, m.volume);
    }
  }
  EXPECT_GT(inserted, 5);
}

}  // namespace
}  // namespace pam::simplex
