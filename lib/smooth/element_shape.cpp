#include "smooth/element_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.h"

namespace pam::smooth {
namespace {

// Hexahedron corner c and its three edge neighbours, ordered so that the
// corner matrix of a right-handed (VTK) hexahedron has a positive determinant.
constexpr int kHexCorners[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                   {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};

Vec3 at(const Mesh& mesh, Index n) { return to_vec3(mesh.point(n)); }

// Signed area-like determinant of the 2D corner (e1, e2) in the frame.
double planar_det(OrientationFrame frame, const Vec3& e1, const Vec3& e2, const Vec3& normal) {
  if (frame == OrientationFrame::Plane) return e1[0] * e2[1] - e1[1] * e2[0];
  return dot(cross(e1, e2), normal);
}

double planar_squared(OrientationFrame frame, const Vec3& e) {
  if (frame == OrientationFrame::Plane) return e[0] * e[0] + e[1] * e[1];
  return squared_norm(e);
}

double sum_squared_edges(OrientationFrame frame, const Vec3* p, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) s += planar_squared(frame, p[j] - p[i]);
  return s;
}

}  // namespace

int corner_jacobians(const Mesh& mesh, OrientationFrame frame, const ElementView& e, double* dets,
                     double* norms) {
  const Index* v = e.nodes;
  switch (e.type) {
    case ElementType::Tetrahedron: {
      const Vec3 p[4] = {at(mesh, v[0]), at(mesh, v[1]), at(mesh, v[2]), at(mesh, v[3])};
      dets[0] = det3(p[1] - p[0], p[2] - p[0], p[3] - p[0]);
      norms[0] = sum_squared_edges(OrientationFrame::Volume, p, 4);
      return 1;
    }
    case ElementType::Triangle: {
      const Vec3 p[3] = {at(mesh, v[0]), at(mesh, v[1]), at(mesh, v[2])};
      dets[0] = planar_det(frame, p[1] - p[0], p[2] - p[0], e.normal);
      norms[0] = sum_squared_edges(frame, p, 3);
      return 1;
    }
    case ElementType::Quadrilateral: {
      const Vec3 p[4] = {at(mesh, v[0]), at(mesh, v[1]), at(mesh, v[2]), at(mesh, v[3])};
      for (int c = 0; c < 4; ++c) {
        const Vec3 e1 = p[(c + 1) % 4] - p[c];
        const Vec3 e2 = p[(c + 3) % 4] - p[c];
        dets[c] = planar_det(frame, e1, e2, e.normal);
        norms[c] = planar_squared(frame, e1) + planar_squared(frame, e2);
      }
      return 4;
    }
    case ElementType::Hexahedron: {
      Vec3 p[8];
      for (int i = 0; i < 8; ++i) p[i] = at(mesh, v[i]);
      for (int c = 0; c < 8; ++c) {
        const Vec3& o = p[kHexCorners[c][0]];
        const Vec3 e1 = p[kHexCorners[c][1]] - o;
        const Vec3 e2 = p[kHexCorners[c][2]] - o;
        const Vec3 e3 = p[kHexCorners[c][3]] - o;
        dets[c] = det3(e1, e2, e3);
        norms[c] = squared_norm(e1) + squared_norm(e2) + squared_norm(e3);
      }
      return 8;
    }
    case ElementType::Edge: break;
  }
  return 0;
}

double mean_ratio(const Mesh& mesh, OrientationFrame frame, const ElementView& e) {
  double dets[kMaxCorners], norms[kMaxCorners];
  const int n = corner_jacobians(mesh, frame, e, dets, norms);
  double worst = std::numeric_limits<double>::infinity();
  for (int c = 0; c < n; ++c) {
    const double d = dets[c], f = norms[c];
    if (!(f > 0)) return 0.0;
    double q = 0;
    switch (e.type) {
      case ElementType::Tetrahedron: q = 12.0 * std::cbrt(0.25 * d * d) / f; break;  // (3V)^(2/3), 3V = d/2
      case ElementType::Triangle: q = 2.0 * std::sqrt(3.0) * std::abs(d) / f; break;
      case ElementType::Quadrilateral: q = 2.0 * std::abs(d) / f; break;
      case ElementType::Hexahedron: q = 3.0 * std::cbrt(d * d) / f; break;
      case ElementType::Edge: break;
    }
    if (d < 0) q = -q;
    worst = std::min(worst, q);
  }
  return n > 0 ? worst : 0.0;
}

double inverse_mean_ratio(const Mesh& mesh, OrientationFrame frame, const ElementView& e) {
  double dets[kMaxCorners], norms[kMaxCorners];
  const int n = corner_jacobians(mesh, frame, e, dets, norms);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (int c = 0; c < n; ++c) {
    const double d = dets[c], f = norms[c];
    if (!(d > 0)) return kInfinity;
    switch (e.type) {
      case ElementType::Tetrahedron: sum += f / (12.0 * std::cbrt(0.25 * d * d)); break;
      case ElementType::Triangle: sum += f / (2.0 * std::sqrt(3.0) * d); break;
      case ElementType::Quadrilateral: sum += f / (2.0 * d); break;
      case ElementType::Hexahedron: sum += f / (3.0 * std::cbrt(d * d)); break;
      case ElementType::Edge: break;
    }
  }
  return n > 0 ? sum / n : kInfinity;
}

bool is_valid(const Mesh& mesh, OrientationFrame frame, const ElementView& e) {
  const Index* v = e.nodes;
  auto surface_corner = [&](Index o, Index a, Index b) {
    const double* po = mesh.point(o);
    const double lifted[3] = {po[0] + e.normal[0], po[1] + e.normal[1], po[2] + e.normal[2]};
    return orient3d(po, mesh.point(a), mesh.point(b), lifted) == Sign::Positive;
  };
  auto planar_corner = [&](Index o, Index a, Index b) {
    if (frame == OrientationFrame::Plane)
      return orient2d(mesh.point(o), mesh.point(a), mesh.point(b)) == Sign::Positive;
    return surface_corner(o, a, b);
  };
  switch (e.type) {
    case ElementType::Tetrahedron:
      return orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) == Sign::Positive;
    case ElementType::Triangle: return planar_corner(v[0], v[1], v[2]);
    case ElementType::Quadrilateral:
      for (int c = 0; c < 4; ++c)
        if (!planar_corner(v[c], v[(c + 1) % 4], v[(c + 3) % 4])) return false;
      return true;
    case ElementType::Hexahedron:
      for (const auto& k : kHexCorners)
        if (orient3d(mesh.point(v[k[0]]), mesh.point(v[k[1]]), mesh.point(v[k[2]]), mesh.point(v[k[3]])) !=
            Sign::Positive)
          return false;
      return true;
    case ElementType::Edge: break;
  }
  return false;
}

}  // namespace pam::smooth
