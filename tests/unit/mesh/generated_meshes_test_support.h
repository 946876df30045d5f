#pragma once
// Structured meshes of a box (3D) or a rectangle (2D) with a full model on
// them, for tests: tet grids (six Kuhn tets per cube, conforming), hex grids,
// planar triangle and quad grids. Header-only so the tests/unit glob (which
// picks up *_test.cpp only) need not change.
//
// The model of a box: volume ref 1; boundary faces x-, x+, y-, y+, z-, z+ with
// refs 1..6, oriented outward; the twelve box edges as edge elements with refs
// 1..12; the eight corners with node refs 1..8. A rectangle: face ref 1, sides
// x-, x+, y-, y+ with edge refs 1..4 (counter-clockwise), corners refs 1..4.

#include <algorithm>
#include <array>
#include <numeric>
#include <random>
#include <vector>

#include "mesh/mesh.h"

namespace pam::test {

struct GridModel {
  bool boundary = true;  // boundary triangles/quads (3D) or edges (2D) with refs
  bool edges = true;     // edge elements on the box edges (3D only)
  bool corners = true;   // corners with node refs
  double h = 1.0;        // cell size
};

namespace detail {

struct Lattice {
  int n[3];
  Index node(int i, int j, int k) const { return i + (n[0] + 1) * (j + (n[1] + 1) * k); }
  Index node(const std::array<int, 3>& p) const { return node(p[0], p[1], p[2]); }
};

inline Mesh lattice_nodes(const Lattice& l, int dims, double h) {
  Mesh m;
  m.dimension = dims;
  for (int k = 0; k <= (dims == 3 ? l.n[2] : 0); ++k)
    for (int j = 0; j <= l.n[1]; ++j)
      for (int i = 0; i <= l.n[0]; ++i) m.add_node(i * h, j * h, k * h);
  return m;
}

// Boundary squares of the box, each as (a, a+u, a+u+v, a+v), oriented
// outward; the Kuhn diagonal is a -> a+u+v.
template <class Emit>
void box_boundary_squares(const Lattice& l, Emit emit) {
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const Ref ref = 2 * axis + side + 1;
      for (int b = 0; b < l.n[v]; ++b)
        for (int a = 0; a < l.n[u]; ++a) {
          std::array<int, 3> p{};
          p[axis] = side ? l.n[axis] : 0;
          p[u] = a;
          p[v] = b;
          std::array<int, 3> pu = p, puv = p, pv = p;
          pu[u] += 1;
          puv[u] += 1;
          puv[v] += 1;
          pv[v] += 1;
          std::array<Index, 4> q{l.node(p), l.node(pu), l.node(puv), l.node(pv)};
          // e_u x e_v = e_axis: counter-clockwise is outward on the + side only.
          if (!side) std::swap(q[1], q[3]);
          emit(q, ref);
        }
    }
  }
}

inline void add_box_edges_and_corners(Mesh& m, const Lattice& l, const GridModel& g) {
  if (g.edges) {
    // Edge ref 1 + 4 * axis + (which of the four parallel box edges).
    Ref ref = 1;
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int sv = 0; sv < 2; ++sv)
        for (int su = 0; su < 2; ++su, ++ref)
          for (int t = 0; t < l.n[axis]; ++t) {
            std::array<int, 3> p{};
            p[u] = su ? l.n[u] : 0;
            p[v] = sv ? l.n[v] : 0;
            p[axis] = t;
            std::array<int, 3> q = p;
            q[axis] += 1;
            const Index e[2] = {l.node(p), l.node(q)};
            m.block(ElementType::Edge).add(e, ref);
          }
    }
  }
  if (g.corners) {
    Ref ref = 1;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i, ++ref) {
          const Index c = l.node(i * l.n[0], j * l.n[1], k * l.n[2]);
          m.corners.push_back(c);
          m.node_refs[c] = ref;
        }
  }
}

inline void add_rectangle_model(Mesh& m, const Lattice& l, const GridModel& g) {
  const int nx = l.n[0], ny = l.n[1];
  if (g.boundary) {
    ElementBlock& edges = m.block(ElementType::Edge);
    for (int j = ny; j > 0; --j) {  // x-, downwards
      const Index e[2] = {l.node(0, j, 0), l.node(0, j - 1, 0)};
      edges.add(e, 1);
    }
    for (int j = 0; j < ny; ++j) {  // x+, upwards
      const Index e[2] = {l.node(nx, j, 0), l.node(nx, j + 1, 0)};
      edges.add(e, 2);
    }
    for (int i = 0; i < nx; ++i) {  // y-, rightwards
      const Index e[2] = {l.node(i, 0, 0), l.node(i + 1, 0, 0)};
      edges.add(e, 3);
    }
    for (int i = nx; i > 0; --i) {  // y+, leftwards
      const Index e[2] = {l.node(i, ny, 0), l.node(i - 1, ny, 0)};
      edges.add(e, 4);
    }
  }
  if (g.corners) {
    Ref ref = 1;
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i, ++ref) {
        const Index c = l.node(i * nx, j * ny, 0);
        m.corners.push_back(c);
        m.node_refs[c] = ref;
      }
  }
}

}  // namespace detail

