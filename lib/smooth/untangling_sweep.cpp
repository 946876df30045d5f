#include "smooth/untangling_sweep.h"

#include <algorithm>
#include <cmath>

namespace pam::smooth {
namespace {

// Validity of each patch element, in elements_of order.
std::vector<std::uint8_t> patch_validity(const Mesh& mesh, const SmoothingDomain& domain, Index node) {
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  std::vector<std::uint8_t> valid(count);
  for (std::size_t i = 0; i < count; ++i) valid[i] = is_valid(mesh, domain.frame(), domain.view(mesh, elems[i]));
  return valid;
}

}  // namespace

double patch_tangle(const Mesh& mesh, const SmoothingDomain& domain, Index node, double beta) {
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  double sum = 0;
  double dets[kMaxCorners], norms[kMaxCorners];
  for (std::size_t i = 0; i < count; ++i) {
    const int corners = corner_jacobians(mesh, domain.frame(), domain.view(mesh, elems[i]), dets, norms);
    for (int c = 0; c < corners; ++c) sum += std::max(0.0, beta - dets[c]);
  }
  return sum;
}

SweepResult untangling_sweep(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                             ActiveNodes& active, const DescentOptions& options) {
  SweepResult result;
  const bool volume = domain.frame() == OrientationFrame::Volume;
  for (std::size_t i = 0; i < active.size(); ++i) {
    const Index node = static_cast<Index>(i);
    if (!active.is_active(node)) continue;
    active.settle(node);
    if (constraints.motion(node) == NodeMotion::Fixed) continue;
    const std::vector<std::uint8_t> valid_before = patch_validity(mesh, domain, node);
    if (std::all_of(valid_before.begin(), valid_before.end(), [](std::uint8_t v) { return v != 0; })) continue;
    // beta: a tenth of the determinant of a right-angled corner with the
    // patch's mean edge length (l^3 in a volume, l^2 on a surface).
    const double length = patch_length(mesh, domain, node);
    const double beta = 0.1 * (volume ? length * length * length : length * length);
    const double start = patch_tangle(mesh, domain, node, beta);
    const DescentResult best =
        descend(mesh, domain, constraints, node, [&] { return patch_tangle(mesh, domain, node, beta); }, options);
    if (!best.improved || !(best.value < start)) continue;
    const Vec3 old = to_vec3(mesh.point(node));
    place(mesh, node, best.position);
    const std::vector<std::uint8_t> valid_after = patch_validity(mesh, domain, node);
    bool keep = true;
    for (std::size_t k = 0; k < valid_after.size(); ++k)
      if (valid_before[k] && !valid_after[k]) keep = false;
    if (!keep) {
      place(mesh, node, old);
      continue;
    }
    result.record(norm(best.position - old));
    active.wake_patch(mesh, domain, node);
  }
  return result;
}

}  // namespace pam::smooth
