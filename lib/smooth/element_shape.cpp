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

namespace {

// One corner's determinant d and squared norm f, and their gradients with
// respect to the node at local index `local`: the corner is its origin o
// and the ends of its edges e_i = p[a_i] - o (two in a plane, three in a
// volume). A node that is not in the corner contributes nothing.
struct CornerGradient {
  double d = 0, f = 0;
  Vec3 dd{0, 0, 0}, df{0, 0, 0};
};

Vec3 flat(OrientationFrame frame, const Vec3& v) {
  return frame == OrientationFrame::Plane ? Vec3{v[0], v[1], 0} : v;
}

CornerGradient corner_gradient(OrientationFrame frame, const Vec3* p, int o, const int* a, int edges, int local,
                               const Vec3& normal) {
  CornerGradient g;
  Vec3 e[3];
  for (int i = 0; i < edges; ++i) e[i] = flat(frame, p[a[i]] - p[o]);
  Vec3 dd_end[3];
  if (edges == 3) {
    g.d = det3(e[0], e[1], e[2]);
    dd_end[0] = cross(e[1], e[2]);
    dd_end[1] = cross(e[2], e[0]);
    dd_end[2] = cross(e[0], e[1]);
  } else {
    const Vec3 n = frame == OrientationFrame::Plane ? Vec3{0, 0, 1} : normal;
    g.d = planar_det(frame, e[0], e[1], normal);
    dd_end[0] = cross(e[1], n);
    dd_end[1] = cross(n, e[0]);
  }
  for (int i = 0; i < edges; ++i) {
    g.f += squared_norm(e[i]);
    if (a[i] == local) {
      g.dd = g.dd + dd_end[i];
      g.df = g.df + 2.0 * e[i];
    }
    if (o == local) {
      g.dd = g.dd - dd_end[i];
      g.df = g.df - 2.0 * e[i];
    }
  }
  return g;
}

}  // namespace

bool inverse_mean_ratio_gradient(const Mesh& mesh, OrientationFrame frame, const ElementView& e, int local,
                                 double* value, Vec3* gradient) {
  Vec3 p[kMaxCorners];
  const int n = nodes_per_element(e.type);
  for (int i = 0; i < n; ++i) p[i] = at(mesh, e.nodes[i]);
  switch (e.type) {
    case ElementType::Tetrahedron:
    case ElementType::Triangle: {
      // The whole simplex is one corner at node 0; its "norm" is the sum of
      // all squared edge lengths, not only those at the corner.
      static constexpr int kEnds[3] = {1, 2, 3};
      const bool tet = e.type == ElementType::Tetrahedron;
      const CornerGradient c = corner_gradient(frame, p, 0, kEnds, tet ? 3 : 2, local, e.normal);
      if (!(c.d > 0)) return false;
      const OrientationFrame edge_frame = tet ? OrientationFrame::Volume : frame;
      const double f = sum_squared_edges(edge_frame, p, n);
      Vec3 df{0, 0, 0};
      for (int j = 0; j < n; ++j)
        if (j != local) df = df + 2.0 * flat(edge_frame, p[local] - p[j]);
      // eta = f / (12 (d^2/4)^(1/3)) for a tet, f / (2 sqrt(3) d) for a triangle.
      const double eta = tet ? f / (12.0 * std::cbrt(0.25 * c.d * c.d)) : f / (2.0 * std::sqrt(3.0) * c.d);
      const double d_power = tet ? 2.0 / 3.0 : 1.0;
      *value = eta;
      *gradient = eta * ((1.0 / f) * df - (d_power / c.d) * c.dd);
      return true;
    }
    case ElementType::Quadrilateral:
    case ElementType::Hexahedron: {
      const bool hex = e.type == ElementType::Hexahedron;
      const int corners = hex ? 8 : 4;
      double sum = 0;
      Vec3 grad{0, 0, 0};
      for (int k = 0; k < corners; ++k) {
        int o = 0, a[3] = {0, 0, 0};
        if (hex) {
          o = kHexCorners[k][0];
          for (int i = 0; i < 3; ++i) a[i] = kHexCorners[k][i + 1];
        } else {
          o = k;
          a[0] = (k + 1) % 4;
          a[1] = (k + 3) % 4;
        }
        const CornerGradient c = corner_gradient(frame, p, o, a, hex ? 3 : 2, local, e.normal);
        if (!(c.d > 0)) return false;
        // eta_c = f / (3 d^(2/3)) at a hex corner, f / (2 d) at a quad corner.
        const double eta = hex ? c.f / (3.0 * std::cbrt(c.d * c.d)) : c.f / (2.0 * c.d);
        const double d_power = hex ? 2.0 / 3.0 : 1.0;
        sum += eta;
        if (c.f > 0) grad = grad + eta * ((1.0 / c.f) * c.df - (d_power / c.d) * c.dd);
      }
      *value = sum / corners;
      *gradient = (1.0 / corners) * grad;
      return true;
    }
    case ElementType::Edge: break;
  }
  return false;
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
