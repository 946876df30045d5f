#pragma once
// Edge flips on a TriComplex toward the (constrained) Delaunay property
// (Lawson's algorithm). In the plane a side is locally Delaunay when the
// opposite node of the neighbour is not inside the triangle's circumcircle
// (exact incircle); on a surface, when the two angles facing the side sum
// to at most pi (the same test, read on the surface: it needs no common
// plane). A flip never removes a constrained side (boundary, ref curve,
// edge element), so refs are kept; in the plane the two new triangles must
// be counter-clockwise (exact orient2d), on a surface their normals must
// agree with the face's geometry (no fold).

#include <cstdint>
#include <span>
#include <vector>

#include "simplex/tri_complex.h"
#include "simplex/tri_face_geometry.h"

namespace pam::simplex {

struct TriFlipContext {
  const TriFaceGeometry* geometry = nullptr;  // may be null
  // A new surface triangle may turn away from the face's normal (where it
  // lies) by this much, in degrees, or by as much as the triangles it
  // replaces already did. Without face geometry: away from the normal of
  // each triangle it replaces, so creases of the mesh are kept.
  double fold_angle = 30.0;
  // When > 0, only sides of a triangle whose radius-edge ratio exceeds this
  // are flipped (step 1 touching only what needs repair); 0: every side.
  double only_over_radius_edge = 0;
  std::int64_t flips = 0;
};

// True when side k of t has a neighbour, is not constrained, and is not
// locally Delaunay.
bool violates_delaunay(const TriComplex& c, Index t, int k);

// True when the triangles `after` (node triples) may replace `before` in the
// face `ref`: in the plane all counter-clockwise; on a surface none flat and
// none turned against the face's normal (see fold_angle).
bool keeps_orientation(const TriComplex& c, std::span<const std::array<Index, 3>> before,
                       std::span<const std::array<Index, 3>> after, Ref ref, const TriFlipContext& ctx);

// Flips side k of t when it violates Delaunay and the flip is valid. True when applied.
bool try_flip(TriComplex& c, Index t, int k, TriFlipContext& ctx);

// Work-list pass from the given triangles (all live ones when empty): flips
// until every side is locally Delaunay or cannot be flipped, or max_flips is
// reached. Deterministic (first in, first out; new triangles appended).
// Returns the number of flips done.
std::int64_t flip_to_delaunay(TriComplex& c, std::vector<Index> start, TriFlipContext& ctx, std::int64_t max_flips);

}  // namespace pam::simplex
