#pragma once
// Meshes and checks shared by the tests of the stages that edit simplices
// (refine, coarsen, packing): a box tet grid with its interior nodes
// displaced (fixed seed) or stretched, and the invariants of ARCHITECTURE §5
// checked independently of the stages (orientation by exact orient2d and
// orient3d, conformity from lib/mesh/topology, volumes per ref).

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "geom/predicates.h"
#include "mesh/generated_meshes_test_support.h"
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "quality/simplex_metrics.h"

namespace pam::test {

// Interior nodes (not on the box boundary) moved by up to `amplitude` * h in
// each coordinate, deterministic for a seed.
inline Mesh displaced_box(int n, double amplitude, unsigned seed) {
  Mesh m = tet_grid(n, n, n);
  std::mt19937 rng(seed);
  for (Index v = 0; v < static_cast<Index>(m.node_count()); ++v) {
    double* p = m.point(v);
    bool interior = true;
    for (int k = 0; k < 3; ++k) interior = interior && p[k] > 0.5 && p[k] < n - 0.5;
    if (!interior) continue;
    for (int k = 0; k < 3; ++k) p[k] += amplitude * (static_cast<double>(rng()) / 4294967296.0 * 2.0 - 1.0);
  }
  return m;
}

inline void scale_x(Mesh& m, double s) {
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v] *= s;
}

inline std::size_t count_over(const Mesh& m, double bound) {
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  std::size_t bad = 0;
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    if (tet_metrics(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])).radius_edge > bound) ++bad;
  }
  return bad;
}

inline std::size_t count_not_positive(const Mesh& m) {
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  std::size_t bad = 0;
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    if (orient3d(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])) != Sign::Positive) ++bad;
  }
  return bad;
}

// Planar triangles not counter-clockwise (exact orient2d).
inline std::size_t count_not_counter_clockwise(const Mesh& m) {
  const ElementBlock& t = m.block(ElementType::Triangle);
  std::size_t bad = 0;
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    if (orient2d(m.point(v[0]), m.point(v[1]), m.point(v[2])) != Sign::Positive) ++bad;
  }
  return bad;
}

inline std::map<Ref, long double> region_volumes(const Mesh& m) {
  std::map<Ref, long double> vol;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    vol[t.refs[e]] += tet_metrics(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])).volume;
  }
  return vol;
}

// Every tet face shared by at most two tets; the faces with one tet are
// exactly the triangles of the mesh, each triangle's ref among `refs`.
inline void expect_conforming_with_boundary(const Mesh& m) {
  const ElementSet tets(m, {ElementType::Tetrahedron});
  const Faces faces = unique_faces(tets, static_cast<Index>(m.node_count()));
  std::set<std::array<Index, 3>> boundary;
  for (Index f = 0; f < faces.size(); ++f) {
    ASSERT_LE(faces.faces2elems.row_size(f), 2) << "non-manifold face " << f;
    if (faces.is_boundary(f)) {
      std::array<Index, 3> k{faces.nodes(f)[0], faces.nodes(f)[1], faces.nodes(f)[2]};
      std::sort(k.begin(), k.end());
      boundary.insert(k);
    }
  }
  std::set<std::array<Index, 3>> tris;
  const ElementBlock& tb = m.block(ElementType::Triangle);
  for (std::size_t e = 0; e < tb.size(); ++e) {
    std::array<Index, 3> k{tb.element(e)[0], tb.element(e)[1], tb.element(e)[2]};
    std::sort(k.begin(), k.end());
    tris.insert(k);
  }
  EXPECT_EQ(boundary, tris);
}

// Boundary triangles face outward: the tet under each has its fourth node
// on the inner side.
inline std::size_t count_inward_triangles(const Mesh& m) {
  const ElementSet tets(m, {ElementType::Tetrahedron});
  const Faces faces = unique_faces(tets, static_cast<Index>(m.node_count()));
  std::map<std::array<Index, 3>, Index> face_tet;
  for (Index f = 0; f < faces.size(); ++f) {
    if (!faces.is_boundary(f)) continue;
    std::array<Index, 3> k{faces.nodes(f)[0], faces.nodes(f)[1], faces.nodes(f)[2]};
    std::sort(k.begin(), k.end());
    face_tet[k] = faces.faces2elems.row(f)[0];
  }
  std::size_t wrong = 0;
  const ElementBlock& tb = m.block(ElementType::Triangle);
  const ElementBlock& tt = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const Index* v = tb.element(e);
    std::array<Index, 3> k{v[0], v[1], v[2]};
    std::sort(k.begin(), k.end());
    auto it = face_tet.find(k);
    if (it == face_tet.end()) continue;
    const Index* t = tt.element(it->second);
    Index apex = kNoIndex;
    for (int i = 0; i < 4; ++i)
      if (t[i] != v[0] && t[i] != v[1] && t[i] != v[2]) apex = t[i];
    if (orient3d(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(apex)) != Sign::Negative) ++wrong;
  }
  return wrong;
}

// The worst of each reported tet figure over a mesh.
struct Worst {
  double radius_edge = 0, min_dihedral = 180, max_dihedral = 0, mean_ratio = 1;
};

inline Worst worst_of(const Mesh& m) {
  Worst w;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    const TetMetrics q = tet_metrics(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3]));
    w.radius_edge = std::max(w.radius_edge, q.radius_edge);
    w.min_dihedral = std::min(w.min_dihedral, q.min_dihedral);
    w.max_dihedral = std::max(w.max_dihedral, q.max_dihedral);
    w.mean_ratio = std::min(w.mean_ratio, q.mean_ratio);
  }
  return w;
}

// A displaced box stretched 2x: plain circumcentre refinement leaves it with
// slivers far below the input's worst tet.
inline Mesh stretched_displaced_box() {
  Mesh m = displaced_box(6, 0.2, 3);
  scale_x(m, 2.0);
  return m;
}

inline void expect_no_figure_worse(const Mesh& in, const Mesh& out) {
  const Worst a = worst_of(in), b = worst_of(out);
  EXPECT_GE(b.min_dihedral, a.min_dihedral);
  EXPECT_LE(b.max_dihedral, a.max_dihedral);
  EXPECT_GE(b.mean_ratio, a.mean_ratio);
  EXPECT_LE(b.radius_edge, a.radius_edge);
}

}  // namespace pam::test
