#include "refine/refine_tets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "io/mesh_io.h"
#include "model/design_model.h"
#include "refine/refine_report.h"
#include "size/local_edge_length.h"
#include "simplex/simplex_test_support.h"
#include "vt/mesh_model.h"

namespace pam::refine {
namespace {

using test::count_not_positive;
using test::count_over;
using test::region_volumes;

void expect_invariants(const Mesh& in, const Mesh& out, double volume_tolerance = 1e-12) {
  EXPECT_EQ(count_not_positive(out), 0u);
  test::expect_conforming_with_boundary(out);
  EXPECT_EQ(test::count_inward_triangles(out), 0u);
  const auto before = region_volumes(in), after = region_volumes(out);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [ref, v] : before)
    EXPECT_NEAR(static_cast<double>(after.at(ref) / v), 1.0, volume_tolerance) << "region " << ref;
  ASSERT_GE(out.node_count(), in.node_count());
}

// The output's first `kept` tets are input tets with the same four node ids,
// in their input order (survivors first, new tets appended).
void expect_survivors_in_order(const Mesh& in, const Mesh& out, std::int64_t kept) {
  const ElementBlock& a = in.block(ElementType::Tetrahedron);
  const ElementBlock& b = out.block(ElementType::Tetrahedron);
  std::size_t i = 0;
  for (std::int64_t k = 0; k < kept; ++k) {
    const Index* t = b.element(static_cast<std::size_t>(k));
    while (i < a.size() && !std::equal(t, t + 4, a.element(i))) ++i;
    ASSERT_LT(i, a.size()) << "output tet " << k << " is not an input tet in input order";
    EXPECT_EQ(b.refs[k], a.refs[i]);
    ++i;
  }
}

// Input triangles keep their refs: every output triangle's ref is one the
// input had on the same plane (box faces).
void expect_box_boundary_on_planes(const Mesh& out, const std::array<double, 3>& size) {
  const ElementBlock& tb = out.block(ElementType::Triangle);
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const int axis = (tb.refs[e] - 1) / 2, side = (tb.refs[e] - 1) % 2;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(out.point(tb.element(e)[k])[axis], side ? size[axis] : 0.0, 1e-12)
          << "triangle " << e << " ref " << tb.refs[e];
  }
}

TEST(RefineTets, StretchedBoxReachesTheBound) {
  Mesh m = test::tet_grid(6, 6, 6);
  test::scale_x(m, 4.0);
  ASSERT_GT(count_over(m, 2.0), 0u);
  RefineOptions o;
  o.sliver = false;
  const RefineResult r = refine_tets(m, nullptr, o);
  EXPECT_TRUE(r.stats.target_met);
  EXPECT_EQ(count_over(r.mesh, 2.0), 0u);
  EXPECT_GT(r.stats.insertions(), 0);
  expect_invariants(m, r.mesh);
  expect_box_boundary_on_planes(r.mesh, {24, 6, 6});
  EXPECT_EQ(r.insertions.size(), r.mesh.node_count() - m.node_count());
}

TEST(RefineTets, BoundarySplitsLieOnTheirModelFace) {
  Mesh m = test::tet_grid(6, 6, 6);
  test::scale_x(m, 4.0);
  RefineOptions o;
  o.sliver = false;
  const RefineResult r = refine_tets(m, nullptr, o);
  ASSERT_GT(r.stats.insertions_face + r.stats.insertions_edge, 0);
  const std::array<double, 3> size{24, 6, 6};
  for (const lineage::Insertion& l : r.insertions) {
    const double* p = r.mesh.point(l.node);
    if (l.kind == lineage::InsertionKind::BoundaryFace) {
      const int axis = (l.entity - 1) / 2, side = (l.entity - 1) % 2;
      EXPECT_NEAR(p[axis], side ? size[axis] : 0.0, 1e-12) << "node " << l.node;
      EXPECT_GE(l.triangle, 0);
    }
    if (l.kind == lineage::InsertionKind::BoundaryEdge) {
      EXPECT_GE(l.edge[0], 0);
      EXPECT_GE(l.edge_parameter, -1e-12);
      EXPECT_LE(l.edge_parameter, 1 + 1e-12);
      // On a box edge two coordinates sit on the box's bounds.
      int on_bounds = 0;
      for (int k = 0; k < 3; ++k) on_bounds += std::abs(p[k]) < 1e-12 || std::abs(p[k] - size[k]) < 1e-12;
      EXPECT_GE(on_bounds, 2) << "node " << l.node;
    }
  }
}

