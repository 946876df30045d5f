#include "mesh/classification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/error.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam {
namespace {

using test::GridModel;
using test::hex_grid;
using test::shuffled;
using test::tet_grid;
using test::triangle_grid;

// What the box model of generated_meshes_test_support.h says about a node
// at integer lattice position p of an n[0] x n[1] x n[2] box.
struct Expected {
  int dim;
  Ref id;
};
Expected box_entity(const double* x, const int n[3]) {
  int on[3], side[3], count = 0;
  for (int a = 0; a < 3; ++a) {
    side[a] = x[a] == n[a] ? 1 : 0;
    on[a] = x[a] == 0 || x[a] == n[a];
    count += on[a];
  }
  if (count == 3) return {0, 1 + side[0] + 2 * side[1] + 4 * side[2]};
  if (count == 2) {
    const int axis = !on[0] ? 0 : (!on[1] ? 1 : 2);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    return {1, 1 + 4 * axis + 2 * side[v] + side[u]};
  }
  if (count == 1) {
    const int axis = on[0] ? 0 : (on[1] ? 1 : 2);
    return {2, 2 * axis + side[axis] + 1};
  }
  return {3, 1};
}

void expect_box_dims(const Mesh& m, const Classification& c, const int n[3], bool ids_too) {
  ASSERT_EQ(c.node_dims.size(), m.node_count());
  for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v) {
    const Expected e = box_entity(m.point(v), n);
    EXPECT_EQ(c.node_dims[v], e.dim) << "node " << v;
    if (ids_too) {
      EXPECT_EQ(c.node_ids[v], e.id) << "node " << v << " dim " << e.dim;
    }
  }
}

TEST(Classification, FullBoxModelNeedsNothingDerived) {
  const int n[3] = {2, 3, 2};
  for (const Mesh& m : {tet_grid(2, 3, 2), hex_grid(2, 3, 2), shuffled(tet_grid(2, 3, 2))}) {
    const Classification c = node_classification(m);
    EXPECT_FALSE(c.edges_derived);
    EXPECT_TRUE(c.derived_corners.empty());
    EXPECT_TRUE(c.loop_corners.empty());
    EXPECT_TRUE(c.conflicts.empty());
    expect_box_dims(m, c, n, /*ids_too=*/true);
  }
}

