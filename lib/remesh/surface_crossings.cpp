#include "remesh/surface_crossings.h"

#include <algorithm>
#include <cmath>

#include "geom/predicates.h"

namespace pam::remesh {

namespace {

using Point = const double*;

// orient3d, answered at once where the four points share a coordinate
// (an axis-aligned plane, as most planar model faces are): exactly zero
// there, which the filtered predicate could only find by exact arithmetic,
// the bulk of the time on booster's planar faces.
Sign orient(Point a, Point b, Point c, Point d) {
  for (int k = 0; k < 3; ++k)
    if (a[k] == b[k] && a[k] == c[k] && a[k] == d[k]) return Sign::Zero;
  return orient3d(a, b, c, d);
}

bool positive(Sign s) { return s == Sign::Positive; }
bool negative(Sign s) { return s == Sign::Negative; }

// The axis dropped to see a plane in 2D: the largest component of its
// normal (inexact, but any axis the plane is not parallel to will do).
int dropped_axis(Point a, Point b, Point c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {std::abs(u[1] * v[2] - u[2] * v[1]), std::abs(u[2] * v[0] - u[0] * v[2]),
                       std::abs(u[0] * v[1] - u[1] * v[0])};
  return n[0] >= n[1] && n[0] >= n[2] ? 0 : (n[1] >= n[2] ? 1 : 2);
}

// A point of the plane seen with `axis` dropped (exact: a copy of two
// coordinates), for orient2d.
struct Flat {
  double xy[3];
  Flat(Point p, int axis) : xy{p[(axis + 1) % 3], p[(axis + 2) % 3], 0} {}
};

Sign orient(const Flat& a, const Flat& b, const Flat& c) { return orient2d(a.xy, b.xy, c.xy); }

// Point r, collinear with p and q, lies on the closed segment pq.
bool on_segment(const Flat& p, const Flat& q, const Flat& r) {
  for (int k = 0; k < 2; ++k)
    if (r.xy[k] < std::min(p.xy[k], q.xy[k]) || r.xy[k] > std::max(p.xy[k], q.xy[k])) return false;
  return true;
}

// Closed segment pq and closed triangle abc seen along `axis` (their
// shadows; the same as meeting when all five are in one plane): p or q in
// the closed triangle (on no side's far hand, the triangle not
// degenerate), or pq meeting one of its sides as closed segments (crossing
// strictly, or an end of one on the other), tried in that order. The two kinds of test share their
// orientations (p's test against side ab is orient(a, b, p), which is also
// that side's test against p), so each is computed once, when first
// needed, with the same points in the same order: the same answers with
// half the orient2d calls, most of the time of the surface remesh's
// crossing checks on holeblock xlarge (docs/remesh.md).
bool coplanar_segment_meets_triangle(Point p, Point q, Point a, Point b, Point c, int axis) {
  const Flat fp(p, axis), fq(q, axis);
  const std::array<Flat, 3> corner{Flat(a, axis), Flat(b, axis), Flat(c, axis)};
  constexpr signed char kUnknown = 2;
  signed char tri = kUnknown;
  std::array<signed char, 3> side_p{kUnknown, kUnknown, kUnknown}, side_q{kUnknown, kUnknown, kUnknown},
      through{kUnknown, kUnknown, kUnknown};
  const auto remembered = [](signed char& slot, const Flat& x, const Flat& y, const Flat& z) {
    if (slot == kUnknown) slot = static_cast<signed char>(orient(x, y, z));
    return static_cast<Sign>(slot);
  };
  const auto next = [](std::size_t k) { return (k + 1) % 3; };
  // orient(corner k, corner k+1, x): x against side k.
  const auto side = [&](std::array<signed char, 3>& slots, std::size_t k, const Flat& x) {
    return remembered(slots[k], corner[k], corner[next(k)], x);
  };
  // orient(p, q, corner k).
  const auto across = [&](std::size_t k) { return remembered(through[k], fp, fq, corner[k]); };
  const auto in_triangle = [&](std::array<signed char, 3>& slots, const Flat& x) {
    const Sign o = remembered(tri, corner[0], corner[1], corner[2]);
    for (std::size_t k = 0; k < 3; ++k) {
      const Sign s = side(slots, k, x);
      if (s != Sign::Zero && s != o) return false;
    }
    return true;
  };
  const auto meets_side = [&](std::size_t k) {
    const Flat& r = corner[k];
    const Flat& t = corner[next(k)];
    const Sign sa = across(k), sb = across(next(k)), sc = side(side_p, k, fp), sd = side(side_q, k, fq);
    if (sa != Sign::Zero && sb != Sign::Zero && sc != Sign::Zero && sd != Sign::Zero) return sa != sb && sc != sd;
    return (sa == Sign::Zero && on_segment(fp, fq, r)) || (sb == Sign::Zero && on_segment(fp, fq, t)) ||
           (sc == Sign::Zero && on_segment(r, t, fp)) || (sd == Sign::Zero && on_segment(r, t, fq));
  };
  return in_triangle(side_p, fp) || in_triangle(side_q, fq) || meets_side(0) || meets_side(1) || meets_side(2);
}

// Two triangles of one plane whose closed sets do not meet: one of their
// six sides has the other triangle strictly on its far side (two convex
// shapes apart have a separating line along a side of one of them).
bool shadows_apart(const std::array<Flat, 3>& t, const std::array<Flat, 3>& u) {
  for (int pass = 0; pass < 2; ++pass) {
    const std::array<Flat, 3>& a = pass == 0 ? t : u;
    const std::array<Flat, 3>& b = pass == 0 ? u : t;
    for (int k = 0; k < 3; ++k) {
      const Flat& p = a[static_cast<std::size_t>(k)];
      const Flat& q = a[static_cast<std::size_t>((k + 1) % 3)];
      const Sign inside = orient(p, q, a[static_cast<std::size_t>((k + 2) % 3)]);
      if (inside == Sign::Zero) continue;
      bool all_beyond = true;
      for (const Flat& x : b) {
        const Sign side = orient(p, q, x);
        all_beyond = all_beyond && side != Sign::Zero && side != inside;
        if (!all_beyond) break;
      }
      if (all_beyond) return true;
    }
  }
  return false;
}

// Closed segment pq and closed triangle abc (not degenerate) meet.
bool segment_meets_triangle(Point p, Point q, Point a, Point b, Point c) {
  const Sign sp = orient(a, b, c, p), sq = orient(a, b, c, q);
  if (sp == sq && sp != Sign::Zero) return false;
  if (sp == Sign::Zero && sq == Sign::Zero) return coplanar_segment_meets_triangle(p, q, a, b, c, dropped_axis(a, b, c));
  // The line crosses the plane within the segment: inside the triangle
  // when it passes no side of it on opposite hands.
  const Sign s1 = orient(p, q, a, b), s2 = orient(p, q, b, c), s3 = orient(p, q, c, a);
  const bool pos = positive(s1) || positive(s2) || positive(s3);
  const bool neg = negative(s1) || negative(s2) || negative(s3);
  return !(pos && neg);
}

// Triangles t and u of a closed surface meet where they should not.
bool crossing(const Mesh& mesh, const std::array<Index, 3>& t, const std::array<Index, 3>& u) {
  int shared = 0;
  int t_only[3], u_only[3];
  int nt = 0, nu = 0;
  for (int i = 0; i < 3; ++i) {
    const bool in_u = std::find(u.begin(), u.end(), t[static_cast<std::size_t>(i)]) != u.end();
    shared += in_u ? 1 : 0;
    if (!in_u) t_only[nt++] = i;
    if (std::find(t.begin(), t.end(), u[static_cast<std::size_t>(i)]) == t.end()) u_only[nu++] = i;
  }
  const auto P = [&mesh](Index n) { return mesh.point(n); };
  Point ta = P(t[0]), tb = P(t[1]), tc = P(t[2]);
  Point ua = P(u[0]), ub = P(u[1]), uc = P(u[2]);
  if (shared == 3) return true;
  // Two triangles that meet (in 3D) meet seen along any axis too: where
  // their shadows along t's normal meet only as a surface's neighbours do,
  // they cannot cross. Filtered orient2d settles that at once for most
  // pairs, where the exact tests below would need exact arithmetic for
  // every coplanar neighbour of a planar face.
  {
    const int axis = dropped_axis(ta, tb, tc);
    if (shared == 2) {
      Index s0 = kNoIndex, s1 = kNoIndex;
      for (Index n : t)
        if (std::find(u.begin(), u.end(), n) != u.end()) (s0 == kNoIndex ? s0 : s1) = n;
      const Flat f0(P(s0), axis), f1(P(s1), axis);
      const Sign sw = orient(f0, f1, Flat(P(t[static_cast<std::size_t>(t_only[0])]), axis));
      const Sign sz = orient(f0, f1, Flat(P(u[static_cast<std::size_t>(u_only[0])]), axis));
      if (sw != Sign::Zero && sz != Sign::Zero && sw != sz) return false;
    } else if (shared == 1) {
      Point t1 = P(t[static_cast<std::size_t>(t_only[0])]), t2 = P(t[static_cast<std::size_t>(t_only[1])]);
      Point u1 = P(u[static_cast<std::size_t>(u_only[0])]), u2 = P(u[static_cast<std::size_t>(u_only[1])]);
      if (!coplanar_segment_meets_triangle(t1, t2, ua, ub, uc, axis) && !coplanar_segment_meets_triangle(u1, u2, ta, tb, tc, axis))
        return false;
    } else if (shadows_apart({Flat(ta, axis), Flat(tb, axis), Flat(tc, axis)}, {Flat(ua, axis), Flat(ub, axis), Flat(uc, axis)})) {
      return false;
    }
  }
  if (shared == 2) {
    // A common side: they meet beyond it only folded flat onto each other.
    Point w = P(t[static_cast<std::size_t>(t_only[0])]), z = P(u[static_cast<std::size_t>(u_only[0])]);
    Index s0 = kNoIndex, s1 = kNoIndex;
    for (Index n : t)
      if (std::find(u.begin(), u.end(), n) != u.end()) (s0 == kNoIndex ? s0 : s1) = n;
    if (orient(P(s0), P(s1), w, z) != Sign::Zero) return false;
    const int axis = dropped_axis(P(s0), P(s1), w);
    const Sign sw = orient(Flat(P(s0), axis), Flat(P(s1), axis), Flat(w, axis));
    const Sign sz = orient(Flat(P(s0), axis), Flat(P(s1), axis), Flat(z, axis));
    return sw == sz || sw == Sign::Zero || sz == Sign::Zero;
  }
  if (shared == 1) {
    // A common corner: they meet beyond it when the side of one opposite
    // it meets the other.
    Point t1 = P(t[static_cast<std::size_t>(t_only[0])]), t2 = P(t[static_cast<std::size_t>(t_only[1])]);
    Point u1 = P(u[static_cast<std::size_t>(u_only[0])]), u2 = P(u[static_cast<std::size_t>(u_only[1])]);
    return segment_meets_triangle(t1, t2, ua, ub, uc) || segment_meets_triangle(u1, u2, ta, tb, tc);
  }
  return segment_meets_triangle(ta, tb, ua, ub, uc) || segment_meets_triangle(tb, tc, ua, ub, uc) ||
         segment_meets_triangle(tc, ta, ua, ub, uc) || segment_meets_triangle(ua, ub, ta, tb, tc) ||
         segment_meets_triangle(ub, uc, ta, tb, tc) || segment_meets_triangle(uc, ua, ta, tb, tc);
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> surface_crossings(const Mesh& mesh,
                                                                   std::span<const std::array<Index, 3>> triangles,
                                                                   std::span<const std::uint8_t> only,
                                                                   std::span<const std::uint8_t> not_together) {
  std::vector<std::pair<std::size_t, std::size_t>> found;
  const std::size_t n = triangles.size();
  struct Box {
    double lo[3], hi[3];
  };
  std::vector<Box> box(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      box[i].lo[k] = INFINITY;
      box[i].hi[k] = -INFINITY;
    }
    for (Index v : triangles[i])
      for (int k = 0; k < 3; ++k) {
        box[i].lo[k] = std::min(box[i].lo[k], mesh.point(v)[k]);
        box[i].hi[k] = std::max(box[i].hi[k], mesh.point(v)[k]);
      }
  }
  // A sweep along x over the boxes; pairs whose boxes touch are tested.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&box](std::size_t a, std::size_t b) {
    return box[a].lo[0] != box[b].lo[0] ? box[a].lo[0] < box[b].lo[0] : a < b;
  });
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = order[i];
    const auto& ta = triangles[a];
    const bool a_flagged = only.empty() || only[a];
    const bool a_apart = !not_together.empty() && not_together[a];
    if (a_flagged && collinear3d(mesh.point(ta[0]), mesh.point(ta[1]), mesh.point(ta[2]))) found.push_back({a, a});
    for (std::size_t j = i + 1; j < n && box[order[j]].lo[0] <= box[a].hi[0]; ++j) {
      const std::size_t b = order[j];
      if (!a_flagged && !only[b]) continue;
      if (a_apart && not_together[b]) continue;
      if (box[b].lo[1] > box[a].hi[1] || box[a].lo[1] > box[b].hi[1] || box[b].lo[2] > box[a].hi[2] ||
          box[a].lo[2] > box[b].hi[2])
        continue;
      if (crossing(mesh, ta, triangles[b])) found.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace pam::remesh
