#pragma once
// Which elements a connectivity repair changed, by comparing its output with
// its input: refine keeps every old node id and appends the new nodes, so an
// element of the output that is also an element of the input (the same node
// set, the same type) and whose nodes all stand where they stood is one the
// repair left alone. Smoothing again after refine need only touch the rest
// (`smooth --changed-from REFINE_INPUT --layers K`).

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace pam::smooth {

// One flag per element of `mesh` in cell-data order (edges, triangles,
// quads, tets, hexes): 1 where no element of the same type in `reference`
// has the same set of node ids, or where one of its nodes lies elsewhere in
// `reference` or is not there at all (sliver removal moves old nodes; new
// nodes are appended). Tuples filed by their lowest node and looked up
// there: O(n), deterministic. A block whose connectivity is the reference's
// own (the same node ids, element for element) needs no lookup: an element
// changed where one of its nodes did.
std::vector<std::uint8_t> changed_cells(const Mesh& mesh, const Mesh& reference);

}  // namespace pam::smooth
