#include "simplex/tri_locate.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geom/predicates.h"
#include "simplex/simplex_geometry.h"

namespace pam::simplex {

namespace {

// Surface points closer than this (in barycentric terms) to a side count as on it.
constexpr double kSurfaceSideTolerance = 1e-9;

}  // namespace

TriLocated locate(const TriComplex& c, Index start, const Vec3& p) {
  TriLocated out;
  Index t = start;
  Index previous = kNoIndex;
  const Index max_steps = 4 * c.slots() + 16;
  const double pp[3] = {p[0], p[1], p[2]};
  // A step depends only on (t, previous), and there are fewer such states
  // than max_steps, so a walk that has not ended by then has gone round a
  // cycle of them (on a curved surface the barycentric side tests can send
  // it round a node for good). Past kWatchFrom steps each state is
  // remembered; at the first repeat the walk is known to be Lost, and the
  // triangle its budget's last step would look at is read off the cycle:
  // the same answer as walking the budget out, which on a fine surface
  // patch was most of remesh-region's time (docs/remesh.md, "Walks and
  // crossings on a finer mesh").
  constexpr Index kWatchFrom = 64;
  std::unordered_map<std::uint64_t, Index> seen;  // state -> the step it was first at
  std::vector<Index> trail;                       // t at each step from kWatchFrom on
  for (Index step = 0; step < max_steps; ++step) {
    if (step >= kWatchFrom) {
      const std::uint64_t state = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(t)) << 32) |
                                  static_cast<std::uint32_t>(previous);
      const auto [it, fresh] = seen.emplace(state, step);
      if (!fresh) {
        const Index first = it->second, period = step - first, last = max_steps - 1;
        t = trail[static_cast<std::size_t>(first - kWatchFrom + (last - first) % period)];
        const auto& w = c.tri(t).nodes;
        out.tri = t;
        out.barycentric = triangle_barycentric(c.vec(w[0]), c.vec(w[1]), c.vec(w[2]), p);
        out.where = TriLocation::Lost;
        return out;
      }
      trail.push_back(t);
    }
    const auto& v = c.tri(t).nodes;
    out.tri = t;
    out.barycentric = triangle_barycentric(c.vec(v[0]), c.vec(v[1]), c.vec(v[2]), p);
    int sign[3];
    for (int k = 0; k < 3; ++k) {
      if (c.planar()) {
        sign[k] = static_cast<int>(orient2d(c.point(v[(k + 1) % 3]), c.point(v[(k + 2) % 3]), pp));
      } else {
        const double b = out.barycentric[k];
        sign[k] = b > kSurfaceSideTolerance ? 1 : b < -kSurfaceSideTolerance ? -1 : 0;
      }
    }
    // Cross the side p is furthest beyond, another one rather than straight back.
    int cross_side = -1;
    for (int k = 0; k < 3; ++k)
      if (sign[k] < 0 && (cross_side < 0 || out.barycentric[k] < out.barycentric[cross_side])) cross_side = k;
    if (cross_side >= 0 && previous != kNoIndex && c.tri(t).neighbours[cross_side] == previous)
      for (int k = 0; k < 3; ++k)
        if (k != cross_side && sign[k] < 0) {
          cross_side = k;
          break;
        }
    if (cross_side >= 0) {
      const Index u = c.tri(t).neighbours[cross_side];
      if (u == kNoIndex || c.constrained(t, cross_side)) {
        out.where = TriLocation::Blocked;
        out.side = cross_side;
        return out;
      }
      previous = t;
      t = u;
      continue;
    }
    int zeros = 0, nonzero = -1, zero_side = -1;
    for (int k = 0; k < 3; ++k) {
      if (sign[k] == 0) {
        ++zeros;
        zero_side = k;
      } else {
        nonzero = k;
      }
    }
    if (zeros == 0) {
      out.where = TriLocation::Inside;
    } else if (zeros == 1) {
      out.where = TriLocation::OnSide;
      out.side = zero_side;
    } else {
      out.where = TriLocation::OnNode;
      out.node = nonzero >= 0 ? v[nonzero] : v[0];
    }
    return out;
  }
  out.where = TriLocation::Lost;
  return out;
}

}  // namespace pam::simplex
