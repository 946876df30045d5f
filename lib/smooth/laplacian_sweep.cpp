#include "smooth/laplacian_sweep.h"

#include <limits>

#include "smooth/element_shape_cache.h"

namespace pam::smooth {
namespace {

// Which neighbours pull a node: a curve node follows its curve and vertex
// neighbours, a surface node its boundary neighbours; a free node all.
bool pulls(NodeMotion node, NodeMotion neighbour) {
  switch (node) {
    case NodeMotion::Curve: return neighbour == NodeMotion::Curve || neighbour == NodeMotion::Fixed;
    case NodeMotion::Surface: return neighbour != NodeMotion::Free;
    case NodeMotion::Free:
    case NodeMotion::Fixed: break;
  }
  return true;
}

}  // namespace

SweepResult laplacian_sweep(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                            ActiveNodes& active, double relaxation,
                            LaplacianAcceptance acceptance, MoveGuard* guard) {
  SweepResult result;
  ElementShapeCache shapes(domain);
  for (std::size_t i = 0; i < active.size(); ++i) {
    const Index node = static_cast<Index>(i);
    if (!active.is_active(node)) continue;
    active.settle(node);
    const NodeMotion motion = constraints.motion(node);
    if (motion == NodeMotion::Fixed) continue;
    std::size_t count = 0;
    const Index* nbrs = domain.neighbours_of(node, &count);
    Vec3 sum{0, 0, 0};
    std::size_t used = 0;
    for (std::size_t k = 0; k < count; ++k) {
      if (!pulls(motion, constraints.motion(nbrs[k]))) continue;
      sum = sum + to_vec3(mesh.point(nbrs[k]));
      ++used;
    }
    if (used == 0) {
      for (std::size_t k = 0; k < count; ++k) sum = sum + to_vec3(mesh.point(nbrs[k]));
      used = count;
    }
    if (used == 0) continue;
    const Vec3 old = to_vec3(mesh.point(node));
    const Vec3 centroid = (1.0 / static_cast<double>(used)) * sum;
    const Vec3 target = constrained_position(mesh, domain, constraints, node, old + relaxation * (centroid - old));
    if (target == old) continue;

    const PatchShape before = shapes.patch_shape(mesh, domain, node);
    place(mesh, node, target);
    // Kept when no more elements are invalid than before and, for the smart
    // Laplacian, every element beats the old worst (so the worst rises);
    // the measurement stops at the first element that breaks this.
    const double floor = acceptance == LaplacianAcceptance::ImproveWorst ? before.worst_mean_ratio
                                                                          : -std::numeric_limits<double>::infinity();
    // The guard measures the most (every guarded metric at both positions),
    // so it goes last, on moves that pass everything else.
    if (!shapes.measure_trial(mesh, domain, node, before.invalid, floor, nullptr) ||
        (guard && !guard->allows(mesh, node, old))) {
      place(mesh, node, old);
      continue;
    }
    shapes.store_trial(domain, node);
    result.record(norm(target - old));
    active.wake_patch(mesh, domain, node);
  }
  return result;
}

}  // namespace pam::smooth
