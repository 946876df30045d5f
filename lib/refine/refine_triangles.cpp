#include "refine/refine_triangles.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <queue>

#include "core/error.h"
#include "geom/bounding_box.h"
#include "geom/predicates.h"
#include "lineage/insertion_weights.h"
#include "quality/simplex_metrics.h"
#include "simplex/simplex_geometry.h"
#include "simplex/tri_complex.h"
#include "simplex/tri_face_geometry.h"
#include "simplex/tri_flips.h"
#include "simplex/tri_locate.h"
#include "size/size_field.h"

namespace pam::refine {

using sizing::SizeField;

using simplex::TriComplex;
using simplex::TriFaceGeometry;
using simplex::TriFlipContext;
using simplex::TriLocated;
using simplex::TriLocation;
using simplex::TriSegment;
using simplex::corner_angle;
using simplex::flip_to_delaunay;
using simplex::inside_diametral_ball;
using simplex::keeps_orientation;
using simplex::locate;
using simplex::triangle_barycentric;
using simplex::triangle_circumcenter;
using simplex::triangle_normal;

namespace {

// Worst first; equal scores by lower triangle index.
struct Candidate {
  double score;
  Index tri;
  bool operator<(const Candidate& o) const { return score != o.score ? score < o.score : tri > o.tri; }
};

std::pair<Index, Index> side_key(Index a, Index b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }

// Attempts per triangle before it is left as it is (each attempt that splits
// a segment instead leaves the triangle alive and queued again).
constexpr int kMaxAttempts = 6;

// The largest ratio of a triangle's sides to their targets (> 1: oversized);
// with one H, its longest side / (1.5 H).
double tri_size_ratio(const TriComplex& c, const SizeField& f, const std::array<Index, 3>& v) {
  const Vec3 a = c.vec(v[0]), b = c.vec(v[1]), d = c.vec(v[2]);
  if (!f.per_node()) return f.ratio(std::max({distance(a, b), distance(b, d), distance(d, a)}), v[0], v[1]);
  return std::max({f.ratio(distance(a, b), v[0], v[1]), f.ratio(distance(b, d), v[1], v[2]),
                   f.ratio(distance(d, a), v[2], v[0])});
}

bool tri_oversized(const TriComplex& c, const SizeField& f, const std::array<Index, 3>& v) {
  if (!f.active()) return false;
  const Vec3 a = c.vec(v[0]), b = c.vec(v[1]), d = c.vec(v[2]);
  if (!f.per_node()) return f.too_long(std::max({distance(a, b), distance(b, d), distance(d, a)}), v[0], v[1]);
  return f.too_long(distance(a, b), v[0], v[1]) || f.too_long(distance(b, d), v[1], v[2]) ||
         f.too_long(distance(d, a), v[2], v[0]);
}

std::map<Ref, double> face_areas(const TriComplex& c) {
  std::map<Ref, double> area;
  for (Index t = 0; t < c.slots(); ++t) {
    if (!c.alive(t)) continue;
    const auto& v = c.tri(t).nodes;
    const Vec3 n = triangle_normal(c.vec(v[0]), c.vec(v[1]), c.vec(v[2]));
    area[c.tri(t).ref] += c.planar() ? 0.5 * n[2] : 0.5 * norm(n);
  }
  return area;
}

class TriangleRefiner {
 public:
  TriangleRefiner(TriComplex& c, const TriComplex& original, const MeshModel* model,
                  const RefineTriangleOptions& o, const Mesh& input, SizeField& size, TriangleRefineResult& out)
      : c_(c), original_(original), geometry_(model), o_(o), input_(input), size_(size), out_(out) {
    flips_.geometry = &geometry_;
    flips_.fold_angle = o.fold_angle;
    min_split_length_ = o.min_split_fraction * bounding_box_diagonal(c.coords());
    for (const auto& f : o.fixed_sides) fixed_.push_back(side_key(f[0], f[1]));
    std::sort(fixed_.begin(), fixed_.end());
  }

