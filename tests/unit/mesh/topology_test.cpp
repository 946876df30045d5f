#include "mesh/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "core/error.h"
#include "geom/predicates.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam {
namespace {

using test::hex_grid;
using test::quad_grid;
using test::shuffled;
using test::tet_grid;
using test::triangle_grid;

std::vector<Index> sorted_nodes(const Index* v, int n) {
  std::vector<Index> s(v, v + n);
  std::sort(s.begin(), s.end());
  return s;
}

// True when b is a cyclic rotation of a (same orientation).
bool same_cycle(const std::vector<Index>& a, const std::vector<Index>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t r = 0; r < a.size(); ++r) {
    bool ok = true;
    for (std::size_t i = 0; i < a.size() && ok; ++i) ok = a[(i + r) % a.size()] == b[i];
    if (ok) return true;
  }
  return false;
}

TEST(Topology, TetFacesPointOutOfTheReferenceTet) {
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  ASSERT_EQ(local_side_count(ElementType::Tetrahedron), 4);
  for (int k = 0; k < 4; ++k) {
    const auto& f = local_side(ElementType::Tetrahedron, k);
    EXPECT_EQ(f[3], -1);
    const int opposite = 6 - f[0] - f[1] - f[2];
    EXPECT_EQ(orient3d(p[f[0]], p[f[1]], p[f[2]], p[opposite]), Sign::Negative) << "face " << k;
  }
}

TEST(Topology, HexFacesPointOutOfTheUnitCube) {
  const double p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  ASSERT_EQ(local_side_count(ElementType::Hexahedron), 6);
  for (int k = 0; k < 6; ++k) {
    const auto& f = local_side(ElementType::Hexahedron, k);
    for (int n = 0; n < 8; ++n) {
      if (std::find(f.begin(), f.end(), n) != f.end()) continue;
      // Every corner triangle of the face has the rest of the hex behind it.
      for (int c = 0; c < 4; ++c)
        EXPECT_EQ(orient3d(p[f[c]], p[f[(c + 1) % 4]], p[f[(c + 2) % 4]], p[n]), Sign::Negative)
            << "face " << k << " node " << n;
    }
  }
}

TEST(Topology, EverySideEdgeIsAnElementEdge) {
  for (ElementType t : {ElementType::Triangle, ElementType::Quadrilateral, ElementType::Tetrahedron,
                        ElementType::Hexahedron}) {
    std::set<std::pair<int, int>> edges;
    for (int k = 0; k < local_edge_count(t); ++k) {
      const auto& e = local_edge(t, k);
      edges.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
    }
    EXPECT_EQ(static_cast<int>(edges.size()), local_edge_count(t)) << element_type_name(t);
    std::set<std::pair<int, int>> side_edges;
    for (int k = 0; k < local_side_count(t); ++k) {
      const auto& s = local_side(t, k);
      const int n = nodes_per_element(local_side_type(t, k));
      for (int j = 0; j < n; ++j) {
        const int a = s[j], b = s[(j + 1) % n];
        if (n == 2 && j == 1) break;
        side_edges.insert({std::min(a, b), std::max(a, b)});
      }
    }
    EXPECT_EQ(side_edges, edges) << element_type_name(t);
  }
}

TEST(Topology, NodesToElementsListsEveryElementOfEveryNode) {
  const Mesh m = shuffled(tet_grid(3, 2, 2));
  const ElementSet tets = volume_elements(m);
  const Csr n2e = nodes2elements(tets, static_cast<Index>(m.node_count()));
  ASSERT_EQ(n2e.rows(), static_cast<Index>(m.node_count()));
  EXPECT_EQ(n2e.values.size(), 4 * m.block(ElementType::Tetrahedron).size());
  for (Index e = 0; e < tets.size(); ++e)
    for (int k = 0; k < 4; ++k) {
      const auto row = n2e.row(tets.nodes(e)[k]);
      EXPECT_TRUE(std::binary_search(row.begin(), row.end(), e));
    }
  for (Index n = 0; n < n2e.rows(); ++n) EXPECT_TRUE(std::is_sorted(n2e.row(n).begin(), n2e.row(n).end()));
  // The generic inversion of the tet array gives the same CSR.
  const Csr inv = invert_adjacency(m.block(ElementType::Tetrahedron).nodes, 4, n2e.rows());
  EXPECT_EQ(inv.offsets, n2e.offsets);
  EXPECT_EQ(inv.values, n2e.values);
}

