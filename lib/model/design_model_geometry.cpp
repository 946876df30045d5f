// DesignModel's geometric queries: projection dispatch, arc length along
// edges, sizes and centroids.

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "geom/vec3.h"
#include "model/design_model.h"
#include "model/design_model_impl.h"

namespace pam {

namespace {

// Closest point of e within `bound` of p (all of e for INFINITY); a result
// with distance INFINITY when e has no point that close. `near`, when given,
// is an earlier projection close to p: its piece starts the search on the
// design entity it hit.
Projection project_within(const DesignModel& model, const DesignModel::Impl& impl, EntityKey e, const Vec3& p,
                          double bound, const Projection* near = nullptr) {
  auto start_on = [&](EntityKey on) { return near && near->on == on ? near->piece : kNoIndex; };
  impl.require(e);
  switch (e.dim) {
    case 0: {
      Projection r;
      r.on = e;
      r.point = model.vertex_point(e.id);
      r.distance = distance(r.point, p);
      if (r.distance > bound) r.distance = INFINITY;
      return r;
    }
    case 1: return project_on_edge(impl, e.id, p, bound, start_on(e));
    case 2: return project_on_face(impl, e.id, p, bound, start_on(e));
    default: {
      // A point of a volume is its own projection when inside; the model
      // keeps no solid test, so project onto the boundary instead.
      Projection best;
      best.distance = INFINITY;
      for (int f : model.boundary(e)) {
        Projection q = project_on_face(impl, f, p, std::min(bound, best.distance), start_on({2, f}));
        if (q.distance < best.distance) best = q;
      }
      return best;
    }
  }
}

Projection project_union_within(const DesignModel& model, const DesignModel::Impl& impl,
                                const std::vector<EntityKey>& entities, const Vec3& p, double bound,
                                const Projection* near = nullptr) {
  if (entities.empty()) throw_internal("projection onto an empty union of entities");
  Projection best;
  best.distance = INFINITY;
  for (EntityKey e : entities) {
    // Each member only needs searching where it could beat the best so far.
    Projection q = project_within(model, impl, e, p, std::min(bound, best.distance), near);
    if (q.distance < best.distance) best = q;
  }
  return best;
}

// The search radius a point `near` on the geometry guarantees: the closest
// point is no farther than near itself. The slack covers a `near` that is
// on the geometry only up to rounding.
double bound_from(const Vec3& p, const Vec3& near, double diagonal) {
  return distance(p, near) * (1 + 1e-9) + 1e-9 * diagonal;
}

}  // namespace

Projection DesignModel::project(EntityKey e, const Vec3& p) const {
  return project_within(*this, *impl_, e, p, INFINITY);
}

Projection DesignModel::project(EntityKey e, const Vec3& p, const Projection& near) const {
  const double bound = bound_from(p, near.point, impl_->bbox.diagonal());
  Projection r = project_within(*this, *impl_, e, p, bound, &near);
  // A near.point a little off the geometry mesh (a node placed on the true
  // curved surface, a chord's sag away) gets a wider ball before the
  // unbounded search.
  if (std::isinf(r.distance)) r = project_within(*this, *impl_, e, p, bound + 1e-4 * impl_->bbox.diagonal());
  if (std::isinf(r.distance)) r = project(e, p);
  return r;
}

Projection DesignModel::project(const std::vector<EntityKey>& entities, const Vec3& p) const {
  return project_union_within(*this, *impl_, entities, p, INFINITY);
}

Projection DesignModel::project(const std::vector<EntityKey>& entities, const Vec3& p, const Projection& near) const {
  const double bound = bound_from(p, near.point, impl_->bbox.diagonal());
  Projection r = project_union_within(*this, *impl_, entities, p, bound, &near);
  if (std::isinf(r.distance))
    r = project_union_within(*this, *impl_, entities, p, bound + 1e-4 * impl_->bbox.diagonal());
  if (std::isinf(r.distance)) r = project(entities, p);
  return r;
}

Vec3 DesignModel::point_at(int edge, double t) const {
  const auto& poly = edge_polyline(edge);
  const auto& arc = impl_->edge_arc.at(edge);
  double length = arc.back();
  if (edge_is_closed(edge)) {
    t = t - std::floor(t);
  } else {
    t = std::clamp(t, 0.0, 1.0);
  }
  if (poly.size() == 1 || length <= 0) return impl_->point(poly.front());
  double s = t * length;
  auto it = std::upper_bound(arc.begin(), arc.end(), s);
  std::size_t i = it == arc.begin() ? 0 : static_cast<std::size_t>(it - arc.begin()) - 1;
  if (i + 1 >= poly.size()) return impl_->point(poly.back());
  double seg = arc[i + 1] - arc[i];
  double w = seg > 0 ? (s - arc[i]) / seg : 0.0;
  Vec3 a = impl_->point(poly[i]), b = impl_->point(poly[i + 1]);
  return a + w * (b - a);
}

double DesignModel::parameter_of(int edge, const Vec3& p) const {
  impl_->require({1, edge});
  const auto& poly = impl_->edge_polyline.at(edge);
  const auto& arc = impl_->edge_arc.at(edge);
  if (poly.size() < 2 || arc.back() <= 0) return 0.0;
  Projection q = project_on_edge(*impl_, edge, p);
  std::size_t i = static_cast<std::size_t>(q.piece);
  double s = arc[i] + distance(impl_->point(poly[i]), q.point);
  return std::clamp(s / arc.back(), 0.0, 1.0);
}

double DesignModel::edge_length(int edge) const {
  impl_->require({1, edge});
  return impl_->edge_arc.at(edge).back();
}

double DesignModel::face_area(int face) const {
  double area = 0;
  for (const auto& t : face_triangles(face)) {
    Vec3 a = impl_->point(t[0]), b = impl_->point(t[1]), c = impl_->point(t[2]);
    area += 0.5 * norm(cross(b - a, c - a));
  }
  return area;
}

double DesignModel::face_perimeter(int face) const {
  double p = 0;
  for (int e : boundary({2, face})) p += edge_length(e);
  return p;
}

double DesignModel::hydraulic_diameter(int face) const {
  double perimeter = face_perimeter(face);
  return perimeter > 0 ? 4 * face_area(face) / perimeter : 0.0;
}

namespace {

// When a span between two boundary edges counts as "across the face": it
// is square to both edges (within about 12 degrees), its middle lies within 0.35 of its length from the face (a 90-degree fillet's
// chord sags 0.21 of its length, a 120-degree one 0.29), and at least half
// its length from every other boundary edge (a span that hugs another edge
// runs along the boundary, not across: the mouth of a U-shaped face has its
// middle off the face, or, near the U's bottom, close to the bottom edge).
constexpr double kOffFaceTolerance = 0.35;
constexpr double kClearOfOtherEdges = 0.5;
// |cos| of the angle between a span and each edge it joins, at most.
constexpr double kSquareTolerance = 0.2;

// Smallest span between two polylines whose middle lies on the face, or
// infinity when none does.
double across_distance(const DesignModel& model, const DesignModel::Impl& impl, int face, int a, int b, double bound) {
  const auto& pa = model.edge_polyline(a);
  const auto& pb = model.edge_polyline(b);
  struct Span {
    double length;
    Vec3 from, to;
  };
  std::vector<Span> spans;
  auto add = [&](const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
    Vec3 cp, cq;
    double d = segment_distance(p0, p1, q0, q1, &cp, &cq);
    if (!(d < bound) || d <= 0) return;
    // A span across is square to both edges; a slanted one (from the end of
    // one segment to the end of another) cuts a corner or a gap.
    Vec3 dir = (1.0 / d) * (cq - cp);
    for (Vec3 t : {p1 - p0, q1 - q0}) {
      double len = norm(t);
      if (len > 0 && std::abs(dot(dir, t)) > kSquareTolerance * len) return;
    }
    spans.push_back({d, cp, cq});
  };
  // Segment pairs whose boxes are farther apart than the bound cannot give
  // a span under it; the slack keeps every pair whose rounded distance
  // might still fall below, so the spans found are those of a full scan.
  const double reach = bound * (1 + 1e-9) + 1e-300;
  auto gap = [](const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
    double g2 = 0;
    for (int k = 0; k < 3; ++k) {
      double d = std::max(std::min(b0[k], b1[k]) - std::max(a0[k], a1[k]), std::min(a0[k], a1[k]) - std::max(b0[k], b1[k]));
      if (d > 0) g2 += d * d;
    }
    return std::sqrt(g2);
  };
  for (std::size_t i = 0; i < std::max<std::size_t>(pa.size() - 1, 1); ++i) {
    Vec3 p0 = impl.point(pa[i]), p1 = impl.point(pa[std::min(i + 1, pa.size() - 1)]);
    for (std::size_t j = 0; j < std::max<std::size_t>(pb.size() - 1, 1); ++j) {
      Vec3 q0 = impl.point(pb[j]), q1 = impl.point(pb[std::min(j + 1, pb.size() - 1)]);
      if (std::isfinite(bound) && gap(p0, p1, q0, q1) > reach) continue;
      add(p0, p1, q0, q1);
    }
  }
  std::sort(spans.begin(), spans.end(), [](const Span& x, const Span& y) { return x.length < y.length; });
  const double floor = 1e-9 * impl.bbox.diagonal();
  for (const Span& s : spans) {
    bool across = true;
    // The quarter points and the middle must all be on the face and clear
    // of the other edges (a diagonal over a U's mouth has a quarter point off it).
    for (double w : {0.25, 0.5, 0.75}) {
      Vec3 x = s.from + w * (s.to - s.from);
      double clearance = kClearOfOtherEdges * s.length * (w == 0.5 ? 1.0 : 0.5);
      if (project_on_face(impl, face, x).distance > kOffFaceTolerance * s.length + floor) across = false;
      for (int other : model.boundary({2, face}))
        if (across && other != a && other != b && project_on_edge(impl, other, x).distance < clearance) across = false;
      if (!across) break;
    }
    if (across) return s.length;
  }
  return INFINITY;
}

}  // namespace

double DesignModel::face_width(int face) const {
  const auto& edges = boundary({2, face});
  double best = INFINITY;
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      auto va = edge_vertices(edges[i]);
      auto vb = edge_vertices(edges[j]);
      bool share = va[0] == vb[0] || va[0] == vb[1] || va[1] == vb[0] || va[1] == vb[1];
      if (!share) best = std::min(best, across_distance(*this, *impl_, face, edges[i], edges[j], best));
    }
  return std::isfinite(best) ? best : hydraulic_diameter(face);
}

