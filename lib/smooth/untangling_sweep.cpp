#include "smooth/untangling_sweep.h"

#include <algorithm>
#include <cmath>

#include "smooth/colour_sweep.h"
#include "smooth/tet_patch.h"
#include "smooth/untangle_objective.h"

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

// A relative gain below this is no move: it would keep the node's
// neighbours awake for nothing (active_nodes.h).
constexpr double kMinRelativeGain = 1e-6;

// What one thread keeps while it moves the nodes of its chunk of a colour.
struct Worker {
  TetPatch patch;
  std::vector<std::uint8_t> valid;  // the patch's validity before a move
  SweepResult result;
  std::vector<Index> moved;
};

// One node's regularised step. Touches only the node's coordinates and the
// worker.
void regularized_step(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                      const RegularizedSweepOptions& options, MoveGuard* guard, Index node, Worker& w) {
  if (constraints.motion(node) == NodeMotion::Fixed) return;
  const double length = patch_length(mesh, domain, node);
  if (!(length > 0)) return;
  const bool volume = domain.frame() == OrientationFrame::Volume;
  const double eps = options.epsilon * (volume ? length * length * length : length * length);
  const bool tets = w.patch.build(mesh, domain, node);
  const Vec3 old = to_vec3(mesh.point(node));
  const double delta =
      untangling_delta(tets ? least_determinant(w.patch, old) : patch_least_determinant(mesh, domain, node), eps);
  auto objective = [&] {
    return tets ? regularized_distortion(w.patch, to_vec3(mesh.point(node)), delta)
                : patch_regularized_distortion(mesh, domain, node, delta);
  };
  auto derivatives = [&](NodeDerivatives* d) {
    return regularized_distortion_derivatives(w.patch, to_vec3(mesh.point(node)), delta, &d->value, &d->gradient,
                                              d->hessian);
  };
  const DescentResult best =
      tets ? descend_newton(mesh, domain, constraints, node, objective, derivatives, options.descent)
           : descend(mesh, domain, constraints, node, objective, options.descent);
  if (!best.improved || !(best.value < best.start_value * (1 - kMinRelativeGain))) return;
  bool keep = true;
  if (options.keep_valid) {
    // Only the elements valid at the start are tested at the new position.
    std::size_t count = 0;
    const Index* elems = domain.elements_of(node, &count);
    w.valid.resize(count);
    for (std::size_t i = 0; i < count; ++i) w.valid[i] = is_valid(mesh, domain.frame(), domain.view(mesh, elems[i]));
    place(mesh, node, best.position);
    for (std::size_t i = 0; i < count && keep; ++i)
      if (w.valid[i] && !is_valid(mesh, domain.frame(), domain.view(mesh, elems[i]))) keep = false;
  } else {
    place(mesh, node, best.position);
  }
  if (keep && guard && !guard->allows(mesh, node, old)) keep = false;
  if (!keep) {
    place(mesh, node, old);
    return;
  }
  w.result.record(norm(best.position - old));
  w.moved.push_back(node);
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

SweepResult regularized_sweep(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                              ActiveNodes& active, const NodeColouring& colouring,
                              const RegularizedSweepOptions& options, MoveGuard* guard) {
  return colour_sweep<Worker>(mesh, domain, active, colouring, options.threads,
                              [&](Index node, Worker& w) {
                                regularized_step(mesh, domain, constraints, options, guard, node, w);
                              });
}

}  // namespace pam::smooth
