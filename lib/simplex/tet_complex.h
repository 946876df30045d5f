#pragma once
// The mutable tetrahedral mesh refine works on: flat arrays of tets with
// tet-tet adjacency, and the constrained pieces the refinement must respect
// (surface triangles on region boundaries and interfaces, constrained edges
// on model edges).
//
// Tets are never moved in their arrays: a removed tet is marked dead and new
// tets are appended, so the survivors of the input keep their index and
// relative order and the output lists them first (ARCHITECTURE §2.6). Nodes
// are only appended. Surface triangles and constrained edges follow the same
// rule, so the input's triangle and edge blocks come out in their order.
//
// Local convention: face k of a tet is the face opposite its node k, and a
// tet is positively oriented (orient3d of its nodes in order > 0). Replacing
// node k by a point p gives a positive tet exactly when p lies strictly on
// node k's side of face k; the cavity and flip code rely on that.

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "mesh/mesh.h"

namespace pam::simplex {

// A triangle of a region boundary or interface. Input triangles keep their
// node order; a derived or split triangle faces the way its parent did.
struct SurfaceTriangle {
  std::array<Index, 3> nodes{};
  Ref ref = 0;
  bool alive = true;
  // Written to the output's triangle block (it came from one, or from the
  // split of one); false for faces derived from the tets alone.
  bool emitted = true;
  Index input_index = kNoIndex;  // position in the input triangle block
  Index tet = kNoIndex;          // a live tet having this face (kept by replace)
};

// A segment of a model edge (an input edge element, or a curve where
// surface triangles of different refs meet).
struct ConstrainedEdge {
  std::array<Index, 2> nodes{};
  Ref ref = 0;
  bool alive = true;
  bool emitted = true;           // written to the output's edge block
  Index input_index = kNoIndex;  // position in the input edge block
  // The input edge (its two end nodes) this segment is a piece of, for lineage.
  std::array<Index, 2> origin{};
};

// Key of an unordered node pair, for the constrained-edge lookup.
inline std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// One tet to be created by TetComplex::replace.
struct NewTet {
  std::array<Index, 4> nodes{};
  Ref ref = 0;
  Index origin = kNoIndex;  // an input tet it descends from (lineage hint)
};

class TetComplex {
 public:
  // Builds the complex from the mesh's tetrahedra, triangles and edges.
  // Throws BadInput for an inverted or degenerate tet, a non-manifold face,
  // a triangle that is no face of any tet. Faces on the domain boundary or
  // between tets of different refs without a triangle get a derived one.
  // The tets' checks and face matching run on up to `threads` threads; the
  // complex, and the error for a bad mesh, do not depend on how many.
  static TetComplex from_mesh(const Mesh& mesh, int threads = 1);

  // The mesh with the current tets, triangles and edges: input survivors
  // first in their order, then new pieces in creation order. Other blocks
  // and node data of `input` are copied; per-element cell data is dropped
  // (the elements changed), per-node data of new nodes is filled with 0.
  // Removed nodes are left out and the rest numbered densely in order
  // (mesh/compact_nodes.h). element_source, when given, gets per output
  // element the input element it is (cell order), kNoIndex for a new one;
  // old_to_new the output id of every node of the complex (kNoIndex for a
  // removed one).
  Mesh to_mesh(const Mesh& input, std::vector<Index>* element_source = nullptr,
               std::vector<Index>* old_to_new = nullptr) const;

  // ---- nodes ----
  Index node_count() const { return static_cast<Index>(coords.size() / 3); }
  const double* point(Index n) const { return coords.data() + 3 * static_cast<std::size_t>(n); }
  Index add_node(const double* p);
  // False for a node remove_node took out.
  bool node_alive(Index n) const { return node_dead_.empty() || !node_dead_[static_cast<std::size_t>(n)]; }
  bool has_removed_nodes() const { return removed_nodes_ > 0; }

  // Takes node v out: its star (node_star) is replaced by `filling`, tets
  // without v that fill the same region (an edge collapse's, a cavity's
  // retriangulation), triangles as replace() takes them; the constrained
  // edges at v die and `new_edges` are added. False, changing nothing, when
  // v is not in a live tet, a new tet has v, or the pieces do not fit.
  bool remove_node(Index v, std::span<const NewTet> filling, std::span<const SurfaceTriangle> new_triangles,
                   std::span<const Index> dead_triangles, std::span<const ConstrainedEdge> new_edges,
                   std::vector<Index>* created = nullptr);
  // The same for a caller that has v's star as node_star gives it now.
  bool remove_node(Index v, std::span<const Index> star, std::span<const NewTet> filling,
                   std::span<const SurfaceTriangle> new_triangles, std::span<const Index> dead_triangles,
                   std::span<const ConstrainedEdge> new_edges, std::vector<Index>* created = nullptr);