TEST(RefineTets, DisplacedBoxKeepsGoodTets) {
  const Mesh m = test::displaced_box(8, 0.25, 11);
  ASSERT_GT(count_over(m, 2.0), 0u);
  const RefineResult r = refine_tets(m, nullptr, RefineOptions{});
  EXPECT_EQ(r.stats.bad_after, 0);
  EXPECT_EQ(count_over(r.mesh, 2.0), 0u);
  expect_invariants(m, r.mesh);
  expect_survivors_in_order(m, r.mesh, r.stats.kept);
  EXPECT_GT(r.stats.kept, static_cast<std::int64_t>(m.block(ElementType::Tetrahedron).size() * 3 / 4));
  // Nodes of the input keep their index; boundary nodes keep their place.
  for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v) {
    bool boundary = false;
    for (int k = 0; k < 3; ++k) boundary = boundary || m.point(v)[k] == 0.0 || m.point(v)[k] == 8.0;
    if (boundary) {
      for (int k = 0; k < 3; ++k) EXPECT_EQ(r.mesh.point(v)[k], m.point(v)[k]);
    }
  }
}

TEST(RefineTets, RerunsAreIdentical) {
  const Mesh m = test::displaced_box(6, 0.25, 5);
  const RefineResult a = refine_tets(m, nullptr, RefineOptions{});
  const RefineResult b = refine_tets(m, nullptr, RefineOptions{});
  EXPECT_EQ(a.mesh.coords, b.mesh.coords);
  EXPECT_EQ(a.mesh.block(ElementType::Tetrahedron).nodes, b.mesh.block(ElementType::Tetrahedron).nodes);
  EXPECT_EQ(a.mesh.block(ElementType::Triangle).nodes, b.mesh.block(ElementType::Triangle).nodes);
  EXPECT_EQ(medit_ascii_bytes(a.mesh, {}), medit_ascii_bytes(b.mesh, {}));
}

// The model asked for when insertion begins (refine loads it meanwhile):
// asked once, after the swaps, and the result is the pointer overload's.
TEST(RefineTets, TheModelIsAskedForOnceWhenInsertionBegins) {
  const Mesh m = test::displaced_box(6, 0.25, 5);
  const RefineResult direct = refine_tets(m, static_cast<const MeshModel*>(nullptr), RefineOptions{});
  int asked = 0;
  const RefineResult lazy = refine_tets(
      m,
      [&]() -> const MeshModel* {
        ++asked;
        return nullptr;
      },
      RefineOptions{});
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(medit_ascii_bytes(lazy.mesh, {}), medit_ascii_bytes(direct.mesh, {}));
  EXPECT_EQ(lazy.stats.insertions(), direct.stats.insertions());
  // A mesh refine cannot work on fails before the model is asked for.
  Mesh inverted = m;
  std::vector<Index>& corners = inverted.block(ElementType::Tetrahedron).nodes;
  std::swap(corners[0], corners[1]);
  asked = 0;
  EXPECT_THROW(refine_tets(
                   inverted,
                   [&]() -> const MeshModel* {
                     ++asked;
                     return nullptr;
                   },
                   RefineOptions{}),
               Error);
  EXPECT_EQ(asked, 0);
}

TEST(RefineTets, NoInsertOnlyFlips) {
  // Step 1 flips only where a bad tet's radius-edge drops; this box has such flips.
  const Mesh m = test::displaced_box(8, 0.25, 11);
  RefineOptions o;
  o.insert = false;
  o.sliver = false;
  const RefineResult r = refine_tets(m, nullptr, o);
  EXPECT_EQ(r.stats.insertions(), 0);
  EXPECT_EQ(r.mesh.node_count(), m.node_count());
  EXPECT_EQ(r.mesh.coords, m.coords);
  EXPECT_GT(r.stats.swap_flips.total(), 0);
  expect_invariants(m, r.mesh);
}

