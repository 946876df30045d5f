#pragma once
// The tets a volume cell is measured and intersected by: a tet is itself; a
// hex the six tets around its diagonal 0-6, the split the region integrals
// measure a hex by, so that a remapped integral and the report's agree.
// Two hexes sharing a non-planar face may split it along different
// diagonals; the volume the intersections then miss or count twice is of
// the order of the face's warp, and the conservative remap's constant per
// cavity takes it up (conservative_remap.h).

#include <array>
#include <span>

#include "mesh/mesh.h"
#include "transfer/tet_intersection.h"

namespace pam::transfer {

// The volume cell types the remap knows: tets and hexes.
bool is_volume_cell(ElementType t);

// Local node positions of each tet of a cell of type t (is_volume_cell).
std::span<const std::array<int, 4>> cell_tet_split(ElementType t);

// Tet k of the split of the cell with nodes n, at coords (3 per node).
Tet cell_tet(ElementType t, const double* coords, const Index* n, int k);

// The cell's volume: its split tets' unsigned volumes summed.
double cell_volume(ElementType t, const double* coords, const Index* n);

}  // namespace pam::transfer