TEST(Topology, InvertAdjacencySkipsNoIndexAndRepeats) {
  const std::vector<Index> a2b = {0, 2, kNoIndex, 2, 2, 0};
  const Csr b2a = invert_adjacency(a2b, 3, 4);
  EXPECT_EQ(b2a.offsets, (std::vector<Index>{0, 2, 2, 4, 4}));
  EXPECT_EQ(b2a.values, (std::vector<Index>{0, 1, 0, 1}));
}

TEST(Topology, EveryInteriorFaceHasTwoTetsAndBoundaryFacesMatchTheBoundaryTriangles) {
  for (const Mesh& m : {tet_grid(3, 4, 2), shuffled(tet_grid(3, 4, 2))}) {
    const ElementSet tets = volume_elements(m);
    const Faces faces = unique_faces(tets, static_cast<Index>(m.node_count()));
    EXPECT_EQ(faces.stride, 3);
    std::size_t boundary = 0;
    for (Index f = 0; f < faces.size(); ++f) {
      const Index uses = faces.faces2elems.row_size(f);
      ASSERT_TRUE(uses == 1 || uses == 2);
      if (uses == 1) ++boundary;
      // The element slots agree with the face both ways.
      for (Index i = faces.faces2elems.offsets[f]; i < faces.faces2elems.offsets[f + 1]; ++i) {
        const Index e = faces.faces2elems.values[i];
        EXPECT_EQ(faces.elems2faces.values[4 * e + faces.faces2elem_sides[i]], f);
      }
    }
    const ElementBlock& tris = m.block(ElementType::Triangle);
    EXPECT_EQ(boundary, tris.size());
    // Same sets and the same (outward) orientation.
    std::set<std::vector<Index>> boundary_keys;
    for (Index f : faces.boundary_faces()) {
      const std::vector<Index> v(faces.nodes(f), faces.nodes(f) + 3);
      bool matched = false;
      for (std::size_t t = 0; t < tris.size() && !matched; ++t)
        matched = same_cycle(std::vector<Index>(tris.element(t), tris.element(t) + 3), v);
      EXPECT_TRUE(matched) << "boundary face " << f;
      boundary_keys.insert(sorted_nodes(faces.nodes(f), 3));
    }
    EXPECT_EQ(boundary_keys.size(), tris.size());
    // Sorted-key numbering.
    for (Index f = 1; f < faces.size(); ++f)
      EXPECT_LT(sorted_nodes(faces.nodes(f - 1), 3), sorted_nodes(faces.nodes(f), 3));
  }
}

TEST(Topology, OppositeCrossesTheSharedFace) {
  const Mesh m = tet_grid(2, 2, 2);
  const ElementSet tets = volume_elements(m);
  const Faces faces = unique_faces(tets, static_cast<Index>(m.node_count()));
  for (Index e = 0; e < tets.size(); ++e)
    for (int k = 0; k < 4; ++k) {
      const Index f = faces.elems2faces.values[4 * e + k];
      const Index o = faces.opposite(f, e);
      if (faces.is_boundary(f)) {
        EXPECT_EQ(o, kNoIndex);
        continue;
      }
      ASSERT_NE(o, kNoIndex);
      EXPECT_NE(o, e);
      EXPECT_EQ(faces.opposite(f, o), e);
      // Both neighbours hold the face's three nodes.
      for (int j = 0; j < 3; ++j) {
        const Index* on = tets.nodes(o);
        EXPECT_NE(std::find(on, on + 4, faces.nodes(f)[j]), on + 4);
      }
    }
}