  double score(Index t) const {
    if (o_.criterion) return o_.criterion(c_, t, size_);
    const auto& v = c_.tri(t).nodes;
    const TriangleMetrics m = triangle_metrics(c_.point(v[0]), c_.point(v[1]), c_.point(v[2]), c_.planar());
    double s = m.radius_edge / o_.radius_edge;
    if (size_.active()) s = std::max(s, tri_size_ratio(c_, size_, v));
    return s;
  }

  // Step 1, restricted to sides of triangles over the bound: flipping
  // between two good triangles changes the mesh and repairs nothing: on
  // Figures 7 and 8 the restriction changed no insertion count and kept
  // more of the input triangles (docs/refine_triangles.md).
  // With a criterion, the flips start at the triangles it asks to refine and
  // spread to those they make: its witnesses (circumcircles) are then
  // Delaunay ones.
  std::int64_t swap_all() {
    std::vector<Index> start;
    if (o_.criterion) {
      for (Index t = 0; t < c_.slots(); ++t)
        if (c_.alive(t) && score(t) > 1) start.push_back(t);
    } else {
      flips_.only_over_radius_edge = o_.radius_edge;
    }
    c_.created().clear();
    const std::int64_t n = flip_to_delaunay(c_, start, flips_, 100 * static_cast<std::int64_t>(c_.slots()) + 1000);
    flips_.only_over_radius_edge = 0;
    c_.created().clear();
    return n;
  }

  // Insertions a size asks for on top: a triangle whose sides are r times
  // their target becomes about r^2 triangles, a node for every two; two
  // nodes per r^2 is a margin. Without sizing, 0.
  std::int64_t sizing_budget() const {
    if (!size_.active()) return 0;
    double nodes = 0;
    for (Index t = 0; t < c_.slots(); ++t) {
      if (!c_.alive(t)) continue;
      const double r = 1.5 * tri_size_ratio(c_, size_, c_.tri(t).nodes);
      if (r > 1.5) nodes += 2 * r * r;
    }
    return static_cast<std::int64_t>(std::min(nodes, 1e12));
  }

  void run() {
    TriangleRefineStats& st = out_.stats;
    for (Index t = 0; t < c_.slots(); ++t)
      if (c_.alive(t)) push(t);
    std::int64_t budget = o_.max_insertions;
    if (budget < 0) budget = 10 * static_cast<std::int64_t>(queue_.size()) + 1000 + sizing_budget();
    st.max_insertions = budget;
    while (!queue_.empty() && st.insertions() < budget && st.ran_away_from == kNoIndex) {
      const Candidate top = queue_.top();
      queue_.pop();
      const Index t = top.tri;
      if (!c_.alive(t)) continue;
      if (attempts_.size() <= static_cast<std::size_t>(t)) attempts_.resize(c_.slots() + 1024, 0);
      if (attempts_[t] >= kMaxAttempts) continue;
      if (at_input_angle(t)) {
        ++st.skipped_input_angles;
        continue;
      }
      ++attempts_[t];
      c_.created().clear();
      if (!refine_triangle(t)) {
        ++st.rejected;
        continue;
      }
      // Flips after the insertion, from the triangles it made.
      std::vector<Index> made = c_.created();
      c_.created().clear();
      const std::int64_t before = flips_.flips;
      flip_to_delaunay(c_, made, flips_, 100000);
      st.repair_flips += flips_.flips - before;
      std::vector<Index> fresh = c_.created();
      fresh.insert(fresh.end(), made.begin(), made.end());
      std::sort(fresh.begin(), fresh.end());
      fresh.erase(std::unique(fresh.begin(), fresh.end()), fresh.end());
      for (Index n : fresh)
        if (c_.alive(n)) push(n);
      if (c_.alive(t)) push(t);
    }
  }

