#include "reassign/background_mesh.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <cmath>
#include <utility>

#include "core/error.h"

namespace pam {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

using Vb3 = CGAL::Triangulation_vertex_base_with_info_3<Index, K>;
using Tds3 = CGAL::Triangulation_data_structure_3<Vb3>;
using Delaunay3 = CGAL::Delaunay_triangulation_3<K, Tds3>;

using Vb2 = CGAL::Triangulation_vertex_base_with_info_2<Index, K>;
using Tds2 = CGAL::Triangulation_data_structure_2<Vb2>;
using Delaunay2 = CGAL::Delaunay_triangulation_2<K, Tds2>;

using P3 = std::array<double, 3>;

double det3(const P3& a, const P3& b, const P3& c, const P3& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

double det2(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Weights of p in the simplex `corners` (k + 1 of them); a flat simplex gives
// its nearest corner weight 1, so a rounding accident never yields NaN.
template <class Point, class Det>
std::array<double, 4> weights_in(const std::array<Point, 4>& corners, int count, const Point& p, Det det) {
  std::array<double, 4> w{0, 0, 0, 0};
  auto with = [&](int k) {
    std::array<Point, 4> c = corners;
    c[static_cast<std::size_t>(k)] = p;
    return c;
  };
  const double whole = det(corners[0], corners[1], corners[2], corners[3]);
  if (whole == 0 || !std::isfinite(whole)) {
    int nearest = 0;
    double best = INFINITY;
    for (int k = 0; k < count; ++k) {
      double d2 = 0;
      for (std::size_t i = 0; i < p.size(); ++i) d2 += (p[i] - corners[static_cast<std::size_t>(k)][i]) * (p[i] - corners[static_cast<std::size_t>(k)][i]);
      if (d2 < best) best = d2, nearest = k;
    }
    w[static_cast<std::size_t>(nearest)] = 1;
    return w;
  }
  double sum = 0;
  for (int k = 1; k < count; ++k) {
    const std::array<Point, 4> c = with(k);
    w[static_cast<std::size_t>(k)] = det(c[0], c[1], c[2], c[3]) / whole;
    sum += w[static_cast<std::size_t>(k)];
  }
  w[0] = 1 - sum;
  return w;
}

P3 point_of(const std::vector<double>& coords, Index n) {
  const std::size_t i = 3 * static_cast<std::size_t>(n);
  return {coords[i], coords[i + 1], coords[i + 2]};
}

}  // namespace

VolumeBackground volume_background(const std::vector<double>& coords, const std::vector<Index>& boundary_nodes,
                                   const std::vector<Index>& interior_nodes) {
  std::vector<std::pair<K::Point_3, Index>> points;
  points.reserve(boundary_nodes.size());
  for (Index n : boundary_nodes) {
    const P3 p = point_of(coords, n);
    points.emplace_back(K::Point_3(p[0], p[1], p[2]), n);
  }
  Delaunay3 dt(points.begin(), points.end());
  if (dt.dimension() < 3)
    throw_bad_input("cannot build the volume background mesh", "", 0,
                    "the " + std::to_string(boundary_nodes.size()) + " boundary nodes do not span a volume");

  VolumeBackground out;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    out.tets.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});

