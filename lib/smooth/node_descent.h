#pragma once
// Line-searched steepest descent for one node: the step shared by the
// optimisation and untangling kernels. The node moves in its move basis
// (tangent space for a boundary node) and every trial point is projected
// back onto its entity before the objective is evaluated, so the descent
// sees the constrained objective and never leaves the geometry.

#include <functional>

#include "mesh/mesh.h"
#include "smooth/node_constraints.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth {

struct DescentOptions {
  int max_steps = 8;             // descent steps per call
  double first_step = 0.25;      // first trial step, times the patch length
  // 12 halvings reach a step 4096 times shorter than the trial one. At a
  // converged node every line search ends with all of them failing; the
  // 18 more halvings of the old limit of 30 cost a large part of
  // smoothing's time, for negligible gains in the mean ratio
  // (docs/smooth.md).
  int max_halvings = 12;         // backtracking limit per step
  double difference_step = 1e-6; // central-difference step, times the patch length
  double min_decrease = 1e-6;    // relative decrease below which a step stops the descent
};

struct DescentResult {
  Vec3 position{0, 0, 0};  // best constrained position found
  double value = 0;        // objective there
  bool improved = false;   // strictly better than the start
  double start_value = 0;  // objective at the start (so the caller need not evaluate it again)
};

// objective: evaluated with the node placed at the trial position (the mesh
// is written, then restored: on return the node is where it started).
DescentResult descend(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints, Index node,
                      const std::function<double()>& objective, const DescentOptions& options = {});

// descend() with the objective's gradient given (an empty one: descend()): `gradient` returns the
// derivative with respect to the node's position (world axes), evaluated
// with the node placed at the current best point, and the descent takes its
// components along the move basis instead of central differences (which
// cost two objective evaluations, and for a boundary node two projections,
// per basis direction). A gradient that is not finite stops the descent.
DescentResult descend_with_gradient(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                                    Index node, const std::function<double()>& objective,
                                    const std::function<Vec3()>& gradient, const DescentOptions& options = {});

// The objective's value, gradient and Hessian (world axes) with the node
// placed where it is; false when the objective is not finite there.
struct NodeDerivatives {
  double value = 0;
  Vec3 gradient{0, 0, 0};
  double hessian[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

// descend() with Newton steps: the Hessian restricted to the move basis gives
// the step, the line search starts from the full step (capped at first_step
// patch lengths), and the descent stops once the Newton decrement promises a
// relative decrease under min_decrease. A mean-ratio patch is smooth and,
// near its minimum, convex, so a node converges in two or three steps of one
// or two evaluations each, where steepest descent needs about a dozen; and
// no evaluations are spent failing a line search at a converged node. Where
// the restricted Hessian is not positive definite the step is the steepest
// descent one of descend_with_gradient.
DescentResult descend_newton(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                             Index node, const std::function<double()>& objective,
                             const std::function<bool(NodeDerivatives*)>& derivatives,
                             const DescentOptions& options = {});

}  // namespace pam::smooth
