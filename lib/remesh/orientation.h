#pragma once
// A part's faces carry their orientation (tet_faces.h: the part on a face's
// positive side). The two computations on it that the surface remeshes and
// the filling check share: whether two node triples are one face turned
// the same way, and the signed volume a face closes with a point, positive
// when the point is on the face's positive side, so that its sum over a
// part's closed surface, with any one point, is the volume it encloses.

#include <array>

#include "mesh/mesh.h"

namespace pam::remesh {

// True when b is a as it is or turned (the same orientation).
inline bool same_orientation(const std::array<Index, 3>& a, const std::array<Index, 3>& b) {
  for (int r = 0; r < 3; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
  return false;
}

// The signed volume of the tet (a, b, c, d): a sixth of det[b - a, c - a, d - a].
inline double signed_volume(const double* a, const double* b, const double* c, const double* d) {
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = b[k] - a[k];
    v[k] = c[k] - a[k];
    w[k] = d[k] - a[k];
  }
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
}

}  // namespace pam::remesh