TEST(RefineTets, GoodMeshIsUntouched) {
  const Mesh m = test::tet_grid(4, 4, 4);
  const RefineResult r = refine_tets(m, nullptr, RefineOptions{});
  EXPECT_TRUE(r.stats.target_met);
  EXPECT_EQ(r.stats.kept, static_cast<std::int64_t>(m.block(ElementType::Tetrahedron).size()));
  EXPECT_EQ(r.mesh.block(ElementType::Tetrahedron).nodes, m.block(ElementType::Tetrahedron).nodes);
  EXPECT_EQ(r.mesh.block(ElementType::Triangle).nodes, m.block(ElementType::Triangle).nodes);
  EXPECT_EQ(r.mesh.block(ElementType::Edge).nodes, m.block(ElementType::Edge).nodes);
}

TEST(RefineTets, InvertedInputIsRejected) {
  Mesh m = test::tet_grid(2, 2, 2);
  std::swap(m.block(ElementType::Tetrahedron).nodes[0], m.block(ElementType::Tetrahedron).nodes[1]);
  EXPECT_THROW(refine_tets(m, nullptr, RefineOptions{}), Error);
}

TEST(RefineTets, CylinderBoundaryStaysOnTheModelAndNoFigureGetsWorse) {
  Mesh m = read_mesh(std::string(PAM_TEST_DATA) + "/refine/cylinder-mesh.msh");
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 2] *= 2.0;  // the model is 2 high
  const DesignModel design = DesignModel::load(std::string(PAM_TEST_DATA) + "/refine/cylinder-model.msh");
  const MeshModel model(design);
  RefineOptions o;
  o.radius_edge = 1.4;
  o.sliver = false;
  const RefineResult r = refine_tets(m, &model, o);
  ASSERT_GT(r.stats.insertions_face + r.stats.insertions_edge, 0);
  EXPECT_EQ(count_not_positive(r.mesh), 0u);
  test::expect_conforming_with_boundary(r.mesh);
  // The model's triangles (size 0.08 on radius 1) are within h^2 / (8 R) of
  // the true cylinder; projected nodes are on them.
  const double chordal = 0.08 * 0.08 / 8.0 * 1.5;
  int on_side = 0;
  for (const lineage::Insertion& l : r.insertions) {
    if (l.kind == lineage::InsertionKind::Interior) continue;
    const double* p = r.mesh.point(l.node);
    const double radius = std::hypot(p[0], p[1]);
    const bool cap = std::abs(p[2]) < 1e-9 || std::abs(p[2] - 2.0) < 1e-9;
    if (!cap) {
      ++on_side;
      EXPECT_NEAR(radius, 1.0, chordal) << "node " << l.node;
      EXPECT_TRUE(l.projected);
    }
  }
  EXPECT_GT(on_side, 0);
  // The curved side moves the volume by at most the projection (well under 1%).
  const auto before = region_volumes(m), after = region_volumes(r.mesh);
  for (const auto& [ref, v] : before) EXPECT_NEAR(static_cast<double>(after.at(ref) / v), 1.0, 1e-2);
  // And no reported figure worse than the input's (the quality floor).
  ASSERT_GT(r.stats.insertions(), 0);
  EXPECT_EQ(r.stats.bad_after, 0);
  test::expect_no_figure_worse(m, r.mesh);
}

