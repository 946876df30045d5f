#include "smooth/smooth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <utility>

#include "core/error.h"
#include "quality/mesh_quality.h"
#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::BoxConstraints;

Mesh grid(ElementType type, int n) {
  return element_dimension(type) == 3 ? testing::cube_grid(n, type) : testing::square_grid(n, type);
}

constexpr SmoothMethod kMethods[] = {SmoothMethod::Laplace, SmoothMethod::Smart, SmoothMethod::Optimize,
                                     SmoothMethod::Regularized};
constexpr ElementType kTypes[] = {ElementType::Tetrahedron, ElementType::Hexahedron, ElementType::Triangle,
                                  ElementType::Quadrilateral};

TEST(SmoothSmooth, MethodNamesRoundTrip) {
  for (SmoothMethod m : kMethods) EXPECT_EQ(smooth_method_from_name(smooth_method_name(m)), m);
  EXPECT_FALSE(smooth_method_from_name("laplacian").has_value());
}

// Property: from a valid input no method produces an inverted element, the
// worst mean ratio does not drop (smart, optimize: regularized lowers a sum,
// which may trade the worst element for the others), Fixed nodes stay and
// boundary nodes stay on their walls; over several seeds.
TEST(SmoothSmooth, NeverInvertsAValidInput) {
  for (ElementType type : kTypes)
    for (unsigned seed : {1u, 2u, 3u, 4u}) {
      const int n = element_dimension(type) == 3 ? 3 : 5;
      Mesh input = grid(type, n);
      const BoxConstraints box(input);
      testing::perturb(input, box, 1.0 / n, 0.45, seed);
      for (SmoothMethod method : kMethods) {
        Mesh m = input;
        SmoothOptions o;
        o.method = method;
        o.iterations = 4;
        const SmoothReport r = smooth_mesh(m, box, o);
        ASSERT_EQ(r.before.inverted, 0u);
        EXPECT_EQ(r.after.inverted, 0u) << element_type_name(type) << " " << smooth_method_name(method) << " " << seed;
        if (method == SmoothMethod::Smart || method == SmoothMethod::Optimize) {
          EXPECT_GE(r.after.worst_mean_ratio, r.before.worst_mean_ratio);
        }
        for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v) {
          EXPECT_TRUE(box.holds(v, m.point(v)));
          if (box.motion(v) == NodeMotion::Fixed) {
            for (int k = 0; k < 3; ++k) EXPECT_EQ(m.point(v)[k], input.point(v)[k]);
          }
        }
      }
    }
}

// The largest radius-edge and smallest dihedral angle over the tets.
std::pair<double, double> tet_extremes(const Mesh& m) {
  double worst_re = 0, worst_dihedral = 180;
  const Metric metrics[2] = {Metric::RadiusEdge, Metric::MinDihedral};
  for (std::size_t e = 0; e < m.block(ElementType::Tetrahedron).size(); ++e) {
    double v[2];
    element_metrics(m, ElementType::Tetrahedron, e, metrics, 2, v);
    worst_re = std::max(worst_re, v[0]);
    worst_dihedral = std::min(worst_dihedral, v[1]);
  }
  return {worst_re, worst_dihedral};
}

