#include "model/local_projection.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>

#include "geom/vec3.h"

namespace pam {
namespace {

Vec3 at(std::span<const double> coords, Index n) {
  const double* x = coords.data() + 3 * static_cast<std::size_t>(n);
  return {x[0], x[1], x[2]};
}

double squared_distance(const Vec3& a, const Vec3& b) {
  const Vec3 d = a - b;
  return dot(d, d);
}

}  // namespace

// The region tests of Ericson, Real-Time Collision Detection §5.1.5: the
// barycentric signs tell which Voronoi region of the triangle p is in.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, TriangleRegion* region) {
  // Two corners at one point: the region tests below would pick the side of
  // length zero (and divide by its length), so the triangle is taken as the
  // segment it is. Collinear corners apart are caught at the end.
  if (a == b || a == c || b == c) {
    const bool ab_is_point = a == b;
    const Vec3& far = ab_is_point ? c : b;  // a's other end (a == c or b == c: b)
    int end;
    const Vec3 q = closest_on_segment(p, a, far, &end);
    if (end < 0) *region = TriangleRegion::Corner0;
    else if (end > 0) *region = ab_is_point ? TriangleRegion::Corner2 : TriangleRegion::Corner1;
    else *region = ab_is_point ? TriangleRegion::EdgeOpposite1 : TriangleRegion::EdgeOpposite2;
    return q;
  }
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) {
    *region = TriangleRegion::Corner0;
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) {
    *region = TriangleRegion::Corner1;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    *region = TriangleRegion::EdgeOpposite2;
    const double v = d1 / (d1 - d3);
    return a + v * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) {
    *region = TriangleRegion::Corner2;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    *region = TriangleRegion::EdgeOpposite1;
    const double w = d2 / (d2 - d6);
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    *region = TriangleRegion::EdgeOpposite0;
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return b + w * (c - b);
  }
  if (!(va + vb + vc > 0)) {
    // A degenerate (collinear) triangle, which the tests above need not
    // have caught: its closest point is on one of its sides.
    int end;
    const Vec3 on_ab = closest_on_segment(p, a, b, &end), on_bc = closest_on_segment(p, b, c, &end),
               on_ca = closest_on_segment(p, c, a, &end);
    const double dab = dot(p - on_ab, p - on_ab), dbc = dot(p - on_bc, p - on_bc), dca = dot(p - on_ca, p - on_ca);
    if (dab <= dbc && dab <= dca) {
      *region = TriangleRegion::EdgeOpposite2;
      return on_ab;
    }
    if (dbc <= dca) {
      *region = TriangleRegion::EdgeOpposite0;
      return on_bc;
    }
    *region = TriangleRegion::EdgeOpposite1;
    return on_ca;
  }
  *region = TriangleRegion::Inside;
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return a + v * ab + w * ac;
}

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b, int* end) {
  const Vec3 ab = b - a;
  const double len2 = dot(ab, ab);
  const double u = len2 > 0 ? dot(p - a, ab) / len2 : 0;
  if (u <= 0) {
    *end = -1;
    return a;
  }
  if (u >= 1) {
    *end = 1;
    return b;
  }
  *end = 0;
  return a + u * ab;
}

std::vector<std::array<Index, 3>> triangle_neighbours(std::span<const std::array<Index, 3>> triangles) {
  std::vector<std::array<Index, 3>> nbrs(triangles.size(), {kNoIndex, kNoIndex, kNoIndex});
  if (triangles.empty()) return nbrs;
  // Each side filed under its smaller node, by a counting sort over the
  // range of node indices the face uses: linear time, where sorting the
  // sides was a sizeable part of smoothing's set-up on a fine model
  // (docs/model.md). The sides of an
  // edge then sit in one short bucket (a node's fan), matched by their
  // other node.
  Index lo = triangles[0][0], hi = lo;
  for (const auto& t : triangles)
    for (Index n : t) {
      lo = std::min(lo, n);
      hi = std::max(hi, n);
    }
  struct Side {
    Index other;     // the larger node of the side
    Index triangle;
    int corner;      // the corner opposite the side
  };
  std::vector<std::uint32_t> start(static_cast<std::size_t>(hi - lo) + 2, 0);
  const auto smaller = [&](const std::array<Index, 3>& t, int k) {
    return std::min(t[(k + 1) % 3], t[(k + 2) % 3]);
  };
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++start[static_cast<std::size_t>(smaller(t, k) - lo) + 1];
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<Side> sides(3 * triangles.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const Index u = triangles[t][(k + 1) % 3], v = triangles[t][(k + 2) % 3];
        sides[fill[static_cast<std::size_t>(std::min(u, v) - lo)]++] = {std::max(u, v), static_cast<Index>(t), k};
      }
  }
  for (std::size_t node = 0; node + 1 < start.size(); ++node)
    for (std::uint32_t i = start[node]; i < start[node + 1]; ++i) {
      // Neighbours only across an edge of exactly two sides.
      std::uint32_t match = 0, matches = 0;
      for (std::uint32_t j = start[node]; j < start[node + 1]; ++j)
        if (j != i && sides[j].other == sides[i].other) {
          match = j;
          ++matches;
        }
      if (matches == 1) nbrs[static_cast<std::size_t>(sides[i].triangle)][sides[i].corner] = sides[match].triangle;
    }
  return nbrs;
}

