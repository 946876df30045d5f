#pragma once
// Untangling (Knupp 2001): a node with an inverted element in its patch
// moves to lower sum over corners of max(0, beta - det), which is zero
// once every corner determinant of the patch is at least beta, a small
// fraction of an ideal corner of the patch's size. Unlike the mean-ratio
// barrier it is finite for inverted elements, so descent can cross from
// tangled to valid. A move is kept only if it lowers the objective and
// no element of the patch that was valid becomes invalid, so the count of
// inverted elements never rises.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "smooth/active_nodes.h"
#include "smooth/node_constraints.h"
#include "smooth/node_descent.h"
#include "smooth/node_patch.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth {

// The untangling objective of `node`'s patch with threshold beta.
double patch_tangle(const Mesh& mesh, const SmoothingDomain& domain, Index node, double beta);

// Visits, in index order, the active nodes whose patch holds an element
// that fails the exact orientation test.
SweepResult untangling_sweep(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                             ActiveNodes& active, const DescentOptions& options = {});

}  // namespace pam::smooth