 private:
  // True when t is bad for its angles only (not for its size) and its
  // smallest angle lies between two constrained sides.
  bool at_input_angle(Index t) const {
    const auto& v = c_.tri(t).nodes;
    const Vec3 p[3] = {c_.vec(v[0]), c_.vec(v[1]), c_.vec(v[2])};
    if (tri_oversized(c_, size_, v)) return false;
    int corner = 0;
    double smallest = INFINITY;
    for (int k = 0; k < 3; ++k) {
      const double a = corner_angle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
      if (a < smallest) {
        smallest = a;
        corner = k;
      }
    }
    // The two sides at node `corner` are sides corner+1 and corner+2.
    return c_.constrained(t, (corner + 1) % 3) && c_.constrained(t, (corner + 2) % 3);
  }

  void push(Index t) {
    const double s = score(t);
    if (s > 1) queue_.push({s, t});
  }

  bool inside_circumcircle(Index t, const Vec3& p) const {
    const auto& v = c_.tri(t).nodes;
    if (c_.planar()) {
      const double q[3] = {p[0], p[1], p[2]};
      return incircle(c_.point(v[0]), c_.point(v[1]), c_.point(v[2]), q) == Sign::Positive;
    }
    const Vec3 centre = triangle_circumcenter(c_.vec(v[0]), c_.vec(v[1]), c_.vec(v[2]));
    return distance(centre, p) < distance(centre, c_.vec(v[0])) * (1 - 1e-12);
  }

  // The constrained side (triangle, side) the would-be node p encroaches:
  // the triangles whose circumcircle holds p, reached from `seed` without
  // crossing a constrained side, are the ones the insertion would change,
  // and their constrained sides the segments it could encroach.
  std::pair<Index, int> encroached_segment(const std::vector<Index>& seeds, const Vec3& p) const {
    std::vector<Index> cavity;
    std::deque<Index> work;
    for (Index s : seeds) {
      cavity.push_back(s);
      work.push_back(s);
    }
    while (!work.empty()) {
      const Index t = work.front();
      work.pop_front();
      for (int k = 0; k < 3; ++k) {
        const auto s = c_.side(t, k);
        if (c_.constrained(t, k)) {
          if (!fixed(s[0], s[1]) && inside_diametral_ball(c_.vec(s[0]), c_.vec(s[1]), p)) return {t, k};
          continue;
        }
        const Index u = c_.tri(t).neighbours[k];
        if (u == kNoIndex || std::find(cavity.begin(), cavity.end(), u) != cavity.end()) continue;
        if (!inside_circumcircle(u, p)) continue;
        cavity.push_back(u);
        work.push_back(u);
      }
    }
    return {kNoIndex, -1};
  }

  bool refine_triangle(Index t) {
    const auto v = c_.tri(t).nodes;
    const Ref ref = c_.tri(t).ref;
    Vec3 centre = triangle_circumcenter(c_.vec(v[0]), c_.vec(v[1]), c_.vec(v[2]));
    if (!std::isfinite(centre[0]) || !std::isfinite(centre[1]) || !std::isfinite(centre[2])) return false;
    double moved = 0;
    if (!c_.planar()) centre = geometry_.project_to_face(ref, centre, &moved);
    const TriLocated at = locate(c_, t, centre);
    switch (at.where) {
      case TriLocation::Lost:
      case TriLocation::OnNode: return false;
      case TriLocation::Blocked:
        if (!fixed_side(at.tri, at.side)) return split_segment(at.tri, at.side);
        return !runs_away(t, at) && split_longest_side(t);
      case TriLocation::OnSide:
        if (fixed_side(at.tri, at.side)) return !runs_away(t, at) && split_longest_side(t);
        if (c_.constrained(at.tri, at.side)) return split_segment(at.tri, at.side);
        break;
      case TriLocation::Inside: break;
    }
    std::vector<Index> seeds{at.tri};
    if (at.where == TriLocation::OnSide && c_.tri(at.tri).neighbours[at.side] != kNoIndex)
      seeds.push_back(c_.tri(at.tri).neighbours[at.side]);
    const auto [enc_tri, enc_side] = encroached_segment(seeds, centre);
    if (enc_tri != kNoIndex) return split_segment(enc_tri, enc_side);

    const Index host = at.tri;
    const Index p = c_.add_node(centre);
    if (at.where == TriLocation::Inside) {
      const auto& w = c_.tri(host).nodes;
      const std::array<Index, 3> before[1] = {w};
      const std::array<Index, 3> after[3] = {{p, w[1], w[2]}, {w[0], p, w[2]}, {w[0], w[1], p}};
      if (!keeps_orientation(c_, before, after, c_.tri(host).ref, flips_)) {
        c_.pop_node();
        return split_longest_side(t);
      }
      record_lineage(p, lineage::InsertionKind::Interior, ref, host, nullptr, 0, moved);
      c_.split_triangle(host, p);
    } else {
      if (!side_split_is_valid(host, at.side, p)) {
        c_.pop_node();
        return split_longest_side(t);
      }
      record_lineage(p, lineage::InsertionKind::Interior, ref, host, nullptr, 0, moved);
      c_.split_side(host, at.side, p, 0);
    }
    out_.stats.max_projection = std::max(out_.stats.max_projection, moved);
    ++out_.stats.insertions_interior;
    return true;
  }