// Property: with a guard, bounds the input meets (its own worst radius-edge
// and smallest dihedral angle) still hold after every method, where the
// Laplacians alone break them: the input is an optimised mesh, as after
// refine, whose worst elements a mean-ratio-driven move can trade away.
TEST(SmoothSmooth, KeepHoldsBoundsTheInputMeets) {
  Mesh input = testing::cube_grid(4, ElementType::Tetrahedron);
  const BoxConstraints box(input);
  testing::perturb(input, box, 0.25, 0.3, 6);
  SmoothOptions first;
  first.iterations = 3;
  smooth_mesh(input, box, first);
  const auto [input_re, input_dihedral] = tet_extremes(input);
  int broken_without_guard = 0;
  char re_bound[64], dihedral_bound[64];
  std::snprintf(re_bound, sizeof re_bound, "radius_edge<=%.17g", input_re);
  std::snprintf(dihedral_bound, sizeof dihedral_bound, "min_dihedral>=%.17g", input_dihedral);
  for (SmoothMethod method : kMethods) {
    SmoothOptions o;
    o.method = method;
    Mesh free_mesh = input;
    smooth_mesh(free_mesh, box, o);
    const auto [free_re, free_dihedral] = tet_extremes(free_mesh);
    broken_without_guard += free_re > input_re || free_dihedral < input_dihedral;
    Mesh kept = input;
    o.keep = {parse_requirement(re_bound), parse_requirement(dihedral_bound), parse_requirement("inverted==0")};
    const SmoothReport r = smooth_mesh(kept, box, o);
    const auto [kept_re, kept_dihedral] = tet_extremes(kept);
    EXPECT_LE(kept_re, input_re) << smooth_method_name(method);
    EXPECT_GE(kept_dihedral, input_dihedral) << smooth_method_name(method);
    EXPECT_GT(r.nodes_moved, 0u);
    if (free_re > input_re || free_dihedral < input_dihedral) {
      EXPECT_GT(r.moves_refused_by_keep, 0u);
    }
  }
  EXPECT_GE(broken_without_guard, 2);  // laplace and smart
}

TEST(SmoothSmooth, ChangedCellsSelectTheRegion) {
  Mesh input = testing::cube_grid(3, ElementType::Tetrahedron);
  const BoxConstraints box(input);
  testing::perturb(input, box, 1.0 / 3, 0.3, 3);

  Mesh m = input;
  SmoothOptions o;
  o.changed_cells.assign(m.element_count(), 0);
  o.layers = 2;
  SmoothReport r = smooth_mesh(m, box, o);
  EXPECT_EQ(r.changed_elements, 0u);
  EXPECT_EQ(r.elements_selected, 0u);
  EXPECT_EQ(r.nodes_moved, 0u);
  EXPECT_EQ(m.coords, input.coords);

  // One changed tet, one ring: the tets sharing a node with it.
  const std::size_t changed = 40;
  o.changed_cells[m.cell_offset(ElementType::Tetrahedron) + changed] = 1;
  o.layers = 1;
  const Index* t = input.block(ElementType::Tetrahedron).element(changed);
  std::size_t ring = 0;
  for (std::size_t e = 0; e < input.block(ElementType::Tetrahedron).size(); ++e) {
    const Index* u = input.block(ElementType::Tetrahedron).element(e);
    ring += std::any_of(u, u + 4, [&](Index n) { return std::count(t, t + 4, n) > 0; });
  }
  r = smooth_mesh(m, box, o);
  EXPECT_EQ(r.changed_elements, 1u);
  EXPECT_EQ(r.elements_selected, ring);
  EXPECT_GT(r.nodes_moved, 0u);

  // With a poor region as well: their union.
  Mesh u = input;
  SmoothOptions both = o;
  both.poor_cells.assign(u.element_count(), 0);
  both.poor_cells[u.cell_offset(ElementType::Tetrahedron)] = 1;
  both.layers = 0;
  const SmoothReport ru = smooth_mesh(u, box, both);
  EXPECT_EQ(ru.elements_selected, 2u);
  EXPECT_EQ(ru.changed_elements, 1u);

  SmoothOptions wrong;
  wrong.changed_cells.assign(3, 1);
  EXPECT_THROW(smooth_mesh(u, box, wrong), pam::Error);
}

