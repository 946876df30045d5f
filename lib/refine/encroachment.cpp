#include "refine/encroachment.h"

#include <algorithm>

#include "core/loop_check.h"

namespace pam::refine {

using simplex::Point;
using simplex::SurfaceTriangle;
using simplex::TetComplex;
using simplex::dist2;
using simplex::edge_key;
using simplex::inside_diametral_ball;
using simplex::inside_equatorial_sphere;
using simplex::triangle_barycentric;
using simplex::triangle_circumcenter;

namespace {

bool contains(std::span<const Index> list, Index x) { return std::find(list.begin(), list.end(), x) != list.end(); }

}  // namespace

Index surface_neighbor(const TetComplex& c, Index tri, int k) {
  const SurfaceTriangle& s = c.triangles[tri];
  const Index a = s.nodes[k], b = s.nodes[(k + 1) % 3];
  std::vector<Index> star;
  c.edge_star(a, b, s.tet, false, star);
  for (Index t : star) {
    const int ia = c.slot_of(t, a), ib = c.slot_of(t, b);
    for (int m = 0; m < 4; ++m) {
      if (m == ia || m == ib) continue;
      const Index other = c.face_triangle(t, m);
      if (other != kNoIndex && other != tri) return other;
    }
  }
  return kNoIndex;
}

SurfaceLocation locate_on_surface(const TetComplex& c, Index tri, const double* p) {
  SurfaceLocation r;
  Index cur = tri;
  // Each step is a function of the triangle it stands on alone, so a walk
  // that comes back to a triangle goes round the same loop until the step
  // limit and finds nothing: it stops there instead. On a curved face the
  // plane projections can send a walk back and forth for ever.
  LoopCheck<Index> loop;
  for (int step = 0; step < 1000; ++step) {
    if (loop.repeats(cur)) break;
    const SurfaceTriangle& s = c.triangles[cur];
    const auto l = triangle_barycentric(c.point(s.nodes[0]), c.point(s.nodes[1]), c.point(s.nodes[2]), p);
    int worst = 0;
    for (int i = 1; i < 3; ++i)
      if (l[i] < l[worst]) worst = i;
    if (l[worst] >= -1e-12) {
      r.triangle = cur;
      return r;
    }
    const int side = (worst + 1) % 3;
    const Index a = s.nodes[side], b = s.nodes[(side + 1) % 3];
    if (c.edge_constrained(a, b)) {
      r.edge = c.edge_index.at(edge_key(a, b));
      r.edge_tet = s.tet;
      return r;
    }
    const Index next = surface_neighbor(c, cur, side);
    if (next == kNoIndex || c.triangles[next].ref != s.ref) break;
    cur = next;
  }
  return r;
}

std::vector<Index> surface_cavity(const TetComplex& c, std::span<const Index> seeds, const double* p) {
  std::vector<Index> out(seeds.begin(), seeds.end());
  for (std::size_t q = 0; q < out.size(); ++q) {
    const Index tri = out[q];
    const SurfaceTriangle& s = c.triangles[tri];
    for (int k = 0; k < 3; ++k) {
      if (c.edge_constrained(s.nodes[k], s.nodes[(k + 1) % 3])) continue;
      const Index n = surface_neighbor(c, tri, k);
      if (n == kNoIndex || contains(out, n) || c.triangles[n].ref != s.ref) continue;
      const SurfaceTriangle& o = c.triangles[n];
      // Cocircular neighbours join too (the slack), or a point on their
      // shared side would leave a flat triangle behind.
      const Point cc = triangle_circumcenter(c.point(o.nodes[0]), c.point(o.nodes[1]), c.point(o.nodes[2]));
      if (dist2(cc.data(), p) <= dist2(cc.data(), c.point(o.nodes[0])) * (1.0 + 1e-9)) out.push_back(n);
    }
  }
  return out;
}

Index encroached_edge(const TetComplex& c, std::span<const Index> triangles, const double* p) {
  for (Index tri : triangles) {
    const SurfaceTriangle& s = c.triangles[tri];
    for (int k = 0; k < 3; ++k) {
      const Index a = s.nodes[k], b = s.nodes[(k + 1) % 3];
      auto it = c.edge_index.find(edge_key(a, b));
      if (it != c.edge_index.end() && inside_diametral_ball(c.point(a), c.point(b), p)) return it->second;
    }
  }
  return kNoIndex;
}

std::vector<Index> cavity_triangles(const TetComplex& c, std::span<const Index> cavity) {
  std::vector<Index> out;
  for (Index t : cavity)
    for (int k = 0; k < 4; ++k) {
      const Index tri = c.face_triangle(t, k);
      if (tri != kNoIndex && !contains(out, tri)) out.push_back(tri);
    }
  return out;
}

Index encroached_triangle(const TetComplex& c, std::span<const Index> triangles, const double* p) {
  for (Index tri : triangles) {
    const SurfaceTriangle& s = c.triangles[tri];
    if (inside_equatorial_sphere(c.point(s.nodes[0]), c.point(s.nodes[1]), c.point(s.nodes[2]), p)) return tri;
  }
  return kNoIndex;
}

Index tet_with_edge(const TetComplex& c, Index a, Index b) {
  const Index start = c.node_tet[a];
  if (start == kNoIndex || !c.alive(start)) return kNoIndex;
  std::vector<Index> star{start};
  for (std::size_t q = 0; q < star.size(); ++q) {
    const Index t = star[q];
    if (c.slot_of(t, b) >= 0) return t;
    const int ia = c.slot_of(t, a);
    for (int k = 0; k < 4; ++k) {
      if (k == ia) continue;
      const Index n = c.neighbor(t, k);
      if (n != kNoIndex && std::find(star.begin(), star.end(), n) == star.end()) star.push_back(n);
    }
  }
  return kNoIndex;
}

}  // namespace pam::refine