  // ---- tets ----
  Index tet_slots() const { return static_cast<Index>(tet_refs.size()); }
  bool alive(Index t) const { return tet_alive[t] != 0; }
  const Index* tet(Index t) const { return tet_nodes.data() + 4 * static_cast<std::size_t>(t); }
  Index neighbor(Index t, int k) const { return tet_adj[4 * static_cast<std::size_t>(t) + k]; }
  Index face_triangle(Index t, int k) const { return tet_face_tri[4 * static_cast<std::size_t>(t) + k]; }
  bool face_constrained(Index t, int k) const { return face_triangle(t, k) != kNoIndex; }
  // Slot of node n in tet t, -1 when absent (inline: coarsen's checks ask
  // it for every tet of every star they walk).
  int slot_of(Index t, Index n) const {
    const Index* v = tet(t);
    for (int k = 0; k < 4; ++k)
      if (v[k] == n) return k;
    return -1;
  }
  // The three nodes of face k, in the order that with node k appended gives
  // a positive tet.
  std::array<Index, 3> face_nodes(Index t, int k) const;
  Index live_tet_count() const { return live_tets_; }

  // Tets that have both a and b, found from `start` (which must have both)
  // through faces holding the edge. cross_constrained: also through
  // constrained faces (the whole star rather than the part in start's region).
  // limit: stop once more than that many are found (a caller that wants a
  // star of exactly `limit` tets; the star it gets is then the same).
  void edge_star(Index a, Index b, Index start, bool cross_constrained, std::vector<Index>& out,
                 std::size_t limit = SIZE_MAX) const;

  bool edge_constrained(Index a, Index b) const { return edge_index.count(edge_key(a, b)) != 0; }

  // The live tets around node v (v must be in a live tet, node_tet[v]),
  // found through their faces at v; constrained faces are crossed too.
  void node_star(Index v, std::vector<Index>& out) const;
  // Per node, 1 when it is on no live constrained triangle or edge: moving
  // it changes neither the boundary nor a region's volume.
  std::vector<std::uint8_t> free_nodes() const;

  // Replaces the live tets `old_tets` by `new_tets` (which must fill the same
  // region), linking the new tets to each other and to the tets around, and
  // carrying every surviving constrained face over. Faces of new tets that
  // match no other face must be listed in `new_triangles` (boundary splits);
  // old constrained faces that are not kept must be in `dead_triangles`.
  // Returns false, changing nothing, when the pieces do not fit together
  // (a face matched three times, a hole, a constrained face lost).
  bool replace(std::span<const Index> old_tets, std::span<const NewTet> new_tets,
               std::span<const SurfaceTriangle> new_triangles, std::span<const Index> dead_triangles,
               std::vector<Index>* created = nullptr);

  // The input's adjacency, for lineage without a copy of the complex. Once
  // asked for, replace() saves an input tet's neighbours before it first
  // changes them; input tets' nodes and constrained faces never change, and
  // neither do input nodes until something moves them (sliver removal), so
  // with input_neighbor the complex still holds the input mesh.
  void remember_input_adjacency() { remember_input_adjacency_ = true; }
  // Tet across face k of input tet t in the input (since remember_input_adjacency).
  Index input_neighbor(Index t, int k) const {
    const auto it = input_adjacency_.find(t);
    return it != input_adjacency_.end() ? it->second[k] : neighbor(t, k);
  }

  Index add_edge(const ConstrainedEdge& e);
  void kill_edge(Index e);

  // ---- data (flat arrays; read freely, change only through the methods) ----
  std::vector<double> coords;       // #nodes * 3
  std::vector<Index> node_tet;      // #nodes: a live tet with that node (a walk's start)
  std::vector<Index> tet_nodes;     // #slots * 4
  std::vector<Ref> tet_refs;        // #slots
  std::vector<Index> tet_adj;       // #slots * 4: tet across face k, kNoIndex on the domain boundary
  std::vector<Index> tet_face_tri;  // #slots * 4: surface triangle on face k, kNoIndex when free
  std::vector<std::uint8_t> tet_alive;
  std::vector<Index> tet_origin;    // #slots: input tet each descends from
  std::vector<SurfaceTriangle> triangles;
  std::vector<ConstrainedEdge> edges;
  std::unordered_map<std::uint64_t, Index> edge_index;  // live edges only; lookups, never iterated
  Index input_nodes = 0;
  Index input_tets = 0;

 private:
  // to_mesh before compaction, and the input element of each of its elements.
  Mesh mesh_in_complex_ids(const Mesh& input) const;
  std::vector<Index> output_element_sources(const Mesh& input) const;

  Index live_tets_ = 0;
  std::vector<std::uint8_t> node_dead_;  // per node once a node was removed; empty before
  Index removed_nodes_ = 0;
  bool remember_input_adjacency_ = false;
  std::unordered_map<Index, std::array<Index, 4>> input_adjacency_;  // lookups only, never iterated
};

// Local face k of a tet as slots, ordered so that (face..., k) is positive.
extern const std::array<std::array<int, 3>, 4> kTetFaceSlots;

// Inline for the same reason as slot_of.
inline std::array<Index, 3> TetComplex::face_nodes(Index t, int k) const {
  const Index* v = tet(t);
  const auto& s = kTetFaceSlots[k];
  return {v[s[0]], v[s[1]], v[s[2]]};
}

}  // namespace pam::simplex