TEST(SmoothSmooth, ARegionsReportIsTheWholeMeshMeasuredAfresh) {
  // A region's smoothing measures again only the elements around the nodes
  // it moved: its figures must be those of the whole mesh measured anew,
  // bit for bit, and the nodes outside the region must not have moved.
  for (SmoothMethod method : kMethods)
    for (ElementType type : kTypes) {
      Mesh m = grid(type, 4);
      const BoxConstraints box(m);
      testing::perturb(m, box, 0.25, 0.35, 7);
      const Mesh input = m;
      SmoothOptions o;
      o.method = method;
      o.changed_cells.assign(m.element_count(), 0);
      const std::size_t first = m.cell_offset(type);
      for (std::size_t e = 0; e < m.block(type).size(); e += 7) o.changed_cells[first + e] = 1;
      o.layers = 1;
      const SmoothReport r = smooth_mesh(m, box, o);
      ASSERT_GT(r.nodes_moved, 0u) << smooth_method_name(method) << " " << element_type_name(type);
      const SmoothingDomain d(m, box);
      const QualitySummary fresh = quality_summary(m, d);
      EXPECT_EQ(r.after.elements, fresh.elements);
      EXPECT_EQ(r.after.inverted, fresh.inverted);
      EXPECT_EQ(r.after.worst_mean_ratio, fresh.worst_mean_ratio) << smooth_method_name(method);
      EXPECT_EQ(r.after.mean_mean_ratio, fresh.mean_mean_ratio) << smooth_method_name(method);
      const QualitySummary before = quality_summary(input, SmoothingDomain(input, box));
      EXPECT_EQ(r.before.mean_mean_ratio, before.mean_mean_ratio);
      EXPECT_EQ(r.before.worst_mean_ratio, before.worst_mean_ratio);
    }
}

TEST(SmoothSmooth, AGrownRegionKeepsEveryOtherNodeInPlace) {
  // One poor tet grown by two rings (by passes over the elements, before
  // any adjacency is built): the region has the elements the definition
  // gives, the run is repeatable, and no node outside the region moves.
  Mesh a = testing::cube_grid(4, ElementType::Tetrahedron);
  const BoxConstraints box(a);
  testing::perturb(a, box, 0.25, 0.35, 11);
  const Mesh input = a;
  SmoothOptions o;
  o.poor_cells.assign(a.element_count(), 0);
  o.poor_cells[a.cell_offset(ElementType::Tetrahedron) + 100] = 1;
  o.layers = 2;
  Mesh b = input;
  const SmoothReport ra = smooth_mesh(a, box, o);
  const SmoothReport rb = smooth_mesh(b, box, o);
  EXPECT_EQ(a.coords, b.coords);
  EXPECT_EQ(ra.nodes_moved, rb.nodes_moved);
  // The region: two rings around tet 100, by the definition (a node of the ring before).
  const ElementBlock& tets = input.block(ElementType::Tetrahedron);
  std::vector<std::uint8_t> in(tets.size(), 0);
  in[100] = 1;
  for (int layer = 0; layer < 2; ++layer) {
    std::vector<std::uint8_t> nodes(input.node_count(), 0);
    for (std::size_t e = 0; e < tets.size(); ++e)
      if (in[e])
        for (int k = 0; k < 4; ++k) nodes[static_cast<std::size_t>(tets.element(e)[k])] = 1;
    for (std::size_t e = 0; e < tets.size(); ++e)
      for (int k = 0; k < 4; ++k) in[e] = in[e] || nodes[static_cast<std::size_t>(tets.element(e)[k])];
  }
  EXPECT_EQ(ra.elements_selected, static_cast<std::size_t>(std::count(in.begin(), in.end(), 1)));
  std::vector<std::uint8_t> region_nodes(input.node_count(), 0);
  for (std::size_t e = 0; e < tets.size(); ++e)
    if (in[e])
      for (int k = 0; k < 4; ++k) region_nodes[static_cast<std::size_t>(tets.element(e)[k])] = 1;
  for (std::size_t n = 0; n < input.node_count(); ++n) {
    if (region_nodes[n]) continue;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.coords[3 * n + k], input.coords[3 * n + k]) << "node " << n;
  }
  EXPECT_GT(ra.nodes_moved, 0u);
}

