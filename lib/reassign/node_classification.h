#pragma once
// Node classification from refs (ARCHITECTURE §2.2), as reassign needs it:
// each node on the lowest-dimensional mesh-model entity its mesh pieces name.
// A Corners node is vertex <its node ref>; a node of an edge element with ref
// r is on edge r; of a triangle/quad with ref r on face r; of a tet/hex with
// ref r in volume r. Where two entities of the same dimension claim a node
// (a file without the edge elements between two faces), the lower id wins,
// so the result depends only on the file.

#include <vector>

#include "mesh/mesh.h"
#include "model/design_model.h"

namespace pam {

// #nodes entities; {-1, 0} for a node that no element and no corner names.
std::vector<EntityKey> node_entities(const Mesh& mesh);

}  // namespace pam
