#pragma once
// The coarsening driver on a triangle mesh: a planar 2D mesh (counter-
// clockwise triangles, exact orient2d) or a surface (each face, a triangle
// ref, in its own geometry: a new triangle may not fold against its face,
// simplex/tri_flips.h's keeps_orientation). The same passes as on tets;
// then Lawson flips of the touched triangles toward Delaunay, and a guarded
// move of each touched face node (on no segment) to the centre of its
// neighbours, projected back onto its face on a surface, where that lowers
// the worst radius-edge of its triangles.

#include "coarsen/coarsen.h"

namespace pam::coarsen {

CoarsenResult coarsen_triangles(const Mesh& mesh, const MeshModel* model, const CoarsenOptions& options);

}  // namespace pam::coarsen
