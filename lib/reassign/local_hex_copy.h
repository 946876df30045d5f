#pragma once
// A hexahedral mesh's copy that keeps every node where it can (docs/reassign.md,
// "The local copy of a hex mesh"). The paper's placement spreads a change over
// a whole entity: a leg made longer moves every node of the edges and faces it
// lengthened, and shears the hexes at its unchanged end. Where a part only
// grew, or moved as a whole, each old node still lies on its entity, and the
// change can land in the layer next to the moved boundary instead, which the
// whisker-sheet splits are for (§5.2.2): the layer is split, every other hex
// stays where it was. The local copy projects each edge and face node from
// its old point onto its new entity and keeps each interior node; it is taken
// only when it inverts nothing and its worst scaled Jacobian is better than
// the usual copy's (a part pressed by more than a layer folds that layer: the
// usual copy, which spreads the change, is kept then). Internal to lib/reassign.

#include <vector>

#include "reassign/placement_context.h"

namespace pam::reassign_detail {

// Whether the mesh's top elements are all hexahedra, or planar quads.
bool is_hexahedral(const Mesh& mesh);

// The least scaled Jacobian of the top elements (hexahedra, or planar quads);
// 1 for none.
double min_scaled_jacobian(const Mesh& mesh);

struct LocalHexCopy {
  std::vector<double> coords;            // 3 * #nodes
  std::vector<PlacementMethod> methods;  // #nodes
};

// The local copy, vertices where the usual placement put them (c.coords).
LocalHexCopy local_hex_copy(const PlacementContext& c);

}  // namespace pam::reassign_detail
