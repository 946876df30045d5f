#pragma once
// The volume two tetrahedra share: one clipped by the other's four face
// planes (a convex polyhedron kept as its faces' polygons, clipped one
// plane at a time), its volume summed from its faces. What the
// conservative remap of cell values weighs old elements by. Inexact
// constructions: a shared face or a touching vertex gives a volume of the
// order of rounding, which is what the remap wants (nothing leaks).

#include <array>

#include "geom/vec3.h"

namespace pam::transfer {

using Tet = std::array<Vec3, 4>;

double tet_volume(const Tet& t);  // unsigned
double tet_intersection_volume(const Tet& a, const Tet& b);

}  // namespace pam::transfer