TEST(RefineTets, SliversWithOnlyBoundaryNodesSlideOnTheModel) {
  // A bound the cylinder's free nodes cannot reach: the slivers left get
  // their boundary nodes moved, each kept on its model face or edge.
  Mesh m = read_mesh(std::string(PAM_TEST_DATA) + "/refine/cylinder-mesh.msh");
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 2] *= 2.0;
  const DesignModel design = DesignModel::load(std::string(PAM_TEST_DATA) + "/refine/cylinder-model.msh");
  const MeshModel model(design);
  RefineOptions o;
  o.radius_edge = 2.0;
  o.min_dihedral = 25;
  o.insert = false;
  o.swap = false;
  const RefineResult with_model = refine_tets(m, &model, o);
  const RefineResult without = refine_tets(m, nullptr, o);
  EXPECT_GT(with_model.stats.boundary_perturbations, 0);
  EXPECT_EQ(without.stats.boundary_perturbations, 0);
  EXPECT_GT(with_model.stats.perturbations, without.stats.perturbations);
  EXPECT_LT(with_model.stats.slivers_after, without.stats.slivers_after);
  EXPECT_EQ(count_not_positive(with_model.mesh), 0u);
  test::expect_conforming_with_boundary(with_model.mesh);
  // No insertion: the same nodes. Boundary nodes that moved are still on
  // the cylinder (within the model's chordal error) or on their cap.
  ASSERT_EQ(with_model.mesh.node_count(), m.node_count());
  const double chordal = 0.08 * 0.08 / 8.0 * 1.5;
  int moved = 0;
  const ElementBlock& tris = m.block(ElementType::Triangle);
  std::vector<std::uint8_t> on_boundary(m.node_count(), 0);
  for (std::size_t e = 0; e < tris.size(); ++e)
    for (int k = 0; k < 3; ++k) on_boundary[static_cast<std::size_t>(tris.element(e)[k])] = 1;
  for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v) {
    if (!on_boundary[static_cast<std::size_t>(v)]) continue;
    const double *a = m.point(v), *b = with_model.mesh.point(v);
    if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) {
      EXPECT_EQ(without.mesh.point(v)[0], a[0]);  // without a model no boundary node moves
      continue;
    }
    ++moved;
    const bool cap = std::abs(a[2]) < 1e-9 || std::abs(a[2] - 2.0) < 1e-9;
    if (cap) {
      EXPECT_EQ(b[2], a[2]) << "node " << v << " left its cap";
    } else {
      EXPECT_NEAR(std::hypot(b[0], b[1]), 1.0, chordal) << "node " << v << " left the cylinder";
    }
  }
  EXPECT_GT(moved, 0);
  // Volumes move only by the sag on the curved side.
  const auto before = region_volumes(m), after = region_volumes(with_model.mesh);
  for (const auto& [ref, vol] : before) EXPECT_NEAR(static_cast<double>(after.at(ref) / vol), 1.0, 1e-3);
}

TEST(RefineTets, FloorMakesNoSliverPlainCircumcentresWould) {
  const Mesh m = test::stretched_displaced_box();
  RefineOptions plain;
  plain.sliver = false;
  plain.quality_floor = false;
  const RefineResult p = refine_tets(m, nullptr, plain);
  ASSERT_EQ(p.stats.bad_after, 0);
  // Without the floor the insertions leave tets well below the input's worst.
  ASSERT_LT(test::worst_of(p.mesh).min_dihedral, test::worst_of(m).min_dihedral - 5.0);

  RefineOptions floored = plain;
  floored.quality_floor = true;
  const RefineResult r = refine_tets(m, nullptr, floored);
  EXPECT_TRUE(r.stats.target_met);
  EXPECT_EQ(test::count_over(r.mesh, 2.0), 0u);
  EXPECT_EQ(r.stats.unfloored, 0);
  EXPECT_EQ(r.stats.relaxed, 0);
  test::expect_no_figure_worse(m, r.mesh);
}

// One flat tet (a cap: its apex 0.05 above the base), alone: no free node,
// no model to slide on, no flip, and any point inserted in it makes flat
// tets again. Sliver removal cannot lift it.
Mesh lone_cap() {
  Mesh m;
  m.coords = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 0.05};
  m.node_refs.assign(4, 0);
  const Index t[4] = {0, 1, 2, 3};
  m.block(ElementType::Tetrahedron).add(t, 1);
  return m;
}

