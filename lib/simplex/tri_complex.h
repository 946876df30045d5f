#pragma once
// The mutable triangle mesh the triangle refinement works on (a planar 2D
// mesh or a surface mesh): flat arrays of triangles with triangle-triangle
// adjacency, and the constrained edges no flip may remove: input edge
// elements, the domain boundary (edges of one triangle), curves where
// triangles of different refs meet, and non-manifold edges.
//
// Triangles are never moved in their arrays: a removed triangle is marked
// dead and new ones are appended, so the survivors of the input keep their
// index and relative order and the output lists them first (ARCHITECTURE
// §2.6, as the tet complex does). Nodes and constrained edges follow the same
// rule.
//
// Local convention: side k of a triangle is the edge opposite its node k,
// running from node k+1 to node k+2 (mod 3), so the triangle lies on the
// side's left. Planar triangles are counter-clockwise (exact orient2d > 0).

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "geom/vec3.h"
#include "mesh/mesh.h"

namespace pam::simplex {

struct TriFace {
  std::array<Index, 3> nodes{};
  std::array<Index, 3> neighbours{kNoIndex, kNoIndex, kNoIndex};  // across side k
  Ref ref = 0;
  bool alive = true;
  Index input_index = kNoIndex;  // position in the input triangle block, kNoIndex when new
  Index origin = kNoIndex;       // an input triangle it descends from (lineage walk start)
};

// A segment of a constrained curve.
struct TriSegment {
  std::array<Index, 2> nodes{};
  Ref ref = 0;                   // the edge element's ref; for derived curves 0
  bool alive = true;
  bool emitted = false;          // written to the output's edge block
  bool ridge = false;            // listed in MEDIT Ridges (pieces of a ridge stay ridges)
  bool manifold = true;          // false where three or more triangles meet (no neighbour links)
  Index input_index = kNoIndex;  // position in the input edge block
  // The input edge this segment is a piece of, and the chord parameters of
  // this segment's two nodes along it (0 at origin[0], 1 at origin[1]).
  std::array<Index, 2> origin{};
  std::array<double, 2> origin_parameter{0, 1};
};

class TriComplex {
 public:
  // Builds the complex from the mesh's triangles and edge elements. planar:
  // a 2D mesh whose triangles must be counter-clockwise. Throws BadInput for
  // quads or tets, an inverted or degenerate planar triangle, a repeated
  // node in a triangle, or an edge element that is no side of any triangle.
  static TriComplex from_mesh(const Mesh& mesh, bool planar);

  // The mesh with the current triangles and edges: input survivors first in
  // their order, then new pieces in creation order. Other data of `input` is
  // copied; per-element cell data is dropped (the elements changed), per-node
  // data of new nodes is filled with 0 (as the tet engine does).
  // Removed nodes are left out and the rest numbered densely in order
  // (mesh/compact_nodes.h); element_source and old_to_new as
  // TetComplex::to_mesh gives them.
  Mesh to_mesh(const Mesh& input, std::vector<Index>* element_source = nullptr,
               std::vector<Index>* old_to_new = nullptr) const;

  bool planar() const { return planar_; }

  // ---- nodes ----
  Index node_count() const { return static_cast<Index>(coords_.size() / 3); }
  const double* point(Index n) const { return coords_.data() + 3 * static_cast<std::size_t>(n); }
  std::span<const double> coords() const { return coords_; }
  Vec3 vec(Index n) const { const double* p = point(n); return {p[0], p[1], p[2]}; }
  Index add_node(const Vec3& p);
  // Moves node n to p (the caller checks the triangles around it first).
  void set_point(Index n, const Vec3& p) { std::copy(p.begin(), p.end(), coords_.begin() + 3 * static_cast<std::ptrdiff_t>(n)); }
  // Removes the last node, which no triangle may use yet (an insertion that
  // turned out invalid before any triangle was changed).
  void pop_node();
  // False for a node remove_node took out.
  bool node_alive(Index n) const { return node_dead_.empty() || !node_dead_[static_cast<std::size_t>(n)]; }
  bool has_removed_nodes() const { return removed_nodes_ > 0; }

