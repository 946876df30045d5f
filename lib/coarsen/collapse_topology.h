#pragma once
// The connectivity an edge collapse would make, computed on scratch data
// before anything changes (MMG's _MMG5_chkcol_int before _MMG5_colver):
// collapsing (removed, kept) kills the elements having both, gives the rest
// of removed's star to kept, and does the same to the constrained
// triangles and segments at removed. The link condition (Dey, Edelsbrunner
// et al.) says when that keeps the topology: every simplex in the links of
// both ends is in the link of the edge, in the complex closed by a ghost
// node over the domain boundary, and likewise on the constrained surfaces
// and curves (the faces and model edges of the mesh, interfaces included).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "simplex/tet_complex.h"
#include "simplex/tri_complex.h"

namespace pam::coarsen {

// A would-be collapse on a tet complex, the arguments TetComplex::remove_node takes.
struct TetCollapse {
  Index removed = kNoIndex, kept = kNoIndex;
  std::vector<Index> star;          // removed's star (node_star)
  std::vector<Index> edge_tets;     // the tets of the star having kept: they die
  std::vector<simplex::NewTet> filling;  // the rest, removed replaced by kept
  std::vector<Index> old_triangles;      // constrained triangles at removed (they die)
  std::vector<simplex::SurfaceTriangle> new_triangles;  // those without kept, removed replaced by kept
  std::vector<simplex::ConstrainedEdge> new_edges;      // the segment at removed not toward kept, moved to kept
};

// Fills `out` for collapsing edge (removed, kept); false when kept is not in
// removed's star.
bool tet_collapse(const simplex::TetComplex& c, Index removed, Index kept, TetCollapse& out);
// The same in two steps, so that the rules can refuse a collapse from the
// edge's tets before the rest is built: removed, kept, star and edge_tets
// (false when kept is not in the star), then the filling, triangles and
// segments.
bool tet_collapse_star(const simplex::TetComplex& c, Index removed, Index kept, TetCollapse& out);
void tet_collapse_rest(const simplex::TetComplex& c, TetCollapse& out);
// The same pieces in finer steps, for a caller that evaluates both
// directions of an edge and has removed's star already (node_star's order),
// and that refuses on the filling (collapse_rules.h's rule (f)) before the
// triangles and segments are built.
bool tet_collapse_star(const simplex::TetComplex& c, Index removed, Index kept, std::span<const Index> star,
                       TetCollapse& out);
// without_segments: the caller knows removed has no constrained segment (a
// node of a face or a volume: collapse_rules.h), so none is looked for.
void tet_collapse_filling(const simplex::TetComplex& c, TetCollapse& out);
void tet_collapse_pieces(const simplex::TetComplex& c, TetCollapse& out, bool without_segments = false);

// The link condition for `col` on the tets (with the ghost node), the
// constrained triangles of removed's face and the segments of its edge.
// kept_star: scratch.
bool tet_link_condition(const simplex::TetComplex& c, const TetCollapse& col, std::vector<Index>& kept_star);
// Its two halves, given kept's star (node_star): on the tets, which does not
// depend on which end is removed (the links of the two ends and of the edge
// are the same in both directions), and on the constrained triangles and
// segments at removed.
bool tet_link_condition_tets(const simplex::TetComplex& c, const TetCollapse& col, std::span<const Index> kept_star);

// The link of node x in the tet complex closed by the ghost node
// (c.node_count()) over the domain boundary: its vertices, edges (as
// edge keys) and triangles (sorted node triples), each sorted. It depends on
// x's star only, so a caller may keep it while that star is unchanged.
struct TetLink {
  std::vector<Index> vertices;
  std::vector<std::uint64_t> edges;
  std::vector<std::array<Index, 3>> triangles;
};
void tet_link(const simplex::TetComplex& c, Index x, std::span<const Index> star, TetLink& out);
// tet_link_condition_tets with the links of removed and kept.
bool tet_link_condition_tets(const simplex::TetComplex& c, const TetCollapse& col, const TetLink& removed_link,
                             const TetLink& kept_link);
bool tet_link_condition_constrained(const simplex::TetComplex& c, const TetCollapse& col,
                                    std::span<const Index> kept_star, bool without_segments = false);

// The same answer as tet_link_condition_tets with the ends' links, from the
// two stars alone, without building the links: the nodes of one star are
// marked, its link's edges go in a small hash set, and the other star is
// walked once. A common triangle of the links is a face with a on one side
// and b on the other (the tet across it), a common ghost triangle two
// boundary faces on one side (u, v). Keeps its scratch between calls.
class TetLinkCheck {
 public:
  // a, b: the edge's ends; star_a, star_b: their stars (node_star).
  bool holds(const simplex::TetComplex& c, Index a, Index b, std::span<const Index> star_a,
             std::span<const Index> star_b);

 private:
  std::vector<std::uint32_t> in_link_b_;  // per node (and the ghost), == stamp_: a vertex of b's link
  std::vector<std::uint32_t> in_link_ab_;  // == stamp_: a vertex of the edge's link
  std::uint32_t stamp_ = 0;
  std::vector<std::uint64_t> edges_b_;     // open-addressed set of b's link edges (non-ghost)
  std::vector<std::uint64_t> edges_ab_;    // the edge's link edges (non-ghost)
  std::vector<Index> boundary_b_;          // nodes u with (b, u) on a boundary face: b's ghost edges (u, g)
  std::vector<std::array<Index, 2>> boundary_faces_b_;  // (u, v) sorted, of b's boundary faces (b, u, v)
  std::vector<Index> boundary_ab_;         // nodes u of boundary faces (a, b, u): the edge's ghost edges
};

// A would-be collapse on a triangle complex, the arguments TriComplex::remove_node takes.
struct TriCollapse {
  Index removed = kNoIndex, kept = kNoIndex;
  std::vector<Index> star;                           // the live triangles at removed
  std::vector<simplex::TriComplex::NewTri> filling;  // those without kept, removed replaced by kept
  std::vector<std::array<Index, 3>> old_triangles;   // the star's node triples, for the fold test
  std::vector<simplex::TriSegment> new_segments;     // the segment at removed not toward kept, moved to kept
};

bool tri_collapse(const simplex::TriComplex& c, Index removed, Index kept, TriCollapse& out);

// The link condition on the triangles (ghost node over the border) and on
// the segments.
bool tri_link_condition(const simplex::TriComplex& c, const TriCollapse& col);

}  // namespace pam::coarsen
