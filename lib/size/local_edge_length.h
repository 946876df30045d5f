#pragma once
// A mesh's own size at each node: the mean length of the edges at the node,
// over the elements of the mesh's top dimension (tets; triangles in a 2D
// or surface mesh). coarsen --size-from gives a copy back the density of
// the mesh it was copied from this way: the copy keeps the node ids, so
// the original's size at a node is the copy's target there.

#include <vector>

#include "mesh/mesh.h"

namespace pam::sizing {

// One size per node of `mesh`, positive; a node on no element gets the
// mean over all edges. Throws BadInput for a mesh without elements of
// dimension 2 or 3.
std::vector<double> local_edge_lengths(const Mesh& mesh);

}  // namespace pam::sizing
