#include "coarsen/collapse_topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <vector>

#include "mesh/generated_meshes_test_support.h"

namespace pam::coarsen {
namespace {

using simplex::TetComplex;
using simplex::TriComplex;

Index node_at(const TetComplex& c, double x, double y, double z) {
  for (Index v = 0; v < c.node_count(); ++v)
    if (c.point(v)[0] == x && c.point(v)[1] == y && c.point(v)[2] == z) return v;
  return kNoIndex;
}

TEST(CollapseTopology, TheFillingGivesTheStarWithoutTheEdgeTetsToTheKeptNode) {
  const TetComplex c = TetComplex::from_mesh(test::tet_grid(2, 2, 2));
  const Index v = node_at(c, 1, 1, 1), w = node_at(c, 1, 1, 0);
  TetCollapse col;
  ASSERT_TRUE(tet_collapse(c, v, w, col));
  EXPECT_EQ(col.star.size(), col.edge_tets.size() + col.filling.size());
  EXPECT_FALSE(col.edge_tets.empty());
  for (const simplex::NewTet& t : col.filling) {
    EXPECT_EQ(std::count(t.nodes.begin(), t.nodes.end(), v), 0);
    EXPECT_EQ(std::count(t.nodes.begin(), t.nodes.end(), w), 1);
  }
  // v is interior: no constrained piece at it.
  EXPECT_TRUE(col.old_triangles.empty());
  EXPECT_TRUE(col.new_edges.empty());
  // Nodes that are not joined: no collapse.
  EXPECT_FALSE(tet_collapse(c, node_at(c, 0, 0, 0), node_at(c, 2, 2, 2), col));
}

TEST(CollapseTopology, ACollapseOnAFaceMovesItsTrianglesAndAlongAnEdgeItsSegment) {
  const TetComplex c = TetComplex::from_mesh(test::tet_grid(2, 2, 2));
  TetCollapse col;
  // Face node (1,1,0) onto edge node (1,0,0): its triangles without the
  // edge become the kept node's.
  ASSERT_TRUE(tet_collapse(c, node_at(c, 1, 1, 0), node_at(c, 1, 0, 0), col));
  EXPECT_FALSE(col.old_triangles.empty());
  EXPECT_LT(col.new_triangles.size(), col.old_triangles.size());
  for (const auto& s : col.new_triangles) EXPECT_EQ(s.input_index, kNoIndex);
  EXPECT_TRUE(col.new_edges.empty());
  // Edge node (1,0,0) onto corner (0,0,0): the other segment, to (2,0,0), moves.
  ASSERT_TRUE(tet_collapse(c, node_at(c, 1, 0, 0), node_at(c, 0, 0, 0), col));
  ASSERT_EQ(col.new_edges.size(), 1u);
  const auto& e = col.new_edges.front().nodes;
  EXPECT_TRUE((e[0] == node_at(c, 0, 0, 0) && e[1] == node_at(c, 2, 0, 0)) ||
              (e[1] == node_at(c, 0, 0, 0) && e[0] == node_at(c, 2, 0, 0)));
}

TEST(CollapseTopology, TheLinkConditionHoldsInsideAndFailsForAChordBetweenTwoBoundaryNodes) {
  std::vector<Index> scratch;
  {
    // Inside a 3-cube grid the centre's edges keep the topology.
    const TetComplex c = TetComplex::from_mesh(test::tet_grid(3, 3, 3));
    TetCollapse col;
    ASSERT_TRUE(tet_collapse(c, node_at(c, 1, 1, 1), node_at(c, 2, 2, 2), col));
    EXPECT_TRUE(tet_link_condition(c, col, scratch));
    // A boundary node along its face keeps it too.
    ASSERT_TRUE(tet_collapse(c, node_at(c, 1, 1, 0), node_at(c, 2, 2, 0), col));
    EXPECT_TRUE(tet_link_condition(c, col, scratch));
  }
  {
    // In one cube of six tets the diagonal joins two corners through the
    // inside: contracting it would pinch the cube (both ends are on the
    // boundary, the edge is not).
    const TetComplex c = TetComplex::from_mesh(test::tet_grid(1, 1, 1));
    TetCollapse col;
    ASSERT_TRUE(tet_collapse(c, node_at(c, 0, 0, 0), node_at(c, 1, 1, 1), col));
    EXPECT_FALSE(tet_link_condition(c, col, scratch));
  }
}

// The steps a caller evaluating both directions uses (a star it has, the
// filling before the triangles and segments, the link condition's halves with
// the ends' links) give what the one-call forms give, edge by edge of a grid
// with every kind of node.
TEST(CollapseTopology, TheStepwiseFormsGiveTheOneCallForms) {
  const TetComplex c = TetComplex::from_mesh(test::tet_grid(3, 3, 3));
  std::vector<Index> star, kept_star, scratch;
  int compared = 0, refused = 0;
  for (Index t = 0; t < c.tet_slots(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        if (i == j) continue;
        const Index removed = c.tet(t)[i], kept = c.tet(t)[j];
        TetCollapse whole, steps;
        ASSERT_TRUE(tet_collapse(c, removed, kept, whole));
        c.node_star(removed, star);
        ASSERT_TRUE(tet_collapse_star(c, removed, kept, star, steps));
        tet_collapse_filling(c, steps);
        // The grid's segments are its box edges: only nodes on them have any.
        const double* x = c.point(removed);
        int on_side = 0;
        for (int k = 0; k < 3; ++k) on_side += x[k] == 0 || x[k] == 3;
        tet_collapse_pieces(c, steps, on_side < 2);
        EXPECT_EQ(steps.star, whole.star);
        EXPECT_EQ(steps.edge_tets, whole.edge_tets);
        ASSERT_EQ(steps.filling.size(), whole.filling.size());
        for (std::size_t k = 0; k < whole.filling.size(); ++k) EXPECT_EQ(steps.filling[k].nodes, whole.filling[k].nodes);
        EXPECT_EQ(steps.old_triangles, whole.old_triangles);
        EXPECT_EQ(steps.new_triangles.size(), whole.new_triangles.size());
        EXPECT_EQ(steps.new_edges.size(), whole.new_edges.size());
        c.node_star(kept, kept_star);
        TetLink lr, lk;
        tet_link(c, removed, star, lr);
        tet_link(c, kept, kept_star, lk);
        const bool stepwise = tet_link_condition_tets(c, steps, lr, lk) &&
                              tet_link_condition_constrained(c, steps, kept_star, on_side < 2);
        const bool one_call = tet_link_condition(c, whole, scratch);
        EXPECT_EQ(stepwise, one_call) << removed << " -> " << kept;
        // The tets' half does not depend on the direction.
        TetCollapse back;
        ASSERT_TRUE(tet_collapse(c, kept, removed, back));
        EXPECT_EQ(tet_link_condition_tets(c, steps, lr, lk), tet_link_condition_tets(c, back, lk, lr));
        ++compared;
        refused += one_call ? 0 : 1;
      }
  EXPECT_GT(compared, 0);
  EXPECT_GT(refused, 0);  // both answers occur
}

// TetLinkCheck gives the set-based answer (tet_link_condition_tets with the
// ends' links) for every directed edge, on a grid and on what collapsing its
// edges one after another makes of it (stars with boundary faces, pinches
// where the condition fails).
TEST(CollapseTopology, TheLinkCheckFromTheStarsGivesTheLinksAnswer) {
  TetComplex c = TetComplex::from_mesh(test::tet_grid(3, 3, 3));
  TetLinkCheck check;
  std::vector<Index> star_a, star_b;
  int compared = 0, refused = 0, collapsed = 0;
  for (int round = 0; round < 4; ++round) {
    for (Index t = 0; t < c.tet_slots(); ++t) {
      if (!c.alive(t)) continue;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          if (i == j || !c.alive(t)) continue;
          const Index a = c.tet(t)[i], b = c.tet(t)[j];
          TetCollapse col;
          ASSERT_TRUE(tet_collapse(c, a, b, col));
          c.node_star(a, star_a);
          c.node_star(b, star_b);
          TetLink la, lb;
          tet_link(c, a, star_a, la);
          tet_link(c, b, star_b, lb);
          const bool links = tet_link_condition_tets(c, col, la, lb);
          EXPECT_EQ(check.holds(c, a, b, star_a, star_b), links) << a << " -> " << b << " in round " << round;
          ++compared;
          refused += links ? 0 : 1;
          // Every third admissible collapse of an interior or face node is
          // applied, so later rounds see what collapses make.
          if (links && tet_link_condition_constrained(c, col, star_b) && (compared % 3 == 0) &&
              c.remove_node(a, col.filling, col.new_triangles, col.old_triangles, col.new_edges))
            ++collapsed;
        }
    }
  }
  EXPECT_GT(collapsed, 10);
  EXPECT_GT(refused, 0);  // both answers occur
}

// The constrained half of the link condition, as it was computed before the
// marks (each surface link built, sorted and intersected), for the test
// below to compare against.
bool constrained_links_sorted(const TetComplex& c, const TetCollapse& col, const std::vector<Index>& kept_star) {
  const auto sorted_unique = [](auto& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  const auto surface_link = [&](Index x, const std::vector<Index>& star, Ref ref, std::vector<Index>& vertices,
                                std::vector<std::uint64_t>& edges) {
    vertices.clear();
    edges.clear();
    for (Index t : star) {
      const int sx = c.slot_of(t, x);
      for (int k = 0; k < 4; ++k) {
        if (k == sx) continue;
        const Index tri = c.face_triangle(t, k);
        if (tri == kNoIndex || c.triangles[tri].ref != ref) continue;
        Index other[2], n = 0;
        for (Index v : c.triangles[tri].nodes)
          if (v != x) other[n++] = v;
        vertices.push_back(other[0]);
        vertices.push_back(other[1]);
        edges.push_back(simplex::edge_key(other[0], other[1]));
      }
    }
    sorted_unique(vertices);
    sorted_unique(edges);
  };
  std::vector<Ref> refs;
  for (Index tri : col.old_triangles) refs.push_back(c.triangles[tri].ref);
  sorted_unique(refs);
  for (Ref ref : refs) {
    std::vector<Index> vr, vk, apexes, common;
    std::vector<std::uint64_t> er, ek, shared;
    surface_link(col.removed, col.star, ref, vr, er);
    surface_link(col.kept, kept_star, ref, vk, ek);
    for (Index tri : col.old_triangles) {
      const simplex::SurfaceTriangle& s = c.triangles[tri];
      if (s.ref != ref || std::find(s.nodes.begin(), s.nodes.end(), col.kept) == s.nodes.end()) continue;
      for (Index v : s.nodes)
        if (v != col.removed && v != col.kept) apexes.push_back(v);
    }
    sorted_unique(apexes);
    std::set_intersection(vr.begin(), vr.end(), vk.begin(), vk.end(), std::back_inserter(common));
    for (Index v : common)
      if (!std::binary_search(apexes.begin(), apexes.end(), v)) return false;
    std::set_intersection(er.begin(), er.end(), ek.begin(), ek.end(), std::back_inserter(shared));
    if (!shared.empty()) return false;
  }
  const auto segment_neighbours = [&](Index x, const std::vector<Index>& star) {
    std::vector<Index> out;
    for (Index t : star)
      for (int k = 0; k < 4; ++k) {
        const Index u = c.tet(t)[k];
        if (u != x && c.edge_constrained(x, u)) out.push_back(u);
      }
    sorted_unique(out);
    return out;
  };
  const std::vector<Index> sr = segment_neighbours(col.removed, col.star);
  if (sr.empty()) return true;
  const std::vector<Index> sk = segment_neighbours(col.kept, kept_star);
  std::vector<Index> common;
  std::set_intersection(sr.begin(), sr.end(), sk.begin(), sk.end(), std::back_inserter(common));
  return common.empty();
}

// tet_link_condition_constrained (kept's surface link marked, removed's
// walked against it) gives the sorted links' answer for every directed edge
// of a box grid with its six faces and twelve edges, and of what collapsing
// its edges one after another makes of it.
TEST(CollapseTopology, TheConstrainedLinkConditionGivesTheSortedLinksAnswer) {
  TetComplex c = TetComplex::from_mesh(test::tet_grid(3, 3, 3));
  std::vector<Index> star_b;
  int compared = 0, refused = 0, on_faces = 0, collapsed = 0;
  for (int round = 0; round < 4; ++round) {
    for (Index t = 0; t < c.tet_slots(); ++t) {
      if (!c.alive(t)) continue;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          if (i == j || !c.alive(t)) continue;
          const Index a = c.tet(t)[i], b = c.tet(t)[j];
          TetCollapse col;
          ASSERT_TRUE(tet_collapse(c, a, b, col));
          c.node_star(b, star_b);
          const bool sorted = constrained_links_sorted(c, col, star_b);
          EXPECT_EQ(tet_link_condition_constrained(c, col, star_b), sorted) << a << " -> " << b << " in round " << round;
          ++compared;
          refused += sorted ? 0 : 1;
          on_faces += col.old_triangles.empty() ? 0 : 1;
          if (sorted && tet_link_condition_tets(c, col, star_b) && (compared % 3 == 0) &&
              c.remove_node(a, col.filling, col.new_triangles, col.old_triangles, col.new_edges))
            ++collapsed;
        }
    }
  }
  EXPECT_GT(collapsed, 10);
  EXPECT_GT(on_faces, 100);
  EXPECT_GT(refused, 0);  // both answers occur
}

TEST(CollapseTopology, TheLinkConditionRefusesAPinchOfATriangleStrip) {
  // A 2 x 1 strip: the middle column's interior diagonal-free edge (1,0)-(1,1)
  // joins the two long sides; contracting it cuts the strip in two.
  const Mesh m = test::triangle_grid(2, 1);
  const TriComplex c = TriComplex::from_mesh(m, true);
  TriCollapse col;
  ASSERT_TRUE(tri_collapse(c, 1, 4, col));  // (1,0) -> (1,1)
  EXPECT_FALSE(tri_link_condition(c, col));
  // Along the bottom side, (1,0) onto (0,0): the border stays one loop.
  ASSERT_TRUE(tri_collapse(c, 1, 0, col));
  EXPECT_TRUE(tri_link_condition(c, col));
  EXPECT_EQ(col.new_segments.size(), 1u);
}

TEST(CollapseTopology, TheLinkConditionHoldsInsideAPlanarGrid) {
  const TriComplex c = TriComplex::from_mesh(test::triangle_grid(4, 4), true);
  TriCollapse col;
  ASSERT_TRUE(tri_collapse(c, 6, 7, col));  // (1,1) -> (2,1)
  EXPECT_TRUE(tri_link_condition(c, col));
  EXPECT_EQ(col.filling.size() + 2, col.star.size());
}

}  // namespace
}  // namespace pam::coarsen
