#pragma once
// The rules of what may merge into what (Omega_h's check_collapse_class,
// PUMI's stricter same-entity rule), in one place with a test each
// (tests/unit/coarsen/collapse_rules_test.cpp). Collapsing edge (v, w)
// removes v and gives its elements to w, which stays where it is:
//   (a) a node on a model vertex never moves;
//   (e) an edge whose ends lie on different entities of one dimension is
//       not collapsed (two face nodes of different faces, two edge nodes of
//       different edges);
//   (b) a node inside a model edge moves only along that edge: (v, w) is a
//       segment of v's edge, so w is on it or at its end;
//   (c) a face node moves only within its face: (v, w) is a side of that
//       face's triangles, so w is on the face or on its edges or vertices;
//   (d) an interior node may merge into any neighbour;
//   (f) no collapse makes an element with all its nodes on one boundary
//       entity (a tet whose four nodes touch one face, a triangle whose
//       three nodes touch one model edge): such an element has no node
//       inside, cannot be smoothed, and is flat where the entity is.
// In a 2D or surface mesh the faces are the triangles' refs, so (d) has no
// case of its own and (c) is every node inside a face.

#include <span>
#include <vector>

#include "coarsen/rejection.h"
#include "mesh/mesh.h"
#include "model/design_model.h"
#include "simplex/tet_complex.h"
#include "simplex/tri_complex.h"

namespace pam::coarsen {

// What the rules know of a complex's nodes, measured once before any
// collapse (a collapse never changes the entity of a node that stays, nor
// the boundary entities it touches: w lies on the closure of v's entity).
struct NodeClasses {
  // Per node: simplex::classify_complex_nodes, with the mesh's corners and
  // required vertices as model vertices (their id the node ref).
  std::vector<EntityKey> entity;
  // Per node (CSR), the boundary entities it touches: for tets the refs of
  // its constrained triangles, for triangles those of its segments; derived
  // pieces (ref 0) are left out.
  std::vector<Index> touch_offsets;
  std::vector<Ref> touches;

  std::span<const Ref> touched_by(Index n) const {
    const std::size_t i = static_cast<std::size_t>(n);
    return {touches.data() + touch_offsets[i], static_cast<std::size_t>(touch_offsets[i + 1] - touch_offsets[i])};
  }
};

NodeClasses node_classes(const simplex::TetComplex& c, const Mesh& mesh);
NodeClasses node_classes(const simplex::TriComplex& c, const Mesh& mesh);

// The lowest entity edge (a, b) lies on: {1, ref} a constrained segment;
// {2, ref} a side of constrained triangles of one ref (tets), or of
// triangles of face ref (2D and surfaces); {3, ref} inside volume ref
// (tets); {-1, 0} none of these. `tets_at_edge` (tets only): the live tets
// having both a and b.
EntityKey edge_entity(const simplex::TetComplex& c, Index a, Index b, std::span<const Index> tets_at_edge);
EntityKey edge_entity(const simplex::TriComplex& c, Index a, Index b);

// Rules (a) to (e) for removing `removed` into `kept` along an edge lying
// on `edge` (edge_entity). Rejection::None when they allow it.
Rejection check_collapse_class(EntityKey removed, EntityKey kept, EntityKey edge);

// Rule (f): true when the nodes of a would-be element all touch one
// boundary entity.
bool exposes_boundary_entity(const NodeClasses& classes, std::span<const Index> element_nodes);

}  // namespace pam::coarsen
