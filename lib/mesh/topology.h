#pragma once
// Derived topology of a mesh: node-to-element adjacency, unique edges and
// faces with their incident elements, boundary faces, and the local edge and
// face tables of each element type in the VTK/MEDIT node order.
//
// Everything is flat arrays. Upward adjacency is CSR (offsets + values, the
// Omega_h a2ab/ab2b layout); downward adjacency of one element type has a
// fixed degree, so its CSR offsets are regular and `values[degree * e + k]`
// may be used directly. Unique edges and faces are numbered in the order of
// their sorted node keys, built by bucketing on the lowest node and sorting
// inside each bucket: no hashing, so the numbering depends only on the
// connectivity, never on the platform.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

// ---------------------------------------------------------------------------
// Local tables (VTK/MEDIT node order).

// Number of edges of an element of type t (an edge element has one: itself).
int local_edge_count(ElementType t);
// The two local node positions of local edge k of type t.
const std::array<std::int8_t, 2>& local_edge(ElementType t, int k);

// Sides are the (d-1)-dimensional boundary pieces of a d-dimensional element:
// the faces of tets and hexes, the edges of triangles and quads. Tet faces
// and hex faces are oriented outward (their right-hand normal points out of a
// positively oriented element), in the order vtkTetra/vtkHexahedron list them;
// triangle and quad sides follow the counter-clockwise boundary, so the
// element lies on their left. Edge elements have no sides here.
int local_side_count(ElementType t);
// Type of local side k of t (a triangle or quad for volumes, an edge for 2D).
ElementType local_side_type(ElementType t, int k);
// Local node positions of side k of t; the first nodes_per_element(side type)
// entries are used, the rest are -1.
const std::array<std::int8_t, 4>& local_side(ElementType t, int k);

// ---------------------------------------------------------------------------
// Compressed sparse rows: the values of row r are values[offsets[r], offsets[r+1]).
struct Csr {
  std::vector<Index> offsets;  // #rows + 1, offsets[0] == 0
  std::vector<Index> values;   // offsets.back()

  Index rows() const { return offsets.empty() ? 0 : static_cast<Index>(offsets.size() - 1); }
  Index row_size(Index r) const { return offsets[r + 1] - offsets[r]; }
  std::span<const Index> row(Index r) const {
    return {values.data() + offsets[r], static_cast<std::size_t>(offsets[r + 1] - offsets[r])};
  }
};

// Inverts a fixed-degree downward adjacency: a2b holds `degree` entries of
// [0, b_count) per a (kNoIndex entries are skipped). Returns b2a as CSR with
// every row sorted by a. Meant for tools that keep their own working arrays
// (a refine pass inverting its tet array after a round of changes).
Csr invert_adjacency(std::span<const Index> a2b, int degree, Index b_count);

// ---------------------------------------------------------------------------
// A selection of elements numbered together: element id e runs over the
// selected spans in the order they were added, so for one block it is that
// block's local index. The set only points at the arrays it was built from;
// they must outlive it and not change while it is used.
struct ElementSpan {
  ElementType type = ElementType::Tetrahedron;
  const Index* nodes = nullptr;  // count * nodes_per_element(type)
  const Ref* refs = nullptr;     // count, or nullptr when the elements carry none
  Index count = 0;
  Index first = 0;  // id of the span's first element in the set
};

class ElementSet {
 public:
  ElementSet() = default;
  // The non-empty blocks of `mesh` of the given types, in block order
  // (edges, triangles, quadrilaterals, tetrahedra, hexahedra) whatever the
  // order of `types`.
  ElementSet(const Mesh& mesh, std::initializer_list<ElementType> types);

  void add(ElementType type, std::span<const Index> nodes, const Ref* refs = nullptr);

  Index size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const std::vector<ElementSpan>& spans() const { return spans_; }
  // The span holding element e.
  const ElementSpan& span_of(Index e) const;
  ElementType type(Index e) const { return span_of(e).type; }
  const Index* nodes(Index e) const;
  Ref ref(Index e) const;  // 0 when the span carries no refs
  // Largest element dimension in the set (0 when empty).
  int dimension() const;

 private:
  std::vector<ElementSpan> spans_;
  Index size_ = 0;
};

