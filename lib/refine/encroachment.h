#pragma once
// Which boundary piece a new point encroaches, and the surface side of a
// boundary split: locating a point on a model face's triangles, the
// neighbouring triangle across a side, and the surface cavity (Shewchuk's
// rules: a point inside the diametral ball of a constrained edge, or inside
// the equatorial sphere of a constrained triangle, encroaches it; edges are
// split before faces).

#include <span>
#include <vector>

#include "simplex/simplex_geometry.h"
#include "simplex/tet_complex.h"

namespace pam::refine {

using simplex::TetComplex;

// The triangle of the same surface sheet across side k (nodes k, k+1) of
// triangle tri, found by turning around that side inside tri's tet's
// region; kNoIndex when none.
Index surface_neighbor(const TetComplex& c, Index tri, int k);

struct SurfaceLocation {
  Index triangle = kNoIndex;  // the triangle under the point
  Index edge = kNoIndex;      // or the constrained edge the walk reached first
  Index edge_tet = kNoIndex;  // a tet having that edge
};

// Walks over the triangles of tri's face (across sides that are not model
// edges) to the one whose plane projection holds p.
SurfaceLocation locate_on_surface(const TetComplex& c, Index tri, const double* p);

// Triangles of the seeds' sheet whose circumcircle holds p (or passes through it), grown from
// the seeds across sides that are not model edges; seeds first.
std::vector<Index> surface_cavity(const TetComplex& c, std::span<const Index> seeds, const double* p);

// The first constrained edge on the rim of the triangles (or one of their
// sides) whose diametral ball strictly holds p; kNoIndex when none.
Index encroached_edge(const TetComplex& c, std::span<const Index> triangles, const double* p);

// The constrained triangles on faces of the cavity's tets, in cavity order.
std::vector<Index> cavity_triangles(const TetComplex& c, std::span<const Index> cavity);

// The first of the triangles whose equatorial sphere strictly holds p;
// kNoIndex when none.
Index encroached_triangle(const TetComplex& c, std::span<const Index> triangles, const double* p);

// A tet having both nodes of edge e, searched around node a's first tet
// hint through the whole node star; kNoIndex when none.
Index tet_with_edge(const TetComplex& c, Index a, Index b);

}  // namespace pam::refine
