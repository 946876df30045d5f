#pragma once
// Structured grids and analytic constraints for the smoothing tests: unit
// cube grids of tets and hexes, unit square grids of triangles and quads, a
// disk, an octahedral sphere, and the constraints of a box (corners fixed,
// edges on lines, faces on planes), a circle and a sphere.

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "geom/vec3.h"
#include "mesh/mesh.h"
#include "model/design_model.h"
#include "smooth/element_shape.h"
#include "smooth/node_constraints.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth::testing {

inline Index grid_node(int n, int i, int j, int k = 0) { return static_cast<Index>((k * (n + 1) + j) * (n + 1) + i); }

inline Mesh square_grid(int n, ElementType type) {
  Mesh m;
  m.dimension = 2;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.add_node(double(i) / n, double(j) / n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Index a = grid_node(n, i, j), b = grid_node(n, i + 1, j), c = grid_node(n, i + 1, j + 1),
                  d = grid_node(n, i, j + 1);
      if (type == ElementType::Quadrilateral) {
        const Index q[4] = {a, b, c, d};
        m.block(type).add(q, 1);
      } else {
        const Index t1[3] = {a, b, c}, t2[3] = {a, c, d};
        m.block(ElementType::Triangle).add(t1, 1);
        m.block(ElementType::Triangle).add(t2, 1);
      }
    }
  return m;
}