TEST(Topology, EulerCharacteristicOfATetMeshedBallAndItsBoundary) {
  const Mesh m = shuffled(tet_grid(4, 3, 5));
  const Index n = static_cast<Index>(m.node_count());
  const ElementSet tets = volume_elements(m);
  const Edges edges = unique_edges(tets, n);
  const Faces faces = unique_faces(tets, n);
  // The box is a ball: V - E + F - T = 1.
  EXPECT_EQ(n - edges.size() + faces.size() - tets.size(), 1);

  // Its boundary is a sphere: V - E + F = 2.
  std::vector<Index> boundary_tris;
  for (Index f : faces.boundary_faces()) boundary_tris.insert(boundary_tris.end(), faces.nodes(f), faces.nodes(f) + 3);
  ElementSet surface;
  surface.add(ElementType::Triangle, boundary_tris);
  const Edges surface_edges = unique_edges(surface, n);
  std::set<Index> surface_nodes(boundary_tris.begin(), boundary_tris.end());
  EXPECT_EQ(static_cast<Index>(surface_nodes.size()) - surface_edges.size() + surface.size(), 2);
  // A closed surface: every edge in exactly two triangles (and the sides
  // agree: each edge's triangles are its faces as unique_faces sees them).
  const Faces sides = unique_faces(surface, n);
  EXPECT_EQ(sides.size(), surface_edges.size());
  for (Index e = 0; e < surface_edges.size(); ++e) EXPECT_EQ(surface_edges.edges2elems.row_size(e), 2);
  // Every surface edge is a tet edge, every tet edge is in some tet face.
  for (Index e = 0; e < surface_edges.size(); ++e)
    EXPECT_NE(edges.find(surface_edges.ev2v[2 * e + 1], surface_edges.ev2v[2 * e]), kNoIndex);
  std::vector<bool> edge_in_face(static_cast<std::size_t>(edges.size()), false);
  for (Index f = 0; f < faces.size(); ++f)
    for (int j = 0; j < 3; ++j) {
      const Index a = faces.nodes(f)[j], b = faces.nodes(f)[(j + 1) % 3];
      const Index e = edges.find(a, b);
      ASSERT_NE(e, kNoIndex);
      edge_in_face[e] = true;
    }
  EXPECT_EQ(std::count(edge_in_face.begin(), edge_in_face.end(), false), 0);
}

TEST(Topology, UniqueEdgeNodesAreTheEdgesPairsInTheirOrder) {
  // Tets and hexes with their boundary quads, shuffled: the light pass
  // gives unique_edges' ev2v exactly.
  for (const Mesh& m : {shuffled(tet_grid(3, 2, 2)), shuffled(hex_grid(2, 3, 2))}) {
    for (const ElementSet& set : {volume_elements(m), surface_elements(m), top_elements(m)}) {
      const std::vector<Index> pairs = unique_edge_nodes(set, static_cast<Index>(m.node_count()));
      EXPECT_FALSE(pairs.empty());
      EXPECT_EQ(pairs, unique_edges(set, static_cast<Index>(m.node_count())).ev2v);
    }
  }
}

