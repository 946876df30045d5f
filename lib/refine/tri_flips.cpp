#include "refine/tri_flips.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>

#include "geom/predicates.h"
#include "refine/tri_geometry.h"

namespace pam::refine {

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
  Vec3 old_sum{0, 0, 0}, where{0, 0, 0};
  for (const auto& t : before) {
    old_sum = old_sum + unit(normal_of(c, t));
    where = where + centroid(c, t);
  }
  where = (1.0 / static_cast<double>(before.size())) * where;
  Vec3 reference = ctx.geometry ? ctx.geometry->normal(ref, where) : Vec3{0, 0, 0};
  if (norm(reference) == 0) reference = unit(old_sum);
  if (dot(reference, old_sum) < 0) reference = -1.0 * reference;
  if (norm(reference) == 0) return false;
  double worst_old = 1;  // smallest cosine to the reference
  for (const auto& t : before) worst_old = std::min(worst_old, dot(unit(normal_of(c, t)), reference));
  const double floor = std::min(worst_old, std::cos(ctx.fold_angle * std::numbers::pi / 180.0));
  for (const auto& t : after) {
    if (collinear3d(c.point(t[0]), c.point(t[1]), c.point(t[2]))) return false;
    const double cosine = dot(unit(normal_of(c, t)), reference);
    if (!(cosine > 0) || cosine < floor) return false;
  }
  return true;
}

bool try_flip(TriComplex& c, Index t, int k, TriFlipContext& ctx) {
  if (!violates_delaunay(c, t, k)) return false;
  const TriFace& f = c.tri(t);
  const Index u = f.neighbours[k];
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

}  // namespace pam::refine
