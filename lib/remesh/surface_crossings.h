#pragma once
// Pairs of triangles of a closed surface that meet where they should not:
// two with no common node that touch, two with one common node that meet
// beyond it, two with a common side that fold flat onto each other, or two
// with the same three nodes. TetGen 1.5 given such a surface as a hole to
// fill may die (holeblock xlarge's region after the surface remesh: a
// segmentation fault), so remesh-region looks before it asks
// (docs/remesh.md). Every test is exact (orient3d, and orient2d on the
// coordinates with the normal's largest axis dropped, where two triangles
// are coplanar).

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace pam::remesh {

// The crossing pairs (indices into `triangles`, the lower first), in
// ascending order; a triangle with no area (its nodes collinear) is
// listed with itself. The triangles' nodes are the mesh's.
// With `only` (one flag per triangle) just the pairs with a flagged
// triangle in them are looked at: exactly coplanar neighbours (a planar
// face) cost exact arithmetic, and most of a surface is known not to cross.
// With `not_together` (one flag per triangle) no pair of two flagged there
// is looked at: triangles whose crossings among themselves do not matter
// (the surface remesh's refinements that are thrown away anyway).
std::vector<std::pair<std::size_t, std::size_t>> surface_crossings(const Mesh& mesh,
                                                                   std::span<const std::array<Index, 3>> triangles,
                                                                   std::span<const std::uint8_t> only = {},
                                                                   std::span<const std::uint8_t> not_together = {});

}  // namespace pam::remesh
