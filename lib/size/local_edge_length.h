#pragma once
// The local size a mesh has at each node: the mean length of the edges at
// the node, over the elements of the mesh's top dimension (tets; triangles
// in a 2D or surface mesh), an edge counted once per element holding it.
// Two stages measure against it: refine's short-edge guard (refine_tets.h)
// takes the input mesh's own size where it is, not a size anyone asked for;
// coarsen --size-from gives a copy back the density of the mesh it was
// copied from (the copy keeps the node ids, so the original's size at a node
// is the copy's target there).

#include <vector>

#include "mesh/mesh.h"

namespace pam::sizing {

// One value per node of `mesh`; 0 for a node on no element of the top
// dimension, and all 0 for a mesh with no elements of dimension 2 or 3.
std::vector<double> local_edge_length(const Mesh& mesh);

// The same, except that in a volume mesh a node on a boundary or interface
// triangle (or quad) takes the mean length of those elements' edges only. A
// volume mesher grows the elements away from the surface (TetGen's -q does
// so quickly), so the mean over the tets at a surface node overstates the
// surface's own spacing (docs/coarsen.md gives the factor measured on
// booster); coarsen, which gives a copy's surface back the original's
// density, measures the surface by its own edges. A 2D or surface mesh is
// measured as local_edge_length does: its boundary lines and its triangles
// come from one mesher at one size (docs/coarsen.md).
std::vector<double> local_edge_length_along_boundary(const Mesh& mesh);

}  // namespace pam::sizing
