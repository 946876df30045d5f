#pragma once
// The hex invariants every sheet operation keeps (ARCHITECTURE §5): each
// hex has eight distinct nodes and a positive scaled Jacobian at every
// corner (and its centre); no two hexes have the same nodes; a face is
// shared by at most two hexes; every boundary (or interface) quad lies on a
// face of a hex, no two quads are the same, and, where the input's quads
// covered its boundary, every boundary face still has its quad.

#include <string>
#include <vector>

#include "hex/hex_mesh.h"

namespace pam::hex {

// Scaled Jacobian of hex e (the minimum over its corners and centre, as
// quality/hex_quad_metrics.h measures it).
double hex_scaled_jacobian(const HexMesh& h, Index e);
// The smallest over all hexes, or over the hexes flagged in `among`
// (infinity when none is).
double min_scaled_jacobian(const HexMesh& h);
double min_scaled_jacobian(const HexMesh& h, const std::vector<std::uint8_t>& among);

// True when every boundary face of the hexes has a quad.
bool quads_cover_boundary(const HexMesh& h);

// The first broken invariant among the hexes flagged in `check_shape`
// (shape), and over the whole mesh (topology), as a sentence; "" when none.
// `require_cover`: every boundary face must have its quad.
std::string hex_mesh_problem(const HexMesh& h, const std::vector<std::uint8_t>& check_shape, bool require_cover);

}  // namespace pam::hex