  // Would splitting side k of t (and of every other triangle on it) at node p give valid triangles?
  bool side_split_is_valid(Index t, int k, Index p) const {
    const auto [a, b] = c_.side(t, k);
    for (Index s : c_.triangles_on(a, b)) {
      const int j = c_.side_of(s, a, b);
      const Index z = c_.tri(s).nodes[j];
      const auto [x, y] = c_.side(s, j);
      const std::array<Index, 3> before[1] = {c_.tri(s).nodes};
      const std::array<Index, 3> after[2] = {{z, x, p}, {z, p, y}};
      if (!keeps_orientation(c_, before, after, c_.tri(s).ref, flips_)) return false;
    }
    return true;
  }

  // The fallback when the circumcentre cannot go in (on a curved face its
  // projection would tilt a new triangle too far): the midpoint of t's
  // longest side, on the model, as in longest-edge refinement (§5.1.1).
  bool split_longest_side(Index t) {
    int k = -1;
    double longest = -1;
    for (int i = 0; i < 3; ++i) {
      const auto s = c_.side(t, i);
      const double l = distance(c_.vec(s[0]), c_.vec(s[1]));
      if (l > longest && !fixed(s[0], s[1])) {
        longest = l;
        k = i;
      }
    }
    if (k < 0) return false;  // every side fixed
    if (c_.constrained(t, k)) return split_segment(t, k);
    const auto [a, b] = c_.side(t, k);
    const Ref ref = c_.tri(t).ref;
    double moved = 0;
    Vec3 m = 0.5 * (c_.vec(a) + c_.vec(b));
    if (!c_.planar()) m = geometry_.project_to_face(ref, m, &moved);
    const Index p = c_.add_node(m);
    if (!side_split_is_valid(t, k, p)) {
      c_.pop_node();
      return false;
    }
    record_lineage(p, lineage::InsertionKind::Interior, ref, t, nullptr, 0, moved);
    c_.split_side(t, k, p, 0);
    out_.stats.max_projection = std::max(out_.stats.max_projection, moved);
    ++out_.stats.insertions_interior;
    return true;
  }

  // Counts a circumcentre of t stopped by the fixed side at `at`: true (and
  // the refinement ends) when that side has stopped more than the options
  // allow.
  bool runs_away(Index t, const TriLocated& at) {
    if (o_.max_fixed_side_blocks <= 0) return false;
    const auto s = c_.side(at.tri, at.side);
    std::int64_t& n = fixed_blocks_[side_key(s[0], s[1])];
    if (++n <= o_.max_fixed_side_blocks) return false;
    out_.stats.ran_away_from = c_.tri(t).origin;
    return true;
  }

  bool fixed(Index a, Index b) const {
    return !fixed_.empty() && std::binary_search(fixed_.begin(), fixed_.end(), side_key(a, b));
  }
  bool fixed_side(Index t, int k) const {
    const auto s = c_.side(t, k);
    return fixed(s[0], s[1]);
  }

