#include "smooth/node_patch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pam::smooth {

PatchShape patch_shape(const Mesh& mesh, const SmoothingDomain& domain, Index node) {
  PatchShape s;
  s.worst_mean_ratio = std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  for (std::size_t i = 0; i < count; ++i) {
    const ElementView v = domain.view(mesh, elems[i]);
    s.worst_mean_ratio = std::min(s.worst_mean_ratio, mean_ratio(mesh, domain.frame(), v));
    if (!is_valid(mesh, domain.frame(), v)) ++s.invalid;
  }
  return s;
}

bool patch_is_valid(const Mesh& mesh, const SmoothingDomain& domain, Index node) {
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  for (std::size_t i = 0; i < count; ++i)
    if (!is_valid(mesh, domain.frame(), domain.view(mesh, elems[i]))) return false;
  return true;
}

double patch_length(const Mesh& mesh, const SmoothingDomain& domain, Index node) {
  std::size_t count = 0;
  const Index* nbrs = domain.neighbours_of(node, &count);
  if (count == 0) return 0;
  const Vec3 x = to_vec3(mesh.point(node));
  double sum = 0;
  for (std::size_t i = 0; i < count; ++i) sum += norm(to_vec3(mesh.point(nbrs[i])) - x);
  return sum / static_cast<double>(count);
}

MoveBasis move_basis(const Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                     Index node) {
  MoveBasis b;
  const Vec3 x = to_vec3(mesh.point(node));
  switch (constraints.motion(node)) {
    case NodeMotion::Fixed: break;
    case NodeMotion::Free:
      b.axes[0] = {1, 0, 0};
      b.axes[1] = {0, 1, 0};
      b.axes[2] = {0, 0, 1};
      b.size = domain.frame() == OrientationFrame::Plane ? 2 : 3;
      break;
    case NodeMotion::Curve: {
      Vec3 t = normalized(constraints.direction(node, x));
      if (domain.frame() == OrientationFrame::Plane) t = normalized(Vec3{t[0], t[1], 0});
      if (norm(t) > 0) {
        b.axes[0] = t;
        b.size = 1;
      }
      break;
    }
    case NodeMotion::Surface: {
      if (domain.frame() == OrientationFrame::Plane) {
        // A face of a planar mesh is the plane itself.
        b.axes[0] = {1, 0, 0};
        b.axes[1] = {0, 1, 0};
        b.size = 2;
        break;
      }
      const Vec3 n = normalized(constraints.direction(node, x));
      if (norm(n) == 0) break;
      // The world axis least aligned with n gives a well-conditioned,
      // deterministic tangent frame.
      Vec3 axis{1, 0, 0};
      if (std::abs(n[1]) < std::abs(n[0]) && std::abs(n[1]) <= std::abs(n[2])) axis = {0, 1, 0};
      else if (std::abs(n[2]) < std::abs(n[0]) && std::abs(n[2]) < std::abs(n[1])) axis = {0, 0, 1};
      b.axes[0] = normalized(cross(n, axis));
      b.axes[1] = cross(n, b.axes[0]);
      b.size = 2;
      break;
    }
  }
  return b;
}

Vec3 constrained_position(const Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                          Index node, const Vec3& p) {
  const NodeMotion m = constraints.motion(node);
  if (m == NodeMotion::Fixed) return to_vec3(mesh.point(node));
  Vec3 q = p;
  if (m != NodeMotion::Free) q = constraints.project(node, p);
  if (domain.frame() == OrientationFrame::Plane) q[2] = mesh.point(node)[2];
  return q;
}

}  // namespace pam::smooth
