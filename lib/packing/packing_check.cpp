#include "packing/packing_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "coarsen/collapse_candidates.h"
#include "mesh/topology.h"
#include "simplex/simplex_geometry.h"
#include "size/size_field.h"

namespace pam::packing {

namespace {

// What the gap test needs of one simplex: its circumradius and the two
// parts of its threshold.
struct Witness {
  double radius = 0;
  double largest_half = 0;  // max gns(p) / 2
  double mean_half = 0;     // mean gns / 2
};

double ratio_of(const Witness& w, double beta) {
  const double threshold = w.largest_half + beta * w.mean_half;
  return threshold > 0 ? w.radius / threshold : std::numeric_limits<double>::infinity();
}

Witness triangle_witness(const Vec3& a, const Vec3& b, const Vec3& c, double ga, double gb, double gc) {
  const Vec3 centre = simplex::triangle_circumcenter(a, b, c);
  Witness w;
  w.radius = std::isfinite(centre[0]) ? distance(centre, a) : std::numeric_limits<double>::infinity();
  w.largest_half = 0.5 * std::max({ga, gb, gc});
  w.mean_half = (ga + gb + gc) / 6.0;
  return w;
}

Witness tet_witness(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const double g[4]) {
  const Vec3 centre = simplex::tet_circumcenter(a.data(), b.data(), c.data(), d.data());
  Witness w;
  w.radius = std::isfinite(centre[0]) ? distance(centre, a) : std::numeric_limits<double>::infinity();
  w.largest_half = 0.5 * std::max({g[0], g[1], g[2], g[3]});
  w.mean_half = (g[0] + g[1] + g[2] + g[3]) / 8.0;
  return w;
}

Vec3 vec(const Mesh& m, Index n) {
  const double* p = m.point(n);
  return {p[0], p[1], p[2]};
}

}  // namespace

double triangle_gap_ratio(const Vec3& a, const Vec3& b, const Vec3& c, double ga, double gb, double gc, double beta) {
  return ratio_of(triangle_witness(a, b, c, ga, gb, gc), beta);
}

double tet_gap_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const double g[4], double beta) {
  return ratio_of(tet_witness(a, b, c, d, g), beta);
}

PackingCheck check_packing(const Mesh& mesh, std::span<const double> gns, const PackingBounds& bounds,
                           const Mesh* original, std::span<const Index> to_original) {
  PackingCheck out;
  const ElementSet top = top_elements(mesh);
  for (Index e = 0; e < top.size(); ++e) {
    const ElementType type = top.type(e);
    if (type != ElementType::Triangle && type != ElementType::Tetrahedron) continue;
    const Index* v = top.nodes(e);
    auto g = [&](int k) { return gns[static_cast<std::size_t>(v[k])]; };
    Witness w;
    if (type == ElementType::Triangle) {
      w = triangle_witness(vec(mesh, v[0]), vec(mesh, v[1]), vec(mesh, v[2]), g(0), g(1), g(2));
    } else {
      const double gs[4] = {g(0), g(1), g(2), g(3)};
      w = tet_witness(vec(mesh, v[0]), vec(mesh, v[1]), vec(mesh, v[2]), vec(mesh, v[3]), gs);
    }
    ++out.simplices;
    const double r = ratio_of(w, bounds.beta);
    out.worst_gap = std::max(out.worst_gap, r);
    if (r > 1) ++out.gaps;
    if (w.mean_half > 0) out.beta_reached = std::max(out.beta_reached, (w.radius - w.largest_half) / w.mean_half);
  }

  const Edges edges = unique_edges(top, static_cast<Index>(mesh.node_count()));
  sizing::SizeField size(std::vector<double>(gns.begin(), gns.end()));
  const coarsen::EdgeTargets targets =
      original ? coarsen::EdgeTargets(size, bounds.overlap, *original,
                                      std::vector<Index>(to_original.begin(), to_original.end()))
               : coarsen::EdgeTargets(size, bounds.overlap);
  out.worst_overlap = edges.size() > 0 ? std::numeric_limits<double>::infinity() : 0;
  for (Index k = 0; k < edges.size(); ++k) {
    const Index a = edges.ev2v[2 * static_cast<std::size_t>(k)], b = edges.ev2v[2 * static_cast<std::size_t>(k) + 1];
    const double length = distance(vec(mesh, a), vec(mesh, b));
    ++out.edges;
    out.worst_overlap = std::min(out.worst_overlap, targets.ratio(length, a, b) / bounds.overlap);
    if (targets.is_short(length, a, b)) ++out.overlaps;
  }
  return out;
}

}  // namespace pam::packing
