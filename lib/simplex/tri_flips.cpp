#include "simplex/tri_flips.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>

#include "geom/predicates.h"
#include "quality/simplex_metrics.h"
#include "simplex/simplex_geometry.h"

namespace pam::simplex {

namespace {

// Relative slack of the surface test, so that four nearly cocircular nodes
// are not flipped back and forth by rounding.
constexpr double kAngleSlack = 1e-10;

Vec3 centroid(const TriComplex& c, const std::array<Index, 3>& t) {
  return (1.0 / 3.0) * (c.vec(t[0]) + c.vec(t[1]) + c.vec(t[2]));
}

Vec3 normal_of(const TriComplex& c, const std::array<Index, 3>& t) {
  return triangle_normal(c.vec(t[0]), c.vec(t[1]), c.vec(t[2]));
}

}  // namespace

bool violates_delaunay(const TriComplex& c, Index t, int k) {
  const TriFace& f = c.tri(t);
  const Index u = f.neighbours[k];
  if (u == kNoIndex || c.constrained(t, k)) return false;
  const auto s = c.side(t, k);
  const Index d = c.tri(u).nodes[c.side_of(u, s[0], s[1])];
  if (c.planar())
    return incircle(c.point(f.nodes[0]), c.point(f.nodes[1]), c.point(f.nodes[2]), c.point(d)) == Sign::Positive;
  const Index a = f.nodes[k];
  const double alpha = corner_angle(c.vec(a), c.vec(s[0]), c.vec(s[1]));
  const double beta = corner_angle(c.vec(d), c.vec(s[0]), c.vec(s[1]));
  return alpha + beta > std::numbers::pi * (1 + kAngleSlack);
}

bool keeps_orientation(const TriComplex& c, std::span<const std::array<Index, 3>> before,
                       std::span<const std::array<Index, 3>> after, Ref ref, const TriFlipContext& ctx) {
  if (c.planar()) {
    for (const auto& t : after)
      if (orient2d(c.point(t[0]), c.point(t[1]), c.point(t[2])) != Sign::Positive) return false;
    return true;
  }
  const double limit = std::cos(ctx.fold_angle * std::numbers::pi / 180.0);
  for (const auto& t : after)
    if (collinear3d(c.point(t[0]), c.point(t[1]), c.point(t[2]))) return false;
  if (!ctx.geometry || !ctx.geometry->has_face(ref)) {
    // No geometry but the mesh: every new triangle must face within the
    // fold angle of every triangle it replaces, so a crease of the discrete
    // surface (a ridge inside one face) is never cut.
    for (const auto& t : after) {
      const Vec3 n = normalized(normal_of(c, t));
      for (const auto& o : before)
        if (dot(n, normalized(normal_of(c, o))) < limit) return false;
    }
    return true;
  }
  // Each triangle is compared with the face's normal where it lies; the
  // geometry mesh's orientation may be opposite to ours, which the triangles
  // being replaced tell.
  double orientation = 0, worst_old = 1;
  std::vector<double> old_cos;
  for (const auto& t : before) {
    const double cosine = dot(normalized(normal_of(c, t)), ctx.geometry->normal(ref, centroid(c, t)));
    orientation += cosine;
    old_cos.push_back(cosine);
  }
  const double sign = orientation < 0 ? -1.0 : 1.0;
  for (double cosine : old_cos) worst_old = std::min(worst_old, sign * cosine);
  const double floor = std::min(worst_old, limit);
  for (const auto& t : after) {
    const double cosine = sign * dot(normalized(normal_of(c, t)), ctx.geometry->normal(ref, centroid(c, t)));
    if (!(cosine > 0) || cosine < floor) return false;
  }
  return true;
}

bool try_flip(TriComplex& c, Index t, int k, TriFlipContext& ctx) {
  if (!violates_delaunay(c, t, k)) return false;
  const TriFace& f = c.tri(t);
  const Index u = f.neighbours[k];
  if (ctx.only_over_radius_edge > 0) {
    auto over = [&](Index s) {
      const auto& v = c.tri(s).nodes;
      return triangle_metrics(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.planar()).radius_edge >
             ctx.only_over_radius_edge;
    };
    if (!over(t) && !over(u)) return false;
  }
  const auto [p, q] = c.side(t, k);
  const Index a = f.nodes[k];
  const Index d = c.tri(u).nodes[c.side_of(u, p, q)];
  const std::array<Index, 3> before[2] = {f.nodes, c.tri(u).nodes};
  const std::array<Index, 3> after[2] = {{a, p, d}, {a, d, q}};
  if (!keeps_orientation(c, before, after, f.ref, ctx)) return false;
  c.flip(t, k);
  ++ctx.flips;
  return true;
}

std::int64_t flip_to_delaunay(TriComplex& c, std::vector<Index> start, TriFlipContext& ctx, std::int64_t max_flips) {
  if (start.empty())
    for (Index t = 0; t < c.slots(); ++t)
      if (c.alive(t)) start.push_back(t);
  std::deque<Index> work(start.begin(), start.end());
  std::int64_t done = 0;
  while (!work.empty() && done < max_flips) {
    const Index t = work.front();
    work.pop_front();
    if (!c.alive(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const Index before = c.slots();
      if (!try_flip(c, t, k, ctx)) continue;
      ++done;
      for (Index n = before; n < c.slots(); ++n) work.push_back(n);
      break;
    }
  }
  return done;
}

}  // namespace pam::simplex
