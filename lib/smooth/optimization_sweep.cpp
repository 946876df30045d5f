#include "smooth/optimization_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "smooth/element_shape_cache.h"
#include "smooth/colour_sweep.h"
#include "smooth/tet_patch.h"

namespace pam::smooth {
namespace {

constexpr double kMinRelativeGain = 1e-5;

// What one thread keeps while it moves the nodes of its chunk of a colour.
struct Worker {
  TetPatch patch;
  ElementShapeCache::Trial trial;
  SweepResult result;
  std::vector<Index> moved;
};

// One node's optimisation step: descend, then keep the move only if the
// patch stays valid, its worst mean ratio does not drop and the guard allows
// it. Touches only the node's coordinates, its patch's cache entries and
// the worker.
void optimise_node(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                   ElementShapeCache& shapes, const DescentOptions& options, MoveGuard* guard, Index node,
                   Worker& w) {
  if (constraints.motion(node) == NodeMotion::Fixed) return;
  const PatchShape before = shapes.patch_shape(mesh, domain, node);
  if (before.invalid > 0) return;
  // All-tet patches go through TetPatch (the same objective with the other
  // corners gathered once) and Newton steps; other patches measure element
  // by element and take steepest-descent steps.
  const bool tets = w.patch.build(mesh, domain, node);
  auto objective = [&] {
    return tets ? w.patch.distortion(to_vec3(mesh.point(node))) : patch_distortion(mesh, domain, node);
  };
  auto gradient = [&] {
    return tets ? w.patch.distortion_gradient(to_vec3(mesh.point(node))) : patch_distortion_gradient(mesh, domain, node);
  };
  auto derivatives = [&](NodeDerivatives* d) {
    return w.patch.distortion_derivatives(to_vec3(mesh.point(node)), &d->value, &d->gradient, d->hessian);
  };
  const DescentResult best = tets ? descend_newton(mesh, domain, constraints, node, objective, derivatives, options)
                                  : descend_with_gradient(mesh, domain, constraints, node, objective, gradient, options);
  // A gain this small is not worth a move: it would keep the node's
  // neighbours awake for nothing (active_nodes.h).
  if (!best.improved || !(best.value < best.start_value * (1 - kMinRelativeGain))) return;
  const Vec3 old = to_vec3(mesh.point(node));
  place(mesh, node, best.position);
  PatchShape after;
  if (!shapes.measure_trial(mesh, domain, node, 0, -std::numeric_limits<double>::infinity(), &after, w.trial) ||
      after.worst_mean_ratio < before.worst_mean_ratio || (guard && !guard->allows(mesh, node, old))) {
    place(mesh, node, old);
    return;
  }
  shapes.store_trial(domain, node, w.trial);
  w.result.record(norm(best.position - old));
  w.moved.push_back(node);
}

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

Vec3 patch_distortion_gradient(const Mesh& mesh, const SmoothingDomain& domain, Index node) {
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  Vec3 sum{0, 0, 0};
  for (std::size_t i = 0; i < count; ++i) {
    const ElementView v = domain.view(mesh, elems[i]);
    int local = 0;
    while (v.nodes[local] != node) ++local;
    double eta = 0;
    Vec3 g{0, 0, 0};
    if (!inverse_mean_ratio_gradient(mesh, domain.frame(), v, local, &eta, &g)) {
      const double inf = std::numeric_limits<double>::infinity();
      return {inf, inf, inf};
    }
    sum = sum + (2.0 * eta) * g;
  }
  return sum;
}

SweepResult optimization_sweep(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                               ActiveNodes& active, const NodeColouring& colouring, int threads,
                               const DescentOptions& options, MoveGuard* guard, ElementShapeCache* remembered) {
  std::optional<ElementShapeCache> own;
  if (!remembered) own.emplace(domain);
  ElementShapeCache& shapes = remembered ? *remembered : *own;
  return colour_sweep<Worker>(mesh, domain, active, colouring, threads,
                              [&](Index node, Worker& w) {
                                optimise_node(mesh, domain, constraints, shapes, options, guard, node, w);
                              });
}

}  // namespace pam::smooth