double DesignModel::volume(int volume) const {
  impl_->require({3, volume});
  const auto& faces = boundary({3, volume});
  const auto& sign = impl_->volume_face_sign.at(volume);
  double six_v = 0;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (const auto& t : impl_->face_triangles.at(faces[i])) {
      Vec3 a = impl_->point(t[0]), b = impl_->point(t[1]), c = impl_->point(t[2]);
      six_v += sign[i] * dot(a, cross(b, c));
    }
  return six_v / 6.0;
}

double DesignModel::measure(EntityKey e) const {
  switch (e.dim) {
    case 0: impl_->require(e); return 0.0;
    case 1: return edge_length(e.id);
    case 2: return face_area(e.id);
    case 3: return volume(e.id);
  }
  impl_->unknown(e);
}

double DesignModel::feature_size(EntityKey e) const {
  switch (e.dim) {
    case 0: impl_->require(e); return 0.0;
    case 1: return edge_length(e.id);
    case 2: return face_width(e.id);
    case 3: {
      double area = 0;
      for (int f : boundary(e)) area += face_area(f);
      return area > 0 ? 6 * volume(e.id) / area : 0.0;
    }
  }
  impl_->unknown(e);
}

Vec3 DesignModel::centroid(EntityKey e) const {
  impl_->require(e);
  Vec3 sum{0, 0, 0};
  double weight = 0;
  auto pt = [&](Index n) { return impl_->point(n); };
  switch (e.dim) {
    case 0: return vertex_point(e.id);
    case 1: {
      const auto& poly = edge_polyline(e.id);
      for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
        double w = distance(pt(poly[i]), pt(poly[i + 1]));
        sum = sum + (0.5 * w) * (pt(poly[i]) + pt(poly[i + 1]));
        weight += w;
      }
      if (weight <= 0) return pt(poly.front());
      break;
    }
    case 2: {
      for (const auto& t : face_triangles(e.id)) {
        Vec3 a = pt(t[0]), b = pt(t[1]), c = pt(t[2]);
        double w = 0.5 * norm(cross(b - a, c - a));
        sum = sum + (w / 3.0) * (a + b + c);
        weight += w;
      }
      if (weight <= 0) return pt(face_triangles(e.id).front()[0]);
      break;
    }
    default: {
      // Centroid of the enclosed solid: sum over the oriented boundary of
      // the tetrahedra (origin, a, b, c).
      const auto& faces = boundary(e);
      const auto& sign = impl_->volume_face_sign.at(e.id);
      for (std::size_t i = 0; i < faces.size(); ++i)
        for (const auto& t : impl_->face_triangles.at(faces[i])) {
          Vec3 a = pt(t[0]), b = pt(t[1]), c = pt(t[2]);
          double w = sign[i] * dot(a, cross(b, c)) / 6.0;
          sum = sum + (w / 4.0) * (a + b + c);
          weight += w;
        }
      if (std::abs(weight) <= 0) return {0, 0, 0};
      break;
    }
  }
  return (1.0 / weight) * sum;
}

}  // namespace pam