TEST(Classification, CornersAreDerivedWhereEdgesMeet) {
  const int n[3] = {3, 2, 2};
  const Mesh m = tet_grid(3, 2, 2, {.corners = false});
  const Classification c = node_classification(m);
  ASSERT_EQ(c.derived_corners.size(), 8u);
  EXPECT_TRUE(std::is_sorted(c.derived_corners.begin(), c.derived_corners.end()));
  EXPECT_EQ(c.derived_corner_ids, (std::vector<Ref>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_TRUE(c.loop_corners.empty());
  EXPECT_TRUE(c.conflicts.empty());
  expect_box_dims(m, c, n, /*ids_too=*/false);
  // Lattice order is x fastest, so the derived ids follow the model's corner refs.
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(c.node_ids[c.derived_corners[i]], static_cast<Ref>(i + 1));
}

TEST(Classification, EdgesAreDerivedWhereFacesOfDifferentRefsMeet) {
  const int n[3] = {2, 3, 4};
  for (const Mesh& m : {tet_grid(2, 3, 4, {.edges = false, .corners = false}),
                        hex_grid(2, 3, 4, {.edges = false, .corners = false})}) {
    const Classification c = node_classification(m);
    EXPECT_TRUE(c.edges_derived);
    EXPECT_EQ(c.derived_edges.size(), 4u * (2 + 3 + 4));
    std::set<Ref> ids(c.derived_edges.refs.begin(), c.derived_edges.refs.end());
    EXPECT_EQ(ids, (std::set<Ref>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
    EXPECT_EQ(c.derived_corners.size(), 8u);
    EXPECT_TRUE(c.loop_corners.empty());
    EXPECT_TRUE(c.conflicts.empty());
    expect_box_dims(m, c, n, /*ids_too=*/false);
    // Every derived edge lies on a box edge, and one id stays on one box edge.
    for (std::size_t e = 0; e < c.derived_edges.size(); ++e) {
      const Expected a = box_entity(m.point(c.derived_edges.element(e)[0]), n);
      const Expected b = box_entity(m.point(c.derived_edges.element(e)[1]), n);
      EXPECT_LE(std::max(a.dim, b.dim), 1);
      const Expected line = a.dim == 1 ? a : b;
      for (std::size_t f = 0; f < c.derived_edges.size(); ++f) {
        if (c.derived_edges.refs[f] != c.derived_edges.refs[e]) continue;
        const Expected fa = box_entity(m.point(c.derived_edges.element(f)[0]), n);
        const Expected fb = box_entity(m.point(c.derived_edges.element(f)[1]), n);
        EXPECT_EQ((fa.dim == 1 ? fa : fb).id, line.id);
      }
    }
  }
}

TEST(Classification, AClosedBoundaryCurveGetsItsLowestNodeAsCorner) {
  const Mesh m = triangle_grid(4, 3, {.boundary = false, .corners = false});
  const Classification c = node_classification(m);
  EXPECT_TRUE(c.edges_derived);
  EXPECT_EQ(c.derived_edges.size(), 2u * (4 + 3));
  EXPECT_EQ(c.loop_corners, (std::vector<Index>{0}));
  EXPECT_EQ(c.derived_corners, (std::vector<Index>{0}));
  EXPECT_EQ(c.node_dims[0], 0);
  std::set<Ref> ids(c.derived_edges.refs.begin(), c.derived_edges.refs.end());
  EXPECT_EQ(ids, (std::set<Ref>{1}));
  int on_edge = 0, on_face = 0;
  for (Index v = 1; v < static_cast<Index>(m.node_count()); ++v) {
    on_edge += c.node_dims[v] == 1;
    on_face += c.node_dims[v] == 2;
  }
  EXPECT_EQ(on_edge, 2 * (4 + 3) - 1);
  EXPECT_EQ(on_face, 3 * 2);
}

TEST(Classification, FileLoopWithoutCornerIsReported) {
  // A ring of six edge elements with ref 5 and no corner, starting at node 3.
  Mesh m;
  for (int i = 0; i < 9; ++i) m.add_node(i, 0, 0);
  for (int i = 0; i < 6; ++i) {
    const Index e[2] = {static_cast<Index>(3 + i), static_cast<Index>(3 + (i + 1) % 6)};
    m.block(ElementType::Edge).add(e, 5);
  }
  const Classification c = node_classification(m);
  EXPECT_FALSE(c.edges_derived);
  EXPECT_EQ(c.loop_corners, (std::vector<Index>{3}));
  EXPECT_EQ(c.derived_corners, (std::vector<Index>{3}));
  EXPECT_EQ(c.derived_corner_ids, (std::vector<Ref>{1}));
  EXPECT_EQ(c.node_dims[3], 0);
  for (Index v = 4; v < 9; ++v) {
    EXPECT_EQ(c.node_dims[v], 1);
    EXPECT_EQ(c.node_ids[v], 5);
  }
  for (Index v = 0; v < 3; ++v) EXPECT_EQ(c.node_dims[v], -1);
}

TEST(Classification, TwoFacesSplitByAnInterfaceCurve) {
  // Left half ref 1, right half ref 2; no edges, no corners.
  Mesh m = triangle_grid(4, 2, {.boundary = false, .corners = false});
  ElementBlock& tris = m.block(ElementType::Triangle);
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (m.point(tris.element(t)[0])[0] >= 2) tris.refs[t] = 2;
  const Classification c = node_classification(m);
  EXPECT_TRUE(c.conflicts.empty());
  // The interface x = 2 ends on the boundary at (2, 0) and (2, 2): the only vertices.
  ASSERT_EQ(c.derived_corners.size(), 2u);
  for (Index v : c.derived_corners) EXPECT_EQ(m.point(v)[0], 2.0);
  std::set<Ref> ids(c.derived_edges.refs.begin(), c.derived_edges.refs.end());
  EXPECT_EQ(ids.size(), 3u);  // left boundary, right boundary, interface
  EXPECT_EQ(c.derived_edges.size(), 2u * (4 + 2) + 2);
  // Interface nodes are on one edge, interior nodes on their own face.
  const Index mid = 2 + 5 * 1;  // (2, 1)
  EXPECT_EQ(c.node_dims[mid], 1);
  EXPECT_EQ(c.node_dims[1 + 5 * 1], 2);
  EXPECT_EQ(c.node_ids[1 + 5 * 1], 1);
  EXPECT_EQ(c.node_ids[3 + 5 * 1], 2);
}

TEST(Classification, FacesMeetingWithoutAnEdgeAreConflicts) {
  // As above, but the file gives the outer boundary edges only: the interface
  // node (2, 1) lies on faces 1 and 2 with no edge between them.
  Mesh m = triangle_grid(4, 2);
  ElementBlock& tris = m.block(ElementType::Triangle);
  for (std::size_t t = 0; t < tris.size(); ++t)
    if (m.point(tris.element(t)[0])[0] >= 2) tris.refs[t] = 2;
  const Classification c = node_classification(m);
  ASSERT_EQ(c.conflicts.size(), 1u);
  EXPECT_EQ(c.conflicts[0], (NodeConflict{2 + 5 * 1, 2, 1, 2}));
  EXPECT_EQ(c.node_ids[2 + 5 * 1], 1);

  // Two volumes with no interface faces: every node on both is a conflict.
  Mesh v = tet_grid(2, 1, 1, {.boundary = false, .edges = false, .corners = false});
  ElementBlock& tets = v.block(ElementType::Tetrahedron);
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (v.point(tets.element(t)[0])[0] >= 1) tets.refs[t] = 2;
  const Classification w = node_classification(v);
  ASSERT_EQ(w.conflicts.size(), 4u);  // the four nodes of the plane x = 1
  for (const NodeConflict& k : w.conflicts) {
    EXPECT_EQ(v.point(k.node)[0], 1.0);
    EXPECT_EQ(k.dim, 3);
    EXPECT_EQ(k.first, 1);
    EXPECT_EQ(k.second, 2);
  }
}

TEST(Classification, RidgesOfOneFaceOnlyWhenAsked) {
  // The box surface as one face (ref 1) with nothing else.
  Mesh m = tet_grid(2, 2, 2, {.edges = false, .corners = false});
  m.block(ElementType::Tetrahedron).clear();
  std::fill(m.block(ElementType::Triangle).refs.begin(), m.block(ElementType::Triangle).refs.end(), 1);
  const Classification plain = node_classification(m);
  EXPECT_TRUE(plain.derived_edges.empty());
  EXPECT_TRUE(plain.derived_corners.empty());
  for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v)
    if (plain.node_dims[v] != -1) {
      EXPECT_EQ(plain.node_dims[v], 2);
    }

  const Classification sharp = node_classification(m, {.ridge_angle_degrees = 45});
  EXPECT_EQ(sharp.derived_edges.size(), 12u * 2);
  EXPECT_EQ(sharp.derived_corners.size(), 8u);
  std::set<Ref> ids(sharp.derived_edges.refs.begin(), sharp.derived_edges.refs.end());
  EXPECT_EQ(ids.size(), 12u);
  // Past 90 degrees nothing of the box is a ridge.
  EXPECT_TRUE(node_classification(m, {.ridge_angle_degrees = 91}).derived_edges.empty());
}

TEST(Classification, RidgesIgnoreHowNeighboursAreOriented) {
  // The same one-face box surface with every other triangle reversed: flat
  // neighbours stay flat, the box edges stay ridges.
  Mesh m = tet_grid(2, 2, 2, {.edges = false, .corners = false});
  m.block(ElementType::Tetrahedron).clear();
  ElementBlock& tris = m.block(ElementType::Triangle);
  std::fill(tris.refs.begin(), tris.refs.end(), 1);
  for (std::size_t t = 0; t < tris.size(); t += 2) std::swap(tris.element(t)[1], tris.element(t)[2]);
  const Classification c = node_classification(m, {.ridge_angle_degrees = 45});
  EXPECT_EQ(c.derived_edges.size(), 12u * 2);
  EXPECT_EQ(c.derived_corners.size(), 8u);
}

TEST(Classification, DerivedResultsFollowTheNodesWhenRenumbered) {
  const Mesh a = tet_grid(2, 2, 3, {.edges = false, .corners = false});
  const Mesh b = shuffled(a, 5);
  const Classification ca = node_classification(a), cb = node_classification(b);
  const int n[3] = {2, 2, 3};
  expect_box_dims(b, cb, n, /*ids_too=*/false);
  EXPECT_EQ(ca.derived_edges.size(), cb.derived_edges.size());
  EXPECT_EQ(ca.derived_corners.size(), cb.derived_corners.size());
  // Deterministic: twice the same.
  const Classification cb2 = node_classification(b);
  EXPECT_EQ(cb.node_ids, cb2.node_ids);
  EXPECT_EQ(cb.derived_edges.nodes, cb2.derived_edges.nodes);
  EXPECT_EQ(cb.derived_edges.refs, cb2.derived_edges.refs);
}

TEST(Classification, CornerOutOfRangeIsBadInput) {
  Mesh m = tet_grid(1, 1, 1);
  m.corners.push_back(100);
  try {
    node_classification(m);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("corner node index 100"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pam