// "Target met" means every bound asked for holds: a sliver below D that
// refine could not lift (its input's worst) is not met, and the report says
// what is left; min(D, the input's worst) is only reported beside it.
TEST(RefineTets, TargetMetMeansEveryBoundHoldsNotTheInputsOwnWorst) {
  const Mesh m = lone_cap();
  const double worst = test::worst_of(m).min_dihedral;
  ASSERT_LT(worst, 10.0);
  RefineOptions o;
  o.radius_edge = 100;  // the cap's radius-edge (about 10) is within it
  o.min_dihedral = 10;
  const RefineResult r = refine_tets(m, nullptr, o);
  EXPECT_FALSE(r.stats.target_met);
  EXPECT_EQ(r.stats.bad_after, 0);
  EXPECT_EQ(r.stats.slivers_after, 1);
  EXPECT_DOUBLE_EQ(r.stats.sliver_bound, worst);
  EXPECT_EQ(r.stats.slivers_below_bound, 0);  // what "target met" once meant
  EXPECT_DOUBLE_EQ(r.stats.worst_min_dihedral_after, worst);
  EXPECT_EQ(r.stats.stop, RefineStop::NotRun);
  const nlohmann::ordered_json left = refine_left_json(r.stats, o);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0]["metric"], "min_dihedral");
  EXPECT_EQ(left[0]["bound"], 10.0);
  EXPECT_EQ(left[0]["failing"], 1);
  EXPECT_DOUBLE_EQ(left[0]["worst"].get<double>(), worst);

  // A bound the cap meets is met, and nothing is left.
  o.min_dihedral = worst / 2;
  const RefineResult met = refine_tets(m, nullptr, o);
  EXPECT_TRUE(met.stats.target_met);
  EXPECT_TRUE(refine_left_json(met.stats, o).empty());
}

// The stretched cylinder at B = 1.4 asks for deep refinement. Without the
// short-edge guard some new edges end up under a quarter of the smallest
// local edge length the input has anywhere; with the guard at 0.25 none
// does (what it cannot refine it leaves, and says so).
TEST(RefineTets, TheShortEdgeGuardKeepsNewEdgesAboveItsFractionOfTheInputsLocalSize) {
  Mesh m = read_mesh(std::string(PAM_TEST_DATA) + "/refine/cylinder-mesh.msh");
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 2] *= 2.0;
  const DesignModel design = DesignModel::load(std::string(PAM_TEST_DATA) + "/refine/cylinder-model.msh");
  const MeshModel model(design);
  std::vector<double> local = sizing::local_edge_length(m);
  const double smallest = *std::min_element(local.begin(), local.end());
  ASSERT_GT(smallest, 0);
  // The shortest edge at a node refine added.
  const auto shortest_new_edge = [&](const Mesh& out) {
    const ElementBlock& tets = out.block(ElementType::Tetrahedron);
    double shortest = INFINITY;
    for (std::size_t e = 0; e < tets.size(); ++e) {
      const Index* v = tets.element(e);
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          if (v[i] < static_cast<Index>(m.node_count()) && v[j] < static_cast<Index>(m.node_count())) continue;
          const double* a = out.point(v[i]);
          const double* b = out.point(v[j]);
          shortest = std::min(shortest, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                                  (a[2] - b[2]) * (a[2] - b[2])));
        }
    }
    return shortest;
  };
  RefineOptions o;
  o.radius_edge = 1.4;
  o.sliver = false;  // no node moves after insertion
  o.min_edge_fraction = 0;
  const RefineResult plain = refine_tets(m, &model, o);
  ASSERT_GT(plain.stats.insertions(), 0);
  EXPECT_LT(shortest_new_edge(plain.mesh), 0.25 * smallest);
  o.min_edge_fraction = 0.25;
  const RefineResult guarded = refine_tets(m, &model, o);
  ASSERT_GT(guarded.stats.insertions(), 0);
  EXPECT_GE(shortest_new_edge(guarded.mesh), 0.25 * smallest);
  EXPECT_LT(guarded.stats.insertions(), plain.stats.insertions());
  EXPECT_EQ(count_not_positive(guarded.mesh), 0u);
  test::expect_conforming_with_boundary(guarded.mesh);
}

