#include "coarsen/collapse_rules.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mesh/generated_meshes_test_support.h"
#include "simplex/tet_complex.h"
#include "simplex/tri_complex.h"

namespace pam::coarsen {
namespace {

using simplex::TetComplex;
using simplex::TriComplex;

// One test per rule of collapse_rules.h: each case breaks that rule alone
// (and passes every rule checked before it), so the reason says which rule
// refused it; without the rule the reason would change or the collapse pass.

TEST(CollapseRules, AVertexNeverMoves) {
  // Along its own model edge, onto an edge node: only rule (a) refuses.
  EXPECT_EQ(check_collapse_class({0, 3}, {1, 5}, {1, 5}), Rejection::Vertex);
  EXPECT_EQ(check_collapse_class({0, 3}, {0, 4}, {1, 5}), Rejection::Vertex);
}

TEST(CollapseRules, EndsOnDifferentEntitiesOfOneDimensionAreNotCollapsed) {
  // Two edge nodes of different model edges joined across a face, two face
  // nodes of different faces joined through the volume.
  EXPECT_EQ(check_collapse_class({1, 1}, {1, 2}, {2, 3}), Rejection::DifferentEntities);
  EXPECT_EQ(check_collapse_class({2, 1}, {2, 2}, {3, 1}), Rejection::DifferentEntities);
  // The same dimension and entity is fine.
  EXPECT_EQ(check_collapse_class({1, 1}, {1, 1}, {1, 1}), Rejection::None);
}

TEST(CollapseRules, AnEdgeNodeMovesOnlyAlongItsEdge) {
  // Off its edge onto a face node, or along a segment of another edge.
  EXPECT_EQ(check_collapse_class({1, 5}, {2, 3}, {2, 3}), Rejection::OffEdge);
  EXPECT_EQ(check_collapse_class({1, 5}, {0, 2}, {1, 6}), Rejection::OffEdge);
  // Along its edge, onto the edge's end vertex.
  EXPECT_EQ(check_collapse_class({1, 5}, {0, 2}, {1, 5}), Rejection::None);
}

TEST(CollapseRules, AFaceNodeMovesOnlyWithinItsFace) {
  // Into the volume, or across a side of another face's triangles.
  EXPECT_EQ(check_collapse_class({2, 3}, {3, 1}, {3, 1}), Rejection::OffFace);
  EXPECT_EQ(check_collapse_class({2, 3}, {1, 7}, {2, 4}), Rejection::OffFace);
  // Within its face onto a node of the face's boundary edge or vertex.
  EXPECT_EQ(check_collapse_class({2, 3}, {1, 7}, {2, 3}), Rejection::None);
  EXPECT_EQ(check_collapse_class({2, 3}, {0, 1}, {2, 3}), Rejection::None);
}

TEST(CollapseRules, AnInteriorNodeMergesIntoAnyNeighbour) {
  for (const EntityKey kept : {EntityKey{0, 1}, EntityKey{1, 2}, EntityKey{2, 3}, EntityKey{3, 1}})
    EXPECT_EQ(check_collapse_class({3, 1}, kept, {3, 1}), Rejection::None) << kept.dim;
}

TEST(CollapseRules, ANodeOnNoNameableEntityStays) {
  EXPECT_EQ(check_collapse_class({-1, 0}, {3, 1}, {3, 1}), Rejection::Unclassified);
}

TEST(CollapseRules, NoElementWithAllItsNodesOnOneBoundaryEntity) {
  // Touches: node 0..3 on face 4; node 3 also on face 5; node 4 inside.
  NodeClasses k;
  k.entity.assign(5, EntityKey{2, 4});
  k.touch_offsets = {0, 1, 2, 3, 5, 5};
  k.touches = {4, 4, 4, 4, 5};
  const Index on_one_face[4] = {0, 1, 2, 3};
  const Index one_inside[4] = {0, 1, 2, 4};
  EXPECT_TRUE(exposes_boundary_entity(k, on_one_face));
  EXPECT_FALSE(exposes_boundary_entity(k, one_inside));
  // Nodes on two faces each, no face common to all: not exposed.
  k.touch_offsets = {0, 1, 2, 3, 4, 4};
  k.touches = {4, 4, 5, 5};
  EXPECT_FALSE(exposes_boundary_entity(k, on_one_face));
}

// The rules on a real complex: what node_classes and edge_entity give.
TEST(CollapseRules, OnABoxGridEveryNodeAndEdgeIsClassifiedAsTheRulesNeedThem) {
  const int n = 2;
  const Mesh m = test::tet_grid(n, n, n);
  const TetComplex c = TetComplex::from_mesh(m);
  const NodeClasses k = node_classes(c, m);
  auto node_at = [&](double x, double y, double z) {
    for (Index v = 0; v < c.node_count(); ++v)
      if (c.point(v)[0] == x && c.point(v)[1] == y && c.point(v)[2] == z) return v;
    return kNoIndex;
  };
  // Corners are the mesh's corners with their refs; the box edges' nodes,
  // faces' nodes and the centre as the grid says.
  const Index corner = node_at(0, 0, 0), on_edge = node_at(1, 0, 0), on_face = node_at(1, 1, 0),
              centre = node_at(1, 1, 1);
  EXPECT_EQ(k.entity[corner].dim, 0);
  EXPECT_EQ(k.entity[corner].id, m.node_refs[corner]);
  EXPECT_EQ(k.entity[on_edge].dim, 1);
  EXPECT_EQ(k.entity[on_face].dim, 2);
  EXPECT_EQ(k.entity[centre], (EntityKey{3, 1}));
  // A corner touches three faces, an edge node two, a face node one, the centre none.
  EXPECT_EQ(k.touched_by(corner).size(), 3u);
  EXPECT_EQ(k.touched_by(on_edge).size(), 2u);
  EXPECT_EQ(k.touched_by(on_face).size(), 1u);
  EXPECT_EQ(k.touched_by(centre).size(), 0u);
  // Edges: a segment of the box edge, a side of the face's triangles, one inside.
  std::vector<Index> star, at_edge;
  auto tets_at = [&](Index a, Index b) {
    c.node_star(a, star);
    at_edge.clear();
    for (Index t : star)
      if (c.slot_of(t, b) >= 0) at_edge.push_back(t);
    return at_edge;
  };
  EXPECT_EQ(edge_entity(c, corner, on_edge, tets_at(corner, on_edge)).dim, 1);
  EXPECT_EQ(edge_entity(c, on_edge, on_face, tets_at(on_edge, on_face)), k.entity[on_face]);
  EXPECT_EQ(edge_entity(c, on_face, centre, tets_at(on_face, centre)), (EntityKey{3, 1}));
  // Hence: the corner stays; the edge node goes along its edge to the
  // corner but not onto the face node; the face node not into the volume;
  // the centre onto the face node.
  EXPECT_EQ(check_collapse_class(k.entity[corner], k.entity[on_edge], edge_entity(c, corner, on_edge, tets_at(corner, on_edge))),
            Rejection::Vertex);
  EXPECT_EQ(check_collapse_class(k.entity[on_edge], k.entity[corner], edge_entity(c, on_edge, corner, tets_at(on_edge, corner))),
            Rejection::None);
  EXPECT_EQ(check_collapse_class(k.entity[on_edge], k.entity[on_face], edge_entity(c, on_edge, on_face, tets_at(on_edge, on_face))),
            Rejection::OffEdge);
  EXPECT_EQ(check_collapse_class(k.entity[on_face], k.entity[centre], edge_entity(c, on_face, centre, tets_at(on_face, centre))),
            Rejection::OffFace);
  EXPECT_EQ(check_collapse_class(k.entity[centre], k.entity[on_face], edge_entity(c, centre, on_face, tets_at(centre, on_face))),
            Rejection::None);
}

TEST(CollapseRules, TwoEdgeNodesOfDifferentBoxEdgesAcrossAFaceAreDifferentEntities) {
  const Mesh m = test::tet_grid(2, 2, 2);
  const TetComplex c = TetComplex::from_mesh(m);
  const NodeClasses k = node_classes(c, m);
  int found = 0;
  std::vector<Index> star, at_edge;
  for (Index a = 0; a < c.node_count(); ++a) {
    if (k.entity[a].dim != 1) continue;
    c.node_star(a, star);
    for (Index t : star)
      for (int s = 0; s < 4; ++s) {
        const Index b = c.tet(t)[s];
        if (b == a || k.entity[b].dim != 1 || k.entity[b].id == k.entity[a].id) continue;
        at_edge.clear();
        for (Index u : star)
          if (c.slot_of(u, b) >= 0) at_edge.push_back(u);
        EXPECT_EQ(check_collapse_class(k.entity[a], k.entity[b], edge_entity(c, a, b, at_edge)),
                  Rejection::DifferentEntities);
        ++found;
      }
  }
  EXPECT_GT(found, 0);
}

TEST(CollapseRules, APlanarGridClassifiesItsSidesAndFace) {
  const Mesh m = test::triangle_grid(3, 3);
  const TriComplex c = TriComplex::from_mesh(m, true);
  const NodeClasses k = node_classes(c, m);
  int corners = 0;
  for (Index v = 0; v < c.node_count(); ++v) {
    const double x = c.point(v)[0], y = c.point(v)[1];
    const int sides = (x == 0 || x == 3) + (y == 0 || y == 3);
    EXPECT_EQ(k.entity[v].dim, 2 - sides) << v;
    EXPECT_EQ(k.touched_by(v).size(), static_cast<std::size_t>(sides)) << v;
    corners += sides == 2;
  }
  EXPECT_EQ(corners, 4);
  // A side of the boundary is a segment; one inside lies on face 1.
  EXPECT_EQ(edge_entity(c, 0, 1).dim, 1);
  EXPECT_EQ(edge_entity(c, 5, 6), (EntityKey{2, 1}));
}

}  // namespace
}  // namespace pam::coarsen
