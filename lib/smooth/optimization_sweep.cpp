#include "smooth/optimization_sweep.h"

#include <cmath>
#include <limits>

namespace pam::smooth {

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
                               const std::vector<std::uint8_t>& movable, const DescentOptions& options) {
  SweepResult result;
  for (std::size_t i = 0; i < movable.size(); ++i) {
    const Index node = static_cast<Index>(i);
    if (!movable[i] || constraints.motion(node) == NodeMotion::Fixed) continue;
    const PatchShape before = patch_shape(mesh, domain, node);
    if (before.invalid > 0) continue;
    const DescentResult best =
        descend(mesh, domain, constraints, node, [&] { return patch_distortion(mesh, domain, node); }, options);
    if (!best.improved) continue;
    const Vec3 old = to_vec3(mesh.point(node));
    place(mesh, node, best.position);
    const PatchShape after = patch_shape(mesh, domain, node);
    if (after.invalid > 0 || after.worst_mean_ratio < before.worst_mean_ratio) {
      place(mesh, node, old);
      continue;
    }
    ++result.nodes_moved;
    result.max_displacement = std::max(result.max_displacement, norm(best.position - old));
  }
  return result;
}

}  // namespace pam::smooth
