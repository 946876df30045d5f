#include "smooth/optimization_sweep.h"

#include <cmath>
#include <limits>

namespace pam::smooth {
namespace {

constexpr double kMinRelativeGain = 1e-5;

}  // namespace

double patch_distortion(const Mesh& mesh, const SmoothingDomain& domain, Index node) {
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  double sum = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double eta = inverse_mean_ratio(mesh, domain.frame(), domain.view(mesh, elems[i]));
    if (!std::isfinite(eta)) return std::numeric_limits<double>::infinity();
    // Squared, so that the worst element of the patch dominates the sum.
    sum += eta * eta;
  }
  return sum;
}

SweepResult optimization_sweep(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                               ActiveNodes& active, const DescentOptions& options) {
  SweepResult result;
  for (std::size_t i = 0; i < active.size(); ++i) {
    const Index node = static_cast<Index>(i);
    if (!active.is_active(node)) continue;
    active.settle(node);
    if (constraints.motion(node) == NodeMotion::Fixed) continue;
    const PatchShape before = patch_shape(mesh, domain, node);
    if (before.invalid > 0) continue;
    const DescentResult best =
        descend(mesh, domain, constraints, node, [&] { return patch_distortion(mesh, domain, node); }, options);
    // A gain this small is not worth a move: it would keep the node's
    // neighbours awake for nothing (active_nodes.h).
    const double start = patch_distortion(mesh, domain, node);
    if (!best.improved || !(best.value < start * (1 - kMinRelativeGain))) continue;
    const Vec3 old = to_vec3(mesh.point(node));
    place(mesh, node, best.position);
    const PatchShape after = patch_shape(mesh, domain, node);
    if (after.invalid > 0 || after.worst_mean_ratio < before.worst_mean_ratio) {
      place(mesh, node, old);
      continue;
    }
    result.record(norm(best.position - old));
    active.wake_patch(mesh, domain, node);
  }
  return result;
}

}  // namespace pam::smooth
