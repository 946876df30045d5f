#include "smooth/move_guard.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "quality/mesh_quality.h"
#include "smooth/node_patch.h"

namespace pam::smooth {
namespace {

// Node 0 inside the octahedron with vertices 1..6 at +-x, +-y, +-z, and the
// eight tets joining it to the octahedron's faces. At the centre every tet
// has radius-edge sqrt(3)/2; moved along +x by t, the four tets on the +x
// side get a short edge 1 - t and their radius-edge grows without bound.
Mesh octahedron_star() {
  Mesh m;
  m.add_node(0, 0, 0);
  for (const Vec3& p : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1}, Vec3{0, 0, -1}})
    m.add_node(p[0], p[1], p[2]);
  for (Index x : {1, 2})
    for (Index y : {3, 4})
      for (Index z : {5, 6}) {
        // Positive orientation: an odd number of negative axes swaps two nodes.
        const bool odd = ((x == 2) + (y == 4) + (z == 6)) % 2 == 1;
        const Index t[4] = {0, x, odd ? z : y, odd ? y : z};
        m.block(ElementType::Tetrahedron).add(t, 1);
      }
  return m;
}

// The largest (want_max) or smallest value of `metric` over the block of `type`.
double extreme(const Mesh& m, ElementType type, Metric metric, bool want_max) {
  double out = want_max ? -1e300 : 1e300;
  for (std::size_t e = 0; e < m.block(type).size(); ++e) {
    double v = 0;
    element_metrics(m, type, e, &metric, 1, &v);
    out = want_max ? std::max(out, v) : std::min(out, v);
  }
  return out;
}

double worst_radius_edge(const Mesh& m) { return extreme(m, ElementType::Tetrahedron, Metric::RadiusEdge, true); }

// Puts node 0 at `to` and asks the guard about the move from `from`.
bool try_move(MoveGuard& guard, Mesh& m, const Vec3& from, const Vec3& to) {
  place(m, 0, to);
  const bool allowed = guard.allows(m, 0, from);
  EXPECT_EQ(to_vec3(m.point(0)), to) << "the guard leaves the node where it stands";
  return allowed;
}

TEST(SmoothMoveGuard, RefusesAMoveThatBreaksARadiusEdgeBound) {
  Mesh m = octahedron_star();
  MoveGuard guard(m, {parse_requirement("radius_edge<=2")});
  ASSERT_FALSE(guard.empty());
  ASSERT_LT(worst_radius_edge(m), 2.0);
  EXPECT_FALSE(try_move(guard, m, {0, 0, 0}, {0.9, 0, 0}));
  EXPECT_GT(worst_radius_edge(m), 2.0);  // the move would have broken it
  EXPECT_EQ(guard.refused(), 1u);
}

// Given the movable nodes, the guard looks after their elements only and
// decides as a guard of the whole mesh does; a node it was not given is an
// internal error, not a move allowed unguarded.
TEST(SmoothMoveGuard, LooksAfterTheMovableNodesOnly) {
  Mesh m = octahedron_star();
  std::vector<std::uint8_t> movable(m.node_count(), 0);
  movable[0] = 1;
  MoveGuard whole(m, {parse_requirement("radius_edge<=2")});
  MoveGuard part(m, {parse_requirement("radius_edge<=2")}, movable);
  for (const Vec3& to : {Vec3{0.05, 0.02, 0.01}, Vec3{0.9, 0, 0}, Vec3{0.1, -0.1, 0.2}}) {
    const Vec3 from = to_vec3(m.point(0));
    const bool a = try_move(whole, m, from, to);
    const bool b = try_move(part, m, from, to);
    EXPECT_EQ(a, b) << "to " << to[0] << " " << to[1] << " " << to[2];
    if (!a) place(m, 0, from);
  }
  EXPECT_EQ(whole.refused(), part.refused());
  EXPECT_GT(part.refused(), 0u);
  try {
    part.allows(m, 1, to_vec3(m.point(1)));
    ADD_FAILURE() << "node 1 is not movable";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Internal);
  }
}

TEST(SmoothMoveGuard, AcceptsAMoveThatKeepsTheBound) {
  Mesh m = octahedron_star();
  MoveGuard guard(m, {parse_requirement("radius_edge <= 2")});
  const Vec3 to{0.05, 0.02, 0.01};
  EXPECT_TRUE(try_move(guard, m, {0, 0, 0}, to));
  EXPECT_LT(worst_radius_edge(m), 2.0);
  EXPECT_GT(worst_radius_edge(m), std::sqrt(3.0) / 2 + 1e-3);  // the move did change the patch
  EXPECT_EQ(guard.refused(), 0u);
}

