#pragma once
// Point location in a TriComplex by walking from a start triangle toward
// the point, never across a constrained side: where the walk would cross
// one (or leave the mesh), it stops there and says so, which is how the
// refinement learns that a circumcentre lies outside its region or beyond a
// curve (Ruppert: split that segment instead). In the plane the side tests
// are exact (orient2d); on a surface the point is read in each triangle's
// plane by barycentric coordinates with a small relative tolerance.

#include "simplex/tri_complex.h"

namespace pam::simplex {

enum class TriLocation : std::uint8_t {
  Inside,   // strictly inside `tri`
  OnSide,   // on side `side` of `tri`, between its nodes
  OnNode,   // at node `node`
  Blocked,  // beyond side `side` of `tri`, which is constrained or on the boundary
  Lost,     // the walk did not end within its step budget
};

struct TriLocated {
  TriLocation where = TriLocation::Lost;
  Index tri = kNoIndex;
  int side = -1;
  Index node = kNoIndex;
  std::array<double, 3> barycentric{};  // of the point in `tri` (inexact)
};

TriLocated locate(const TriComplex& c, Index start, const Vec3& p);

}  // namespace pam::simplex