  // One triangle to be created by remove_node.
  struct NewTri {
    std::array<Index, 3> nodes{};
    Ref ref = 0;
    Index origin = kNoIndex;  // an input triangle it descends from
  };
  // Takes node v out: the triangles around it are replaced by `filling`,
  // triangles without v covering the same patch (an edge collapse's, a
  // retriangulated star), linked to each other and to the triangles around
  // across the patch's rim; the segments at v die and `new_segments` are
  // added. A side of the filling that is neither shared with another new
  // triangle nor a rim side is a new border side and must be one of
  // `new_segments` (a collapse along the border). False, changing nothing,
  // when v is on no live triangle or on a non-manifold segment, a new
  // triangle has v, or the filling does not match the rim side for side.
  bool remove_node(Index v, std::span<const NewTri> filling, std::span<const TriSegment> new_segments);

  // ---- triangles ----
  Index slots() const { return static_cast<Index>(tris_.size()); }
  Index input_count() const { return input_count_; }
  const TriFace& tri(Index t) const { return tris_[t]; }
  bool alive(Index t) const { return tris_[t].alive; }
  // Nodes of side k of t (from node k+1 to node k+2).
  std::array<Index, 2> side(Index t, int k) const {
    const auto& v = tris_[t].nodes;
    return {v[(k + 1) % 3], v[(k + 2) % 3]};
  }
  // Local side of t joining a and b, or -1.
  int side_of(Index t, Index a, Index b) const;
  // Live triangles having node n, in increasing index (by a walk around n
  // where the mesh is manifold; exhaustive search otherwise).
  std::vector<Index> triangles_around(Index n) const;
  // Live triangles having side (a, b), in increasing index.
  std::vector<Index> triangles_on(Index a, Index b) const;

  // ---- constrained segments ----
  // Index into segments() of the constrained segment (a, b), or kNoIndex.
  Index segment(Index a, Index b) const;
  bool constrained(Index t, int k) const { const auto s = side(t, k); return segment(s[0], s[1]) != kNoIndex; }
  const std::vector<TriSegment>& segments() const { return segments_; }

  // ---- changes (callers check geometry first; these only rewire) ----
  // Flips side k of t (shared with one neighbour, not constrained): the two
  // triangles die and two new ones are appended; returns them.
  std::array<Index, 2> flip(Index t, int k);
  // Splits t at a new node p strictly inside it: three new triangles.
  std::array<Index, 3> split_triangle(Index t, Index p);
  // Splits side k of t at a new node p: t and its neighbour (when any; every
  // triangle on a non-manifold segment) are replaced by two triangles each,
  // listed first for t's side. A constrained segment becomes two segments
  // with its ref and origin; the parameter of p along the origin goes to
  // `parameter`.
  std::vector<Index> split_side(Index t, int k, Index p, double parameter);

  // Triangles each change made, for the caller to score (cleared on request).
  std::vector<Index>& created() { return created_; }

 private:
  Index append(const std::array<Index, 3>& nodes, Ref ref, Index origin);
  // Makes t's side k and u's matching side neighbours (u may be kNoIndex).
  void link(Index t, int k, Index u);
  void kill(Index t);

  std::vector<Index> output_element_sources(const Mesh& input) const;
  Mesh mesh_in_complex_ids(const Mesh& input) const;
  // The live segments in output order: input survivors by input position, then new ones.
  std::vector<Index> emitted_segments() const;

  bool planar_ = false;
  std::vector<std::uint8_t> node_dead_;  // per node once a node was removed; empty before
  Index removed_nodes_ = 0;
  std::vector<double> coords_;
  std::vector<TriFace> tris_;
  Index input_count_ = 0;
  std::vector<TriSegment> segments_;
  std::map<std::pair<Index, Index>, Index> segment_of_;  // (lower, higher) node -> live segment
  std::vector<Index> node_tri_;  // a live triangle having the node (kept current by append)
  std::vector<Index> created_;
};

}  // namespace pam::simplex