  bool split_segment(Index t, int k) {
    const auto [a, b] = c_.side(t, k);
    const Index seg = c_.segment(a, b);
    if (seg == kNoIndex || fixed(a, b)) return false;
    const Vec3 pa = c_.vec(a), pb = c_.vec(b);
    if (distance(pa, pb) < min_split_length_) {
      ++out_.stats.skipped_short_edges;
      return false;
    }
    const TriSegment s = c_.segments()[seg];
    double moved = 0;
    const Vec3 chord = 0.5 * (pa + pb);
    Vec3 m = s.ref != 0 ? geometry_.edge_midpoint(s.ref, pa, pb, &moved) : chord;
    Index p = c_.add_node(m);
    if (!side_split_is_valid(t, k, p)) {
      // The model edge bends the other way from the mesh here: the chord
      // midpoint keeps the mesh valid, and the node is reported unprojected.
      c_.pop_node();
      moved = 0;
      m = chord;
      p = c_.add_node(m);
      if (!side_split_is_valid(t, k, p)) {
        c_.pop_node();
        return false;
      }
    }
    const double ta = s.nodes[0] == a ? s.origin_parameter[0] : s.origin_parameter[1];
    const double tb = s.nodes[0] == a ? s.origin_parameter[1] : s.origin_parameter[0];
    const double parameter = 0.5 * (ta + tb);
    record_lineage(p, lineage::InsertionKind::BoundaryEdge, s.ref, t, &s, parameter, moved);
    c_.split_side(t, k, p, parameter);
    out_.stats.max_projection = std::max(out_.stats.max_projection, moved);
    ++out_.stats.insertions_edge;
    return true;
  }

  // Where node p (already added) sits in the input: the input triangle the
  // walk from the host's origin ends in, and its barycentric coordinates.
  void record_lineage(Index p, lineage::InsertionKind kind, Ref entity, Index host, const TriSegment* seg, double parameter,
                      double moved) {
    lineage::Insertion l;
    l.node = p;
    l.kind = kind;
    l.entity = entity;
    const Index origin = c_.tri(host).origin;
    const TriLocated at = locate(original_, origin, c_.vec(p));
    l.triangle = at.tri;
    l.triangle_barycentric = at.barycentric;
    if (l.triangle == kNoIndex) {
      // The walk ended nowhere: the input triangle the host descends from.
      const auto& w = original_.tri(origin).nodes;
      l.triangle = origin;
      l.triangle_barycentric = triangle_barycentric(original_.vec(w[0]), original_.vec(w[1]), original_.vec(w[2]), c_.vec(p));
    }
    if (seg) {
      l.edge = seg->origin;
      l.edge_parameter = parameter;
    }
    l.projected = moved > 0;
    out_.insertions.push_back(l);
    size_.add_node(input_weights(l, input_));
  }

  TriComplex& c_;
  const TriComplex& original_;
  TriFaceGeometry geometry_;
  const RefineTriangleOptions& o_;
  const Mesh& input_;
  SizeField& size_;
  TriangleRefineResult& out_;
  TriFlipContext flips_;
  std::priority_queue<Candidate> queue_;
  std::vector<int> attempts_;
  double min_split_length_ = 0;
  std::vector<std::pair<Index, Index>> fixed_;  // options' fixed sides, (lower, higher), sorted
  std::map<std::pair<Index, Index>, std::int64_t> fixed_blocks_;  // circumcentres each fixed side stopped
};

}  // namespace

TriangleQualityCount triangle_quality(const Mesh& mesh, double radius_edge_bound) {
  TriangleQualityCount q;
  const ElementBlock& tb = mesh.block(ElementType::Triangle);
  const bool planar = mesh.dimension == 2;
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const Index* v = tb.element(e);
    const TriangleMetrics m = triangle_metrics(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), planar);
    if (m.radius_edge > radius_edge_bound) ++q.over_bound;
    q.worst_radius_edge = std::max(q.worst_radius_edge, m.radius_edge);
    q.min_angle = std::min(q.min_angle, m.min_angle);
  }
  return q;
}