// nx * ny * nz cubes, six positively oriented tets each.
inline Mesh tet_grid(int nx, int ny, int nz, const GridModel& g = {}) {
  const detail::Lattice l{{nx, ny, nz}};
  Mesh m = detail::lattice_nodes(l, 3, g.h);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int p = 0; p < 6; ++p) {
          // Kuhn simplex: walk from the low corner to the high one, one axis
          // at a time; its orientation is the permutation's parity.
          std::array<int, 3> c{i, j, k};
          Index t[4];
          t[0] = l.node(c);
          for (int s = 0; s < 3; ++s) {
            c[perms[p][s]] += 1;
            t[s + 1] = l.node(c);
          }
          if (p >= 3) std::swap(t[1], t[2]);
          tets.add(t, 1);
        }
  if (g.boundary)
    detail::box_boundary_squares(l, [&](const std::array<Index, 4>& q, Ref ref) {
      const Index a[3] = {q[0], q[1], q[2]}, b[3] = {q[0], q[2], q[3]};
      m.block(ElementType::Triangle).add(a, ref);
      m.block(ElementType::Triangle).add(b, ref);
    });
  detail::add_box_edges_and_corners(m, l, g);
  return m;
}

// nx * ny * nz positively oriented hexes (VTK order).
inline Mesh hex_grid(int nx, int ny, int nz, const GridModel& g = {}) {
  const detail::Lattice l{{nx, ny, nz}};
  Mesh m = detail::lattice_nodes(l, 3, g.h);
  ElementBlock& hexes = m.block(ElementType::Hexahedron);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Index h[8] = {l.node(i, j, k),         l.node(i + 1, j, k),     l.node(i + 1, j + 1, k),
                            l.node(i, j + 1, k),     l.node(i, j, k + 1),     l.node(i + 1, j, k + 1),
                            l.node(i + 1, j + 1, k + 1), l.node(i, j + 1, k + 1)};
        hexes.add(h, 1);
      }
  if (g.boundary)
    detail::box_boundary_squares(
        l, [&](const std::array<Index, 4>& q, Ref ref) { m.block(ElementType::Quadrilateral).add(q.data(), ref); });
  detail::add_box_edges_and_corners(m, l, g);
  return m;
}

// Planar (dimension 2) nx * ny squares, two counter-clockwise triangles each.
inline Mesh triangle_grid(int nx, int ny, const GridModel& g = {}) {
  const detail::Lattice l{{nx, ny, 0}};
  Mesh m = detail::lattice_nodes(l, 2, g.h);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Index a = l.node(i, j, 0), b = l.node(i + 1, j, 0), c = l.node(i + 1, j + 1, 0),
                  d = l.node(i, j + 1, 0);
      const Index t1[3] = {a, b, c}, t2[3] = {a, c, d};
      m.block(ElementType::Triangle).add(t1, 1);
      m.block(ElementType::Triangle).add(t2, 1);
    }
  detail::add_rectangle_model(m, l, g);
  return m;
}

// Planar (dimension 2) nx * ny counter-clockwise quads.
inline Mesh quad_grid(int nx, int ny, const GridModel& g = {}) {
  const detail::Lattice l{{nx, ny, 0}};
  Mesh m = detail::lattice_nodes(l, 2, g.h);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Index q[4] = {l.node(i, j, 0), l.node(i + 1, j, 0), l.node(i + 1, j + 1, 0), l.node(i, j + 1, 0)};
      m.block(ElementType::Quadrilateral).add(q, 1);
    }
  detail::add_rectangle_model(m, l, g);
  return m;
}

// The same mesh with its nodes renumbered and the elements of every block
// shuffled (fixed seed): topology and validation results must not depend on
// numbering. Corners follow their nodes; ridges are dropped.
inline Mesh shuffled(const Mesh& in, unsigned seed = 7) {
  std::mt19937 rng(seed);
  const Index n = static_cast<Index>(in.node_count());
  std::vector<Index> old2new(n);
  std::iota(old2new.begin(), old2new.end(), 0);
  std::shuffle(old2new.begin(), old2new.end(), rng);
  Mesh out;
  out.dimension = in.dimension;
  out.coords.resize(in.coords.size());
  out.node_refs.resize(in.node_refs.size());
  for (Index v = 0; v < n; ++v) {
    std::copy(in.point(v), in.point(v) + 3, out.point(old2new[v]));
    out.node_refs[old2new[v]] = in.node_refs[v];
  }
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& b = in.block(t);
    std::vector<std::size_t> order(b.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t e : order) {
      std::vector<Index> v(b.element(e), b.element(e) + b.stride());
      for (Index& x : v) x = old2new[x];
      out.block(t).add(v.data(), b.refs[e]);
    }
  }
  for (Index c : in.corners) out.corners.push_back(old2new[c]);
  return out;
}

}  // namespace pam::test
