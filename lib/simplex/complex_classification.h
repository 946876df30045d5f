#pragma once
// The model entity each node of a complex lies on, read from the complex's
// own constrained pieces (ARCHITECTURE §2.2's rule: the lowest-dimensional
// entity), for the operations whose rules depend on it: which nodes may
// slide (sliver perturbation), which may merge into which (collapse).
//   {0, 0}    a model vertex: a constrained edge ends there, or edges of two
//             refs, or three segments, meet (the complex knows no vertex
//             ids, so the id is 0);
//   {1, ref}  inside model edge ref: two of its segments meet there;
//   {2, ref}  on face ref: on live triangles of that ref only, on no segment;
//   {3, ref}  inside volume ref: on no constrained piece, in live tets of
//             that ref only (tets only);
//   {-1, 0}   none of these: faces of two refs meet with no segment between
//             them, tets of two refs with no triangle, or the node is in no
//             live element (removed, or never used).

#include <vector>

#include "model/design_model.h"
#include "simplex/tet_complex.h"
#include "simplex/tri_complex.h"

namespace pam::simplex {

std::vector<EntityKey> classify_complex_nodes(const TetComplex& c);
std::vector<EntityKey> classify_complex_nodes(const TriComplex& c);

}  // namespace pam::simplex