WalkResult walk_to_closest_on_triangles(std::span<const double> coords, std::span<const std::array<Index, 3>> triangles,
                                        std::span<const std::array<Index, 3>> neighbours, Index start,
                                        const Vec3& p, int max_steps) {
  WalkResult r;
  if (start == kNoIndex || static_cast<std::size_t>(start) >= triangles.size()) return r;
  auto closest = [&](Index t, TriangleRegion* region) {
    const auto& n = triangles[static_cast<std::size_t>(t)];
    return closest_on_triangle(p, at(coords, n[0]), at(coords, n[1]), at(coords, n[2]), region);
  };
  Index t = start;
  TriangleRegion region;
  Vec3 q = closest(t, &region);
  double d2 = squared_distance(p, q);
  for (int step = 0; step < max_steps; ++step) {
    if (region == TriangleRegion::Inside) {
      r.found = true;
      r.point = q;
      r.piece = t;
      return r;
    }
    // The candidates across: the edge the point is on, or the two edges at
    // the corner it is at.
    const auto& across = neighbours[static_cast<std::size_t>(t)];
    Index candidates[2] = {kNoIndex, kNoIndex};
    const int code = static_cast<int>(region);
    if (code <= static_cast<int>(TriangleRegion::EdgeOpposite2)) {
      candidates[0] = across[code - static_cast<int>(TriangleRegion::EdgeOpposite0)];
      if (candidates[0] == kNoIndex) return r;  // on the border
    } else {
      const int corner = code - static_cast<int>(TriangleRegion::Corner0);
      candidates[0] = across[(corner + 1) % 3];
      candidates[1] = across[(corner + 2) % 3];
      if (candidates[0] == kNoIndex || candidates[1] == kNoIndex) return r;  // a border corner
    }
    Index next = kNoIndex;
    Vec3 next_q{0, 0, 0};
    TriangleRegion next_region = TriangleRegion::Inside;
    double next_d2 = d2;
    for (Index c : candidates) {
      if (c == kNoIndex) continue;
      TriangleRegion cr;
      const Vec3 cq = closest(c, &cr);
      const double cd2 = squared_distance(p, cq);
      if (cd2 < next_d2) {
        next = c;
        next_q = cq;
        next_region = cr;
        next_d2 = cd2;
      }
    }
    if (next == kNoIndex) {
      // No neighbour across comes closer. On an edge that is a crease's
      // local minimum; at a corner the fan beyond the two edges was not
      // looked at, so leave that to the global search.
      if (code > static_cast<int>(TriangleRegion::EdgeOpposite2)) return r;
      r.found = true;
      r.point = q;
      r.piece = t;
      return r;
    }
    t = next;
    q = next_q;
    region = next_region;
    d2 = next_d2;
  }
  return r;
}

WalkResult walk_to_closest_on_polyline(std::span<const double> coords, const std::vector<Index>& polyline, Index start,
                                       const Vec3& p, int max_steps) {
  WalkResult r;
  if (polyline.size() < 2) return r;
  const Index segments = static_cast<Index>(polyline.size() - 1);
  if (start < 0 || start >= segments) return r;  // kNoIndex, or any piece not of this polyline
  const bool closed = polyline.front() == polyline.back();
  // Closest point of segment s and where on it: -1 its start, +1 its end, 0 between.
  auto closest = [&](Index s, int* end) {
    return closest_on_segment(p, at(coords, polyline[static_cast<std::size_t>(s)]),
                              at(coords, polyline[static_cast<std::size_t>(s) + 1]), end);
  };
  Index s = start;
  int end = 0;
  Vec3 q = closest(s, &end);
  double d2 = squared_distance(p, q);
  bool settled = false;
  for (int step = 0; step < max_steps && !settled; ++step) {
    if (end == 0) {
      settled = true;
      break;
    }
    Index next = s + end;
    if (next < 0 || next >= segments) {
      if (!closed) {
        settled = true;  // the end of an open edge is its closest point
        break;
      }
      next = next < 0 ? segments - 1 : 0;
    }
    int next_end = 0;
    const Vec3 next_q = closest(next, &next_end);
    const double next_d2 = squared_distance(p, next_q);
    if (!(next_d2 < d2)) {
      settled = true;  // the shared node is the local minimum
      break;
    }
    s = next;
    q = next_q;
    end = next_end;
    d2 = next_d2;
  }
  if (!settled && end == 0) settled = true;
  if (!settled) return r;
  r.found = true;
  r.point = q;
  r.piece = s;
  return r;
}

}  // namespace pam