TEST(SmoothSmooth, OptimizeImprovesEveryElementType) {
  for (ElementType type : kTypes) {
    const int n = element_dimension(type) == 3 ? 4 : 6;
    Mesh m = grid(type, n);
    const BoxConstraints box(m);
    testing::perturb(m, box, 1.0 / n, 0.4, 99);
    const SmoothReport r = smooth_mesh(m, box, {});
    EXPECT_GT(r.after.worst_mean_ratio, r.before.worst_mean_ratio + 0.05) << element_type_name(type);
    EXPECT_GT(r.after.mean_mean_ratio, r.before.mean_mean_ratio) << element_type_name(type);
    EXPECT_GT(r.nodes_moved, 0u);
    EXPECT_LE(r.nodes_moved, r.nodes_movable);
  }
}

TEST(SmoothSmooth, IdenticalAcrossRuns) {
  for (SmoothMethod method : kMethods) {
    Mesh a = testing::cube_grid(3, ElementType::Tetrahedron);
    const BoxConstraints box(a);
    testing::perturb(a, box, 1.0 / 3, 0.4, 17);
    Mesh b = a;
    SmoothOptions o;
    o.method = method;
    const SmoothReport ra = smooth_mesh(a, box, o);
    const SmoothReport rb = smooth_mesh(b, box, o);
    EXPECT_EQ(a.coords, b.coords);  // bit for bit
    EXPECT_EQ(ra.nodes_moved, rb.nodes_moved);
    EXPECT_EQ(ra.after.worst_mean_ratio, rb.after.worst_mean_ratio);
    EXPECT_FALSE(ra.seconds.has_value());
  }
}

TEST(SmoothSmooth, UntanglesAndReportsIt) {
  Mesh m = testing::cube_grid(4, ElementType::Hexahedron);
  const BoxConstraints box(m);
  m.point(testing::grid_node(4, 2, 2, 2))[2] += 0.4;  // through the layer above
  const SmoothReport r = smooth_mesh(m, box, {});
  EXPECT_GT(r.before.inverted, 0u);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_GT(r.untangling_sweeps, 0);
  EXPECT_GT(r.after.worst_mean_ratio, 0.0);
}

TEST(SmoothSmooth, ReportsWhatCannotBeUntangled) {
  // Every node of this single tet is a corner of the box: nothing may move.
  Mesh m = testing::cube_grid(1, ElementType::Tetrahedron);
  std::swap(m.block(ElementType::Tetrahedron).element(0)[1], m.block(ElementType::Tetrahedron).element(0)[2]);
  const BoxConstraints box(m);
  const SmoothReport r = smooth_mesh(m, box, {});
  EXPECT_EQ(r.before.inverted, 1u);
  EXPECT_EQ(r.after.inverted, 1u);
  EXPECT_EQ(r.nodes_moved, 0u);
  EXPECT_EQ(r.nodes_movable, 0u);
}

TEST(SmoothSmooth, SphereSurfaceStaysOnTheSphere) {
  Mesh m = testing::sphere_mesh(5);
  const testing::SphereConstraints sphere({0, 1, 2});
  testing::perturb(m, sphere, 0.25, 0.4, 8);
  for (SmoothMethod method : kMethods) {
    Mesh s = m;
    SmoothOptions o;
    o.method = method;
    const SmoothReport r = smooth_mesh(s, sphere, o);
    EXPECT_EQ(r.frame, OrientationFrame::Surface);
    EXPECT_EQ(r.after.inverted, 0u);
    EXPECT_GT(r.after.mean_mean_ratio, r.before.mean_mean_ratio) << smooth_method_name(method);
    for (Index v = 0; v < static_cast<Index>(s.node_count()); ++v) EXPECT_NEAR(norm(to_vec3(s.point(v))), 1.0, 1e-14);
    for (Index v = 0; v < 3; ++v) EXPECT_EQ(to_vec3(s.point(v)), to_vec3(m.point(v)));
  }
}

