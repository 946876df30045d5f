#pragma once
// The elements around one node, and how a node moves within its constraint.
// Every kernel (Laplacian, smart Laplacian, optimisation, untangling) moves
// one node at a time through these functions, so the guarantees live here:
// a constrained node is always placed on its entity's projection, a Fixed
// node is never written, and a move is kept only if the exact orientation
// test says it does not invert a valid element.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "geom/vec3.h"
#include "mesh/mesh.h"
#include "smooth/node_constraints.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth {

// What a sweep over the nodes did.
struct SweepResult {
  std::size_t nodes_moved = 0;
  double max_displacement = 0;

  void record(double displacement) {
    ++nodes_moved;
    max_displacement = std::max(max_displacement, displacement);
  }
};

// The node's patch measured as the kernels need it.
struct PatchShape {
  double worst_mean_ratio = 0;    // min over the patch
  std::size_t invalid = 0;        // elements failing the exact test
};

PatchShape patch_shape(const Mesh& mesh, const SmoothingDomain& domain, Index node);

// True when every element of the patch passes the exact orientation test.
bool patch_is_valid(const Mesh& mesh, const SmoothingDomain& domain, Index node);

// Mean length of the node's incident edges: the scale for steps and tolerances.
double patch_length(const Mesh& mesh, const SmoothingDomain& domain, Index node);

// The directions a node may move in, at its current position: three axes for
// a free node of a volume mesh, x and y for a free node of a planar mesh, the
// tangent plane of a Surface node, the tangent of a Curve node; none for Fixed.
struct MoveBasis {
  int size = 0;
  Vec3 axes[3];
};
MoveBasis move_basis(const Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                     Index node);

// Where a node lands when asked to go to p: p itself for a free node (z kept
// for a planar mesh), the projection of p onto the entity otherwise.
Vec3 constrained_position(const Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                          Index node, const Vec3& p);

// Writes p as the node's coordinates (the caller has constrained it).
inline void place(Mesh& mesh, Index node, const Vec3& p) {
  double* x = mesh.point(node);
  x[0] = p[0];
  x[1] = p[1];
  x[2] = p[2];
}

}  // namespace pam::smooth