TEST(Topology, EdgesAreSortedUniqueAndConsistentWithTheirElements) {
  const Mesh m = shuffled(tet_grid(3, 3, 3));
  const ElementSet tets = volume_elements(m);
  const Edges edges = unique_edges(tets, static_cast<Index>(m.node_count()));
  for (Index e = 0; e < edges.size(); ++e) {
    EXPECT_LT(edges.ev2v[2 * e], edges.ev2v[2 * e + 1]);
    if (e > 0) {
      EXPECT_LT(std::make_pair(edges.ev2v[2 * e - 2], edges.ev2v[2 * e - 1]),
                std::make_pair(edges.ev2v[2 * e], edges.ev2v[2 * e + 1]));
    }
    EXPECT_EQ(edges.find(edges.ev2v[2 * e + 1], edges.ev2v[2 * e]), e);
    for (Index t : edges.edges2elems.row(e)) {
      const Index* v = tets.nodes(t);
      EXPECT_NE(std::find(v, v + 4, edges.ev2v[2 * e]), v + 4);
      EXPECT_NE(std::find(v, v + 4, edges.ev2v[2 * e + 1]), v + 4);
    }
  }
  for (Index t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 6; ++k) {
      const Index e = edges.elems2edges.values[6 * t + k];
      const auto& le = local_edge(ElementType::Tetrahedron, k);
      EXPECT_EQ(edges.find(tets.nodes(t)[le[0]], tets.nodes(t)[le[1]]), e);
    }
  EXPECT_EQ(edges.find(0, 0), kNoIndex);
  const Csr n2n = nodes2nodes(edges, static_cast<Index>(m.node_count()));
  EXPECT_EQ(n2n.values.size(), 2 * static_cast<std::size_t>(edges.size()));
  for (Index a = 0; a < n2n.rows(); ++a) {
    const auto row = n2n.row(a);
    EXPECT_TRUE(std::is_sorted(row.begin(), row.end()));
    for (Index b : row) {
      const auto back = n2n.row(b);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), a));
    }
  }
}

TEST(Topology, HexGridCounts) {
  const int n = 3;
  const Mesh m = hex_grid(n, n, n);
  const Index nodes = static_cast<Index>(m.node_count());
  const ElementSet hexes = volume_elements(m);
  const Faces faces = unique_faces(hexes, nodes);
  const Edges edges = unique_edges(hexes, nodes);
  EXPECT_EQ(faces.stride, 4);
  EXPECT_EQ(faces.size(), 3 * n * n * (n + 1));
  EXPECT_EQ(edges.size(), 3 * n * (n + 1) * (n + 1));
  EXPECT_EQ(faces.boundary_faces().size(), m.block(ElementType::Quadrilateral).size());
  for (Index f = 0; f < faces.size(); ++f) EXPECT_EQ(faces.node_count(f), 4);
  // Quad boundary faces keep the outward orientation of the boundary quads.
  const ElementBlock& quads = m.block(ElementType::Quadrilateral);
  for (Index f : faces.boundary_faces()) {
    const std::vector<Index> v(faces.nodes(f), faces.nodes(f) + 4);
    bool matched = false;
    for (std::size_t q = 0; q < quads.size() && !matched; ++q)
      matched = same_cycle(std::vector<Index>(quads.element(q), quads.element(q) + 4), v);
    EXPECT_TRUE(matched);
  }
}

TEST(Topology, MixedTetsAndHexesPadTriangleFaces) {
  Mesh m = hex_grid(1, 1, 1, {.boundary = false, .edges = false, .corners = false});
  const Index apex = m.add_node(0.5, 0.5, 2.0);
  // A tet on top of the hex, sharing none of its faces (only nodes 4 and 5).
  const Index t[4] = {4, 5, 7, apex};
  m.block(ElementType::Tetrahedron).add(t, 2);
  const ElementSet vol = volume_elements(m);
  ASSERT_EQ(vol.size(), 2);
  EXPECT_EQ(vol.type(0), ElementType::Tetrahedron);
  EXPECT_EQ(vol.type(1), ElementType::Hexahedron);
  EXPECT_EQ(vol.ref(0), 2);
  const Faces faces = unique_faces(vol, static_cast<Index>(m.node_count()));
  EXPECT_EQ(faces.stride, 4);
  EXPECT_EQ(faces.size(), 10);
  int triangles = 0;
  for (Index f = 0; f < faces.size(); ++f) triangles += faces.node_count(f) == 3;
  EXPECT_EQ(triangles, 4);
  EXPECT_EQ(faces.elems2faces.row(1).size(), 6u);
}