// The early stop: a window of W insertions that takes fewer than W / 2 tets
// off those over the bound ends insertion, and says so; never with a size
// (splitting an oversized tet leaves several over their size for a while).
TEST(RefineTets, StopsInsertingWhenAWindowOfInsertionsTakesTooFewTetsOffTheBound) {
  Mesh m = read_mesh(std::string(PAM_TEST_DATA) + "/refine/cylinder-mesh.msh");
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 2] *= 2.0;
  RefineOptions o;
  o.radius_edge = 1.4;
  o.sliver = false;
  o.min_edge_fraction = 0;
  o.progress_window = 0;
  const RefineResult full = refine_tets(m, nullptr, o);
  EXPECT_EQ(full.stats.stop, RefineStop::QueueEmpty);
  o.progress_window = 4;
  const RefineResult early = refine_tets(m, nullptr, o);
  EXPECT_EQ(early.stats.stop, RefineStop::NoProgress);
  EXPECT_GE(early.stats.insertions(), 4);
  EXPECT_LT(early.stats.insertions(), full.stats.insertions());
  EXPECT_FALSE(early.stats.target_met);
  EXPECT_EQ(count_not_positive(early.mesh), 0u);
  // Each window before the last one took at least two tets off: the same
  // run with the budget one insertion short of where it stopped ends on
  // the budget.
  o.max_insertions = early.stats.insertions() - 1;
  EXPECT_EQ(refine_tets(m, nullptr, o).stats.stop, RefineStop::Budget);
  o.max_insertions = -1;
  o.size = 0.6;
  EXPECT_NE(refine_tets(m, nullptr, o).stats.stop, RefineStop::NoProgress);
}

// A copy far from any shape a Delaunay refinement mends: the cylinder
// pressed to 0.3 of its height and stretched 3x across. Insertion there
// leaves more tets over the bound than it began with; refine gives up at
// the early stop, and only with give_up off goes on to sliver removal.
TEST(RefineTets, GivesUpWhereInsertionLeavesMoreTetsOverTheBoundThanItBeganWith) {
  Mesh m = read_mesh(std::string(PAM_TEST_DATA) + "/refine/cylinder-mesh.msh");
  for (std::size_t v = 0; v < m.node_count(); ++v) {
    m.coords[3 * v] *= 3.0;
    m.coords[3 * v + 2] *= 0.3;
  }
  RefineOptions o;
  o.radius_edge = 2.5;
  o.min_dihedral = 10;
  o.progress_window = 20;
  const RefineResult gave_up = refine_tets(m, nullptr, o);
  EXPECT_EQ(gave_up.stats.stop, RefineStop::GaveUp);
  EXPECT_STREQ(refine_stop_name(gave_up.stats.stop), "gave up");
  EXPECT_FALSE(gave_up.stats.target_met);
  EXPECT_GT(gave_up.stats.bad_after, gave_up.stats.bad_before);
  // Within the early stop's window of insertions, and nothing after them.
  EXPECT_LE(gave_up.stats.insertions(), 2 * o.progress_window);
  EXPECT_EQ(gave_up.stats.perturbations, 0);
  EXPECT_EQ(gave_up.stats.sliver_flips.flip23 + gave_up.stats.sliver_flips.flip32, 0);
  EXPECT_FALSE(gave_up.stats.loose_rerun);
  EXPECT_GT(gave_up.stats.slivers_after, 0);
  EXPECT_EQ(count_not_positive(gave_up.mesh), 0u);
  expect_invariants(m, gave_up.mesh, 1e-9);

  o.give_up = false;
  const RefineResult went_on = refine_tets(m, nullptr, o);
  EXPECT_EQ(went_on.stats.stop, RefineStop::NoProgress);
  EXPECT_GT(went_on.stats.perturbations + went_on.stats.sliver_flips.flip23 + went_on.stats.sliver_flips.flip32, 0);
}

// Where refinement finishes, giving up never comes into it: the same mesh
// with it on and off.
TEST(RefineTets, GivingUpLeavesARefinementThatFinishesAsItWas) {
  Mesh m = read_mesh(std::string(PAM_TEST_DATA) + "/refine/cylinder-mesh.msh");
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 2] *= 2.0;
  RefineOptions o;
  o.radius_edge = 2.5;
  o.min_dihedral = 10;
  const RefineResult on = refine_tets(m, nullptr, o);
  EXPECT_TRUE(on.stats.target_met);
  o.give_up = false;
  const RefineResult off = refine_tets(m, nullptr, o);
  EXPECT_EQ(on.mesh.coords, off.mesh.coords);
  EXPECT_EQ(on.mesh.block(ElementType::Tetrahedron).nodes, off.mesh.block(ElementType::Tetrahedron).nodes);
  EXPECT_EQ(on.stats.insertions(), off.stats.insertions());
}

}  // namespace
}  // namespace pam::refine
