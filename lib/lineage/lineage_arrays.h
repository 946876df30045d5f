#pragma once
// The lineage as data arrays on the output mesh, for a VTK file
// (--lineage FILE.vtk): point data "lineage:fate" (0 kept, 1 moved,
// 2 inserted) and "lineage:source" (the input node, -1 when inserted);
// cell data "lineage:source" (the input element, -1 when created).

#include "lineage/lineage.h"
#include "mesh/mesh.h"

namespace pam::lineage {

// `output` with the arrays added (replacing arrays of those names).
Mesh with_lineage_arrays(Mesh output, const Lineage& l);

}  // namespace pam::lineage