inline Mesh cube_grid(int n, ElementType type) {
  Mesh m;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.add_node(double(i) / n, double(j) / n, double(k) / n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Index c[8];
        for (int b = 0; b < 8; ++b) c[b] = grid_node(n, i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
        if (type == ElementType::Hexahedron) {
          const Index h[8] = {c[0], c[1], c[3], c[2], c[4], c[5], c[7], c[6]};
          m.block(type).add(h, 1);
          continue;
        }
        // Kuhn's six tets along the monotone paths from corner 0 to corner 7:
        // conforming between neighbouring cubes.
        const int perms[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
        for (const auto& p : perms) {
          Index t[4] = {c[0], c[p[0]], c[p[0] | p[1]], c[7]};
          const Vec3 a = to_vec3(m.point(t[0]));
          if (det3(to_vec3(m.point(t[1])) - a, to_vec3(m.point(t[2])) - a, to_vec3(m.point(t[3])) - a) < 0)
            std::swap(t[1], t[2]);
          m.block(ElementType::Tetrahedron).add(t, 1);
        }
      }
  return m;
}

// The unit square grid mapped onto the unit disk (elliptical grid mapping):
// the square's boundary lands on the circle.
inline Mesh disk_grid(int n, ElementType type) {
  Mesh m = square_grid(n, type);
  for (std::size_t v = 0; v < m.node_count(); ++v) {
    double* p = m.point(static_cast<Index>(v));
    const double x = 2 * p[0] - 1, y = 2 * p[1] - 1;
    p[0] = x * std::sqrt(1 - y * y / 2);
    p[1] = y * std::sqrt(1 - x * x / 2);
  }
  return m;
}

// The octahedron's faces split into n*n triangles each, pushed onto the unit
// sphere, outward oriented.
inline Mesh sphere_mesh(int n) {
  Mesh m;
  std::map<std::array<long long, 3>, Index> ids;
  auto node = [&](const Vec3& p) {
    const std::array<long long, 3> key = {std::llround(p[0] * 1e9), std::llround(p[1] * 1e9), std::llround(p[2] * 1e9)};
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    const Vec3 q = normalized(p);
    return ids[key] = m.add_node(q[0], q[1], q[2]);
  };
  for (int face = 0; face < 8; ++face) {
    const double sx = (face & 1) ? -1 : 1, sy = (face & 2) ? -1 : 1, sz = (face & 4) ? -1 : 1;
    Vec3 a{sx, 0, 0}, b{0, sy, 0}, c{0, 0, sz};
    if (sx * sy * sz < 0) std::swap(b, c);  // keep every face outward
    auto at = [&](int i, int j) {  // i + j <= n
      return node((double(n - i - j) / n) * a + (double(i) / n) * b + (double(j) / n) * c);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i + j < n; ++i) {
        const Index t1[3] = {at(i, j), at(i + 1, j), at(i, j + 1)};
        m.block(ElementType::Triangle).add(t1, 1);
        if (i + j + 1 < n) {
          const Index t2[3] = {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          m.block(ElementType::Triangle).add(t2, 1);
        }
      }
  }
  return m;
}

// The unit square or cube as a model: corners fixed, nodes on its edges slide
// along lines, nodes on its faces slide on planes, the rest is free.
class BoxConstraints : public NodeConstraints {
 public:
  explicit BoxConstraints(const Mesh& mesh) : dimension_(mesh.dimension) {
    const double tol = 1e-12;
    on_.resize(mesh.node_count());
    for (std::size_t v = 0; v < mesh.node_count(); ++v)
      for (int a = 0; a < dimension_; ++a) {
        const double x = mesh.point(static_cast<Index>(v))[a];
        on_[v][a] = std::abs(x) < tol ? 0 : (std::abs(x - 1) < tol ? 1 : -1);
      }
  }
  int pinned_axes(Index n) const {
    int c = 0;
    for (int a = 0; a < dimension_; ++a) c += on_[n][a] >= 0;
    return c;
  }
  NodeMotion motion(Index n) const override {
    const int free_axes = dimension_ - pinned_axes(n);
    if (free_axes == 0) return NodeMotion::Fixed;
    if (pinned_axes(n) == 0) return NodeMotion::Free;
    if (free_axes == 1) return NodeMotion::Curve;
    return NodeMotion::Surface;
  }
  Vec3 project(Index n, const Vec3& p) const override {
    Vec3 q = p;
    for (int a = 0; a < dimension_; ++a)
      if (on_[n][a] >= 0) q[a] = on_[n][a];
    return q;
  }
  Vec3 direction(Index n, const Vec3& p) const override {
    Vec3 d{0, 0, 0};
    for (int a = 0; a < 3; ++a)
      if ((motion(n) == NodeMotion::Curve) == (a < dimension_ && on_[n][a] < 0)) d[a] = 1;
    return d;
  }
  // True when p satisfies node n's constraint exactly.
  bool holds(Index n, const double* p) const {
    for (int a = 0; a < dimension_; ++a)
      if (on_[n][a] >= 0 && p[a] != on_[n][a]) return false;
    return true;
  }

 private:
  int dimension_;
  std::vector<std::array<int, 3>> on_;  // per node and axis: 0 or 1 when on that wall, -1 otherwise
};

// Nodes within tol of the unit circle slide on it; the rest is free.
class CircleConstraints : public NodeConstraints {
 public:
  explicit CircleConstraints(const Mesh& mesh) {
    for (std::size_t v = 0; v < mesh.node_count(); ++v) {
      const double* p = mesh.point(static_cast<Index>(v));
      on_circle_.push_back(std::abs(std::hypot(p[0], p[1]) - 1) < 1e-12);
    }
  }
  NodeMotion motion(Index n) const override { return on_circle_[n] ? NodeMotion::Curve : NodeMotion::Free; }
  Vec3 project(Index, const Vec3& p) const override {
    const double r = std::hypot(p[0], p[1]);
    return {p[0] / r, p[1] / r, p[2]};
  }
  Vec3 direction(Index, const Vec3& p) const override { return normalized(Vec3{-p[1], p[0], 0}); }

 private:
  std::vector<bool> on_circle_;
};

// Every node on the unit sphere; the listed nodes fixed.
class SphereConstraints : public NodeConstraints {
 public:
  explicit SphereConstraints(std::vector<Index> fixed = {}) : fixed_(std::move(fixed)) {}
  NodeMotion motion(Index n) const override {
    for (Index f : fixed_)
      if (f == n) return NodeMotion::Fixed;
    return NodeMotion::Surface;
  }
  Vec3 project(Index, const Vec3& p) const override { return normalized(p); }
  Vec3 direction(Index, const Vec3& p) const override { return normalized(p); }

 private:
  std::vector<Index> fixed_;
};

// Moves every non-fixed node by a random displacement of up to `amplitude`
// (times the grid spacing h) within its constraint, node by node in index
// order, refusing any displacement that would invert an element, so the
// result is a valid but distorted mesh. Deterministic for a given seed.
inline void perturb(Mesh& mesh, const NodeConstraints& constraints, double h, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const SmoothingDomain domain(mesh, constraints);
  for (std::size_t v = 0; v < mesh.node_count(); ++v) {
    const Index n = static_cast<Index>(v);
    const double dx = u(rng), dy = u(rng), dz = u(rng);
    if (constraints.motion(n) == NodeMotion::Fixed) continue;
    const Vec3 old = to_vec3(mesh.point(n));
    Vec3 p = old + (amplitude * h) * Vec3{dx, dy, mesh.dimension == 2 ? 0.0 : dz};
    if (constraints.motion(n) != NodeMotion::Free) p = constraints.project(n, p);
    double* x = mesh.point(n);
    x[0] = p[0], x[1] = p[1], x[2] = p[2];
    std::size_t count = 0;
    const Index* elems = domain.elements_of(n, &count);
    for (std::size_t i = 0; i < count; ++i)
      if (!is_valid(mesh, domain.frame(), domain.view(mesh, elems[i]))) {
        x[0] = old[0], x[1] = old[1], x[2] = old[2];
        break;
      }
  }
}

inline double worst_mean_ratio(const Mesh& mesh, const SmoothingDomain& domain) {
  double worst = 2;
  for (std::size_t e = 0; e < domain.element_count(); ++e)
    worst = std::min(worst, mean_ratio(mesh, domain.frame(), domain.view(mesh, e)));
  return worst;
}

inline std::size_t inverted_count(const Mesh& mesh, const SmoothingDomain& domain) {
  std::size_t c = 0;
  for (std::size_t e = 0; e < domain.element_count(); ++e)
    c += !is_valid(mesh, domain.frame(), domain.view(mesh, e));
  return c;
}

// The unit square z = 0 as a design model: corners 1..4, edges 1..4 (edge 1
// along y = 0, edge 2 along x = 1, ...), face 1.
inline DesignModel unit_square_model() {
  Mesh g;
  g.dimension = 2;
  g.add_node(0, 0, 0, 1);
  g.add_node(1, 0, 0, 2);
  g.add_node(1, 1, 0, 3);
  g.add_node(0, 1, 0, 4);
  g.corners = {0, 1, 2, 3};
  for (Index i = 0; i < 4; ++i) {
    const Index e[2] = {i, static_cast<Index>((i + 1) % 4)};
    g.block(ElementType::Edge).add(e, i + 1);
  }
  const Index t1[3] = {0, 1, 2}, t2[3] = {0, 2, 3};
  g.block(ElementType::Triangle).add(t1, 1);
  g.block(ElementType::Triangle).add(t2, 1);
  return DesignModel::from_mesh(std::move(g), "square.mesh");
}

}  // namespace pam::smooth::testing