  // Each node is located by a walk from the cell of the node before it in
  // the given order, and where a node lies on a facet, edge or vertex of the
  // triangulation (a structured mesh, interior nodes in the planes of
  // boundary nodes), which of the cells around it the walk ends in, so its
  // weights to the last bit, depend on where the walk began. In the given
  // order (a mesher's insertion order) consecutive nodes lie far apart and
  // every walk crosses the volume; so the nodes are first located along a
  // Hilbert curve, which finds the one cell of every node strictly inside
  // one, and only the others are walked to again in the given order, each
  // from its predecessor's cell as before.
  std::vector<K::Point_3> queries;
  queries.reserve(interior_nodes.size());
  for (Index n : interior_nodes) {
    const P3 p = point_of(coords, n);
    queries.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<std::size_t> order(interior_nodes.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  using QueryMap = decltype(CGAL::make_property_map(queries));
  CGAL::hilbert_sort(order.begin(), order.end(),
                     CGAL::Spatial_sort_traits_adapter_3<K, QueryMap>(CGAL::make_property_map(queries)));
  const auto strictly_inside = [&](Delaunay3::Cell_handle c, const K::Point_3& q) {
    if (dt.is_infinite(c)) return false;
    for (int i = 0; i < 4; ++i) {
      std::array<const K::Point_3*, 4> corners;
      for (int j = 0; j < 4; ++j) corners[static_cast<std::size_t>(j)] = j == i ? &q : &c->vertex(j)->point();
      if (CGAL::orientation(*corners[0], *corners[1], *corners[2], *corners[3]) != CGAL::POSITIVE) return false;
    }
    return true;
  };
  std::vector<Delaunay3::Cell_handle> cells(interior_nodes.size());  // null: walk again
  Delaunay3::Cell_handle walk;
  for (std::size_t k : order) {
    walk = dt.locate(queries[k], walk);
    if (strictly_inside(walk, queries[k])) cells[k] = walk;
  }

  const auto det = [](const P3& a, const P3& b, const P3& c, const P3& d) { return det3(a, b, c, d); };
  Delaunay3::Cell_handle hint;
  out.placements.reserve(interior_nodes.size());
  for (std::size_t k = 0; k < interior_nodes.size(); ++k) {
    const Index n = interior_nodes[k];
    const P3 p = point_of(coords, n);
    Delaunay3::Cell_handle c = cells[k];
    if (c == Delaunay3::Cell_handle()) {
      c = dt.locate(queries[k], hint);
      if (dt.is_infinite(c)) c = c->neighbor(c->index(dt.infinite_vertex()));
    }
    hint = c;
    BarycentricPlacement placement;
    placement.node = n;
    std::array<P3, 4> corners;
    for (int v = 0; v < 4; ++v) {
      placement.of[static_cast<std::size_t>(v)] = c->vertex(v)->info();
      corners[static_cast<std::size_t>(v)] = point_of(coords, c->vertex(v)->info());
    }
    placement.weights = weights_in(corners, 4, p, det);
    out.placements.push_back(placement);
  }
  return out;
}

std::vector<BarycentricPlacement> triangle_background(const std::vector<std::array<double, 2>>& boundary_points,
                                                      const std::vector<Index>& boundary_nodes,
                                                      const std::vector<std::array<double, 2>>& interior_points,
                                                      const std::vector<Index>& interior_nodes) {
  using P2 = std::array<double, 2>;
  std::vector<std::pair<K::Point_2, Index>> points;
  points.reserve(boundary_nodes.size());
  for (std::size_t k = 0; k < boundary_nodes.size(); ++k)
    points.emplace_back(K::Point_2(boundary_points[k][0], boundary_points[k][1]), static_cast<Index>(k));
  Delaunay2 dt(points.begin(), points.end());
  if (dt.dimension() < 2)
    throw_bad_input("cannot build a face background mesh", "", 0,
                    "the " + std::to_string(boundary_nodes.size()) + " boundary nodes of the face are collinear");

  const auto det = [](const P2& a, const P2& b, const P2& c, const P2&) { return det2(a, b, c); };
  std::vector<BarycentricPlacement> out;
  out.reserve(interior_nodes.size());
  Delaunay2::Face_handle hint;
  for (std::size_t i = 0; i < interior_nodes.size(); ++i) {
    const P2& p = interior_points[i];
    Delaunay2::Face_handle f = dt.locate(K::Point_2(p[0], p[1]), hint);
    if (dt.is_infinite(f)) f = f->neighbor(f->index(dt.infinite_vertex()));
    hint = f;
    BarycentricPlacement placement;
    placement.node = interior_nodes[i];
    std::array<P2, 4> corners{};
    for (int k = 0; k < 3; ++k) {
      const Index local = f->vertex(k)->info();
      placement.of[static_cast<std::size_t>(k)] = boundary_nodes[static_cast<std::size_t>(local)];
      corners[static_cast<std::size_t>(k)] = boundary_points[static_cast<std::size_t>(local)];
    }
    placement.weights = weights_in(corners, 3, p, det);
    out.push_back(placement);
  }
  return out;
}

std::array<double, 3> placed_point(const BarycentricPlacement& p, const std::vector<double>& coords) {
  std::array<double, 3> x{0, 0, 0};
  for (std::size_t k = 0; k < 4; ++k) {
    if (p.of[k] == kNoIndex) continue;
    const std::size_t i = 3 * static_cast<std::size_t>(p.of[k]);
    for (std::size_t d = 0; d < 3; ++d) x[d] += p.weights[k] * coords[i + d];
  }
  return x;
}

}  // namespace pam