TriangleRefineResult refine_triangles(const Mesh& mesh, const MeshModel* model, const RefineTriangleOptions& o) {
  if (!(o.radius_edge > 0)) throw_bad_input("cannot refine triangles", "", 0, "the radius-edge bound must be positive");
  const bool planar = mesh.dimension == 2;
  TriComplex c = TriComplex::from_mesh(mesh, planar);
  const TriComplex original = c;
  TriangleRefineResult out;
  TriangleRefineStats& st = out.stats;
  st.planar = planar;
  st.triangles_before = c.slots();
  st.nodes_before = c.node_count();
  const TriangleQualityCount q0 = triangle_quality(mesh, o.radius_edge);
  st.bad_input = q0.over_bound;
  st.worst_radius_edge_before = q0.worst_radius_edge;
  st.min_angle_before = q0.min_angle;
  const std::map<Ref, double> area0 = face_areas(c);

  SizeField size = SizeField::of(mesh, o.size, o.size_map, &st.sizes_graded);
  TriangleRefiner refiner(c, original, model, o, mesh, size, out);
  auto count = [&](std::int64_t* bad, std::int64_t* oversized) {
    *bad = 0;
    *oversized = 0;
    for (Index t = 0; t < c.slots(); ++t) {
      if (!c.alive(t)) continue;
      const auto& v = c.tri(t).nodes;
      if (triangle_metrics(c.point(v[0]), c.point(v[1]), c.point(v[2]), planar).radius_edge > o.radius_edge) ++*bad;
      if (tri_oversized(c, size, v)) ++*oversized;
    }
  };
  count(&st.bad_before, &st.oversized_before);
  auto criterion_asks = [&] {
    if (!o.criterion) return false;
    for (Index t = 0; t < c.slots(); ++t)
      if (c.alive(t) && o.criterion(c, t, size) > 1) return true;
    return false;
  };
  // A mesh that already meets the target is left exactly as it is: the
  // flips of step 1 serve the refinement, not a mesh with nothing to repair.
  if (o.swap && (st.bad_before > 0 || st.oversized_before > 0 || criterion_asks())) {
    st.swap_flips = refiner.swap_all();
    count(&st.bad_before, &st.oversized_before);
  }
  if (o.insert) refiner.run();
  count(&st.bad_after, &st.oversized_after);

  out.mesh = c.to_mesh(mesh, &out.element_source);
  for (Index t = 0; t < c.slots(); ++t)
    if (c.alive(t)) out.triangle_origin.push_back(c.tri(t).origin);
  interpolate_point_data(out.mesh, mesh, out.insertions);
  out.node_size = size.output_sizes(out.mesh.node_count());
  const TriangleQualityCount q1 = triangle_quality(out.mesh, o.radius_edge);
  st.worst_radius_edge_after = q1.worst_radius_edge;
  st.min_angle_after = q1.min_angle;
  st.triangles_after = static_cast<std::int64_t>(out.mesh.block(ElementType::Triangle).size());
  st.nodes_after = c.node_count();
  for (Index t = 0; t < c.slots(); ++t) {
    if (!c.alive(t)) continue;
    if (t < c.input_count()) ++st.kept; else ++st.created;
  }
  st.removed = st.triangles_before - st.kept;
  const std::map<Ref, double> area1 = face_areas(c);
  for (const auto& [ref, before] : area0) {
    const auto it = area1.find(ref);
    FaceAreaChange f{ref, before, it == area1.end() ? 0.0 : it->second};
    st.max_relative_area_change = std::max(st.max_relative_area_change, std::abs(f.relative_change()));
    st.faces.push_back(f);
  }
  st.target_met = st.bad_after == 0 && st.oversized_after == 0;
  return out;
}

}  // namespace pam::refine