TEST(Topology, ThreeTetsOnOneFaceAreNonManifold) {
  Mesh m;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(0, 1, 0);
  m.add_node(0, 0, 1);
  m.add_node(0, 0, -1);
  m.add_node(0.1, 0.1, 2);
  const Index a[4] = {0, 1, 2, 3}, b[4] = {0, 2, 1, 4}, c[4] = {0, 1, 2, 5};
  for (const Index* t : {a, b, c}) m.block(ElementType::Tetrahedron).add(t, 1);
  const Faces faces = unique_faces(volume_elements(m), 6);
  int overused = 0;
  for (Index f = 0; f < faces.size(); ++f)
    if (faces.faces2elems.row_size(f) == 3) {
      ++overused;
      EXPECT_EQ(faces.opposite(f, 0), kNoIndex);
    }
  EXPECT_EQ(overused, 1);
}

TEST(Topology, PlanarTriangleAndQuadSidesAreEdges) {
  for (const Mesh& m : {triangle_grid(4, 3), quad_grid(4, 3)}) {
    const Index n = static_cast<Index>(m.node_count());
    const ElementSet cells = top_elements(m);
    const Faces sides = unique_faces(cells, n);
    EXPECT_EQ(sides.stride, 2);
    EXPECT_EQ(sides.boundary_faces().size(), 2u * (4 + 3));
    // A disk: V - E + F = 1.
    EXPECT_EQ(n - sides.size() + cells.size(), 1);
    // Boundary sides run counter-clockwise like the rectangle's edge elements.
    const ElementBlock& edges = m.block(ElementType::Edge);
    for (Index f : sides.boundary_faces()) {
      bool matched = false;
      for (std::size_t e = 0; e < edges.size() && !matched; ++e)
        matched = edges.element(e)[0] == sides.nodes(f)[0] && edges.element(e)[1] == sides.nodes(f)[1];
      EXPECT_TRUE(matched);
    }
  }
}

TEST(Topology, ResultsDoNotDependOnElementOrderBeyondIds) {
  const Mesh a = tet_grid(3, 2, 3);
  const Mesh b = shuffled(a, 11);
  const Index n = static_cast<Index>(a.node_count());
  const Faces fa = unique_faces(volume_elements(a), n), fb = unique_faces(volume_elements(b), n);
  const Edges ea = unique_edges(volume_elements(a), n), eb = unique_edges(volume_elements(b), n);
  EXPECT_EQ(fa.size(), fb.size());
  EXPECT_EQ(ea.size(), eb.size());
  EXPECT_EQ(fa.boundary_faces().size(), fb.boundary_faces().size());
  // Running twice gives identical arrays.
  const Faces fb2 = unique_faces(volume_elements(b), n);
  EXPECT_EQ(fb.face2verts, fb2.face2verts);
  EXPECT_EQ(fb.faces2elems.values, fb2.faces2elems.values);
}

TEST(Topology, NodeOutOfRangeIsBadInput) {
  Mesh m = tet_grid(1, 1, 1, {.boundary = false, .edges = false, .corners = false});
  m.block(ElementType::Tetrahedron).nodes[5] = 99;
  try {
    unique_faces(volume_elements(m), static_cast<Index>(m.node_count()));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("tetrahedron 1 has node index 99"), std::string::npos) << e.what();
  }
  EXPECT_THROW(nodes2elements(volume_elements(m), static_cast<Index>(m.node_count())), Error);
  EXPECT_THROW(unique_edges(volume_elements(m), static_cast<Index>(m.node_count())), Error);
}

TEST(Topology, FacesOfMixedDimensionsAreRefused) {
  const Mesh m = tet_grid(1, 1, 1);
  const ElementSet all(m, {ElementType::Triangle, ElementType::Tetrahedron});
  EXPECT_EQ(all.dimension(), 3);
  EXPECT_THROW(unique_faces(all, static_cast<Index>(m.node_count())), Error);
}

}  // namespace
}  // namespace pam