// Tets and hexes of `mesh`.
ElementSet volume_elements(const Mesh& mesh);
// Triangles and quads of `mesh`.
ElementSet surface_elements(const Mesh& mesh);
// The elements of the mesh's top dimension: volumes for a 3D mesh, triangles
// and quads for a 2D or surface mesh, edges for a curve mesh.
ElementSet top_elements(const Mesh& mesh);

// ---------------------------------------------------------------------------
// Node to element: row n lists, in increasing order, the ids (in `elements`)
// of the elements that have node n. #rows == node_count. Throws BadInput when
// a node index is out of [0, node_count).
Csr nodes2elements(const ElementSet& elements, Index node_count);

// Unique edges of the elements.
struct Edges {
  // #edges * 2; each edge as (lower node, higher node), edges in increasing
  // lexicographic order of that pair.
  std::vector<Index> ev2v;
  // #edges rows: the elements with that edge, in increasing id order.
  Csr edges2elems;
  // #elements rows (of the set): the element's edges in local_edge order.
  Csr elems2edges;

  Index size() const { return static_cast<Index>(ev2v.size() / 2); }
  // Index of edge (a, b) in either orientation, kNoIndex when absent.
  // Binary search: O(log #edges).
  Index find(Index a, Index b) const;
};
Edges unique_edges(const ElementSet& elements, Index node_count);
// Calls f(a, b) for each local edge of each element of the set, span by span
// in element order and each element's edges in local order (a shared edge
// once per element holding it); the type's local edges are looked up once
// per span, not per element.
template <class F>
void for_each_element_edge(const ElementSet& elements, F&& f) {
  for (const ElementSpan& s : elements.spans()) {
    const int m = nodes_per_element(s.type), ne = local_edge_count(s.type);
    std::array<std::array<std::int8_t, 2>, 12> ends{};
    for (int k = 0; k < ne; ++k) ends[static_cast<std::size_t>(k)] = local_edge(s.type, k);
    for (Index i = 0; i < s.count; ++i) {
      const Index* v = s.nodes + static_cast<std::size_t>(i) * m;
      for (int k = 0; k < ne; ++k) f(v[ends[static_cast<std::size_t>(k)][0]], v[ends[static_cast<std::size_t>(k)][1]]);
    }
  }
}
// The ev2v of unique_edges alone, without the adjacency, for a pass over the
// edges that needs only their nodes (a density count): the same pairs in
// the same order.
std::vector<Index> unique_edge_nodes(const ElementSet& elements, Index node_count);

// Unique sides of the elements (faces of volumes, edges of 2D elements). The
// set must hold elements of one dimension, 2 or 3 (throws Internal otherwise).
struct Faces {
  // Nodes per face slot: 2 (sides of 2D elements), 3 (tets only) or 4 (when
  // hexes are present; triangle faces then end with kNoIndex).
  int stride = 3;
  // #faces * stride, in the node order of the face's first incident element
  // (lowest id), i.e. oriented outward from that element.
  std::vector<Index> face2verts;
  // #faces rows: the incident elements in increasing id order. One on the
  // boundary, two inside; three or more is a non-manifold face.
  Csr faces2elems;
  // Parallel to faces2elems.values: which local side of that element it is.
  std::vector<std::int8_t> faces2elem_sides;
  // #elements rows: the element's faces in local_side order.
  Csr elems2faces;

  Index size() const { return faces2elems.rows(); }
  int node_count(Index f) const {
    return stride == 4 && face2verts[4 * static_cast<std::size_t>(f) + 3] == kNoIndex ? 3 : stride;
  }
  const Index* nodes(Index f) const { return face2verts.data() + static_cast<std::size_t>(stride) * f; }
  bool is_boundary(Index f) const { return faces2elems.row_size(f) == 1; }
  // The element across face f from element e: kNoIndex on the boundary, or
  // when f is non-manifold.
  Index opposite(Index f, Index e) const;
  // Faces with exactly one incident element, in increasing order.
  std::vector<Index> boundary_faces() const;
};
Faces unique_faces(const ElementSet& elements, Index node_count);

// Node to node through the edges: row n lists n's neighbours in increasing order.
Csr nodes2nodes(const Edges& edges, Index node_count);

}  // namespace pam