TEST(SmoothMoveGuard, WhenAlreadyFailingTheWorstMayNotGetWorse) {
  Mesh m = octahedron_star();
  MoveGuard guard(m, {parse_requirement("radius_edge<=2")});
  const Vec3 start{0.7, 0, 0};
  place(m, 0, start);
  const double worst_at_start = worst_radius_edge(m);
  ASSERT_GT(worst_at_start, 2.0);
  // Further towards +x: still failing, and worse.
  EXPECT_FALSE(try_move(guard, m, start, {0.8, 0, 0}));
  EXPECT_GT(worst_radius_edge(m), worst_at_start);
  // Back towards the centre: still failing, but better.
  EXPECT_TRUE(try_move(guard, m, start, {0.6, 0, 0}));
  EXPECT_GT(worst_radius_edge(m), 2.0);
  EXPECT_LT(worst_radius_edge(m), worst_at_start);
  EXPECT_EQ(guard.refused(), 1u);
}

TEST(SmoothMoveGuard, APassingElementMayNotBreakEvenWhenTheWorstImproves) {
  Mesh m = octahedron_star();
  MoveGuard guard(m, {parse_requirement("radius_edge<=2")});
  const Vec3 start{0.7, 0, 0};  // the +x tets fail, the -x tets pass
  place(m, 0, start);
  const double worst_at_start = worst_radius_edge(m);
  // To -0.6: the +x tets now pass, the -x tets fail, less badly than the
  // +x tets did; still refused, as a passing element broke the bound.
  EXPECT_FALSE(try_move(guard, m, start, {-0.6, 0, 0}));
  EXPECT_GT(worst_radius_edge(m), 2.0);
  EXPECT_LT(worst_radius_edge(m), worst_at_start);
}

TEST(SmoothMoveGuard, LowerBoundsGuardTheSmallestValue) {
  Mesh m = octahedron_star();
  ASSERT_GT(extreme(m, ElementType::Tetrahedron, Metric::MinDihedral, false), 40.0);
  MoveGuard guard(m, {parse_requirement("min_dihedral>=40")});
  EXPECT_FALSE(try_move(guard, m, {0, 0, 0}, {0.9, 0.05, 0}));
  EXPECT_LT(extreme(m, ElementType::Tetrahedron, Metric::MinDihedral, false), 40.0);
  EXPECT_TRUE(try_move(guard, m, {0, 0, 0}, {0.05, 0.02, 0.01}));
  EXPECT_GE(extreme(m, ElementType::Tetrahedron, Metric::MinDihedral, false), 40.0);
}

TEST(SmoothMoveGuard, GuardsTrianglesAroundTheNodeAndHonoursTypeQualifiers) {
  // A triangle (node 0, +y, +z) on top of the star, as a boundary triangle
  // of a tet mesh would be; moving node 0 near +y flattens it.
  Mesh m = octahedron_star();
  const Index tri[3] = {0, 3, 5};
  m.block(ElementType::Triangle).add(tri, 7);
  const Vec3 to{0, 0.9, 0.02};
  ASSERT_LT(extreme(m, ElementType::Triangle, Metric::RadiusEdge, true), 1.0);

  MoveGuard tets_only(m, {parse_requirement("tet:radius_edge<=100")});
  EXPECT_TRUE(try_move(tets_only, m, {0, 0, 0}, to));
  EXPECT_GT(extreme(m, ElementType::Triangle, Metric::RadiusEdge, true), 1.0);
  place(m, 0, {0, 0, 0});

  MoveGuard triangles(m, {parse_requirement("tri:radius_edge<=1")});
  EXPECT_FALSE(try_move(triangles, m, {0, 0, 0}, to));
  place(m, 0, {0, 0, 0});
  MoveGuard all_types(m, {parse_requirement("radius_edge<=100"), parse_requirement("radius_edge<=1")});
  EXPECT_FALSE(try_move(all_types, m, {0, 0, 0}, to));
}

TEST(SmoothMoveGuard, CountRequirementsGuardNothing) {
  Mesh m = octahedron_star();
  MoveGuard guard(m, {parse_requirement("inverted==0"), parse_requirement("degenerate==0")});
  EXPECT_TRUE(guard.empty());
  EXPECT_TRUE(try_move(guard, m, {0, 0, 0}, {0.9, 0, 0}));
  EXPECT_EQ(guard.refused(), 0u);
}

TEST(SmoothMoveGuard, ASizingMetricIsBadInput) {
  const Mesh m = octahedron_star();
  EXPECT_THROW(MoveGuard(m, {parse_requirement("size_max<=1.4")}), Error);
}

}  // namespace
}  // namespace pam::smooth