TEST(SmoothSmooth, DiskBoundaryStaysOnTheCircle) {
  Mesh m = testing::disk_grid(8, ElementType::Triangle);
  const testing::CircleConstraints circle(m);
  const SmoothReport r = smooth_mesh(m, circle, {});
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_GT(r.after.worst_mean_ratio, r.before.worst_mean_ratio);
  EXPECT_EQ(r.nodes_by_motion[static_cast<int>(NodeMotion::Curve)], 32u);
  for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v)
    if (circle.motion(v) == NodeMotion::Curve) {
      EXPECT_NEAR(std::hypot(m.point(v)[0], m.point(v)[1]), 1.0, 1e-14);
    }
}

// Nodes of the 10x10 quad grid outside the 5x5 block of nodes centred on
// node (5, 5) must not move.
void expect_only_centre_moved(const Mesh& m, const Mesh& input) {
  for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v) {
    const int i = v % 11, j = v / 11;
    if (std::abs(i - 5) > 2 || std::abs(j - 5) > 2) {
      EXPECT_EQ(to_vec3(m.point(v)), to_vec3(input.point(v)));
    }
  }
}

Mesh grid_with_a_bad_node() {
  Mesh m = testing::square_grid(10, ElementType::Quadrilateral);
  const Index bad = testing::grid_node(10, 5, 5);
  m.point(bad)[0] += 0.07;
  m.point(bad)[1] += 0.06;
  return m;
}

TEST(SmoothSmooth, PoorCellsAndLayersBoundTheRegion) {
  Mesh m = grid_with_a_bad_node();
  const BoxConstraints box(m);
  const Mesh input = m;
  SmoothOptions o;
  o.poor_cells.assign(m.element_count(), 0);
  for (int q : {44, 45, 54, 55}) o.poor_cells[q] = 1;  // the 4 quads around node (5, 5)
  o.layers = 1;
  const SmoothReport r = smooth_mesh(m, box, o);
  EXPECT_EQ(r.elements_selected, 16u);
  EXPECT_EQ(r.nodes_movable, 25u);
  EXPECT_GT(r.after.worst_mean_ratio, r.before.worst_mean_ratio);
  expect_only_centre_moved(m, input);
}

TEST(SmoothSmooth, OnlyBelowMovesOnlyThePoorRegion) {
  Mesh m = grid_with_a_bad_node();
  const BoxConstraints box(m);
  const Mesh input = m;
  SmoothOptions o;
  o.only_below_mean_ratio = 0.6;
  o.layers = 1;
  const SmoothReport r = smooth_mesh(m, box, o);
  EXPECT_GE(r.elements_selected, 9u);
  EXPECT_LE(r.elements_selected, 16u);
  EXPECT_GT(r.after.worst_mean_ratio, r.before.worst_mean_ratio);
  expect_only_centre_moved(m, input);
}

TEST(SmoothSmooth, TimingOnlyWhenAsked) {
  Mesh m = testing::square_grid(3, ElementType::Triangle);
  const BoxConstraints box(m);
  SmoothOptions o;
  o.measure_time = true;
  EXPECT_TRUE(smooth_mesh(m, box, o).seconds.has_value());
}

TEST(SmoothSmooth, BadOptionsAreBadInput) {
  Mesh m = testing::square_grid(2, ElementType::Triangle);
  const BoxConstraints box(m);
  SmoothOptions o;
  o.iterations = -1;
  EXPECT_THROW(smooth_mesh(m, box, o), pam::Error);
  o = {};
  o.relaxation = 0;
  EXPECT_THROW(smooth_mesh(m, box, o), pam::Error);
  o = {};
  o.layers = -2;
  EXPECT_THROW(smooth_mesh(m, box, o), pam::Error);
}

}  // namespace
}  // namespace pam::smooth
