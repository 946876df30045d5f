#pragma once
// Laplacian smoothing: each node moves towards the centroid of its edge
// neighbours (Gauss-Seidel, in node index order, so a sweep is
// deterministic and uses the newest positions). A boundary node averages
// only its boundary neighbours (so a face node is not pulled into the
// volume) and is projected back onto its entity.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "smooth/active_nodes.h"
#include "smooth/move_guard.h"
#include "smooth/node_constraints.h"
#include "smooth/node_patch.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth {

enum class LaplacianAcceptance {
  KeepValid,     // plain Laplacian: keep a move unless it inverts an element
  ImproveWorst,  // smart Laplacian: keep it only if the patch's worst mean ratio rises
};

// Visits the active nodes in index order (active_nodes.h).
// relaxation: fraction of the way to the centroid, in (0, 1].
// guard: when given, a move it refuses is not made (move_guard.h).
SweepResult laplacian_sweep(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                            ActiveNodes& active, double relaxation,
                            LaplacianAcceptance acceptance, MoveGuard* guard = nullptr);

}  // namespace pam::smooth
