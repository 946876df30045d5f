#include "refine/refine_tets.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <queue>
#include <random>
#include <tuple>

#include "core/error.h"
#include "geom/bounding_box.h"
#include "lineage/insertion_weights.h"
#include "refine/encroachment.h"
#include "refine/floor_repair.h"
#include "refine/sliver_removal.h"
#include "simplex/cavity_insertion.h"
#include "simplex/simplex_geometry.h"
#include "simplex/tet_complex.h"
#include "simplex/tet_walk.h"
#include "size/local_edge_length.h"
#include "size/size_field.h"

namespace pam::refine {

using sizing::SizeField;
using sizing::local_edge_length;

using simplex::CavityRequest;
using simplex::CavityResult;
using simplex::CavityWorkspace;
using simplex::ConstrainedEdge;
using simplex::FlipContext;
using simplex::FlipRule;
using simplex::Point;
using simplex::QualityFloor;
using simplex::SurfaceTriangle;
using simplex::TetBlockQualityBuilder;
using simplex::TetComplex;
using simplex::TetFigures;
using simplex::TetQualityCache;
using simplex::WalkResult;
using simplex::dist2;
using simplex::flip_until_stable;
using simplex::grow_cavity;
using simplex::insert_point;
using simplex::tet_barycentric;
using simplex::tet_circumcenter;
using simplex::tet_longest_edge;
using simplex::tet_shortest_edge;
using simplex::to_point;
using simplex::triangle_normal;
using simplex::triangle_barycentric;
using simplex::triangle_circumcenter;
using simplex::walk_input;
using simplex::walk_to;

namespace {

constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// The largest ratio of a tet's edges to their targets (> 1: oversized).
// With one H, its longest edge / (1.5 H), as before size maps.
double tet_size_ratio(const TetComplex& c, const SizeField& f, const Index* v) {
  if (!f.per_node())
    return f.ratio(tet_longest_edge(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])), v[0], v[1]);
  double r = 0;
  for (const auto& e : kTetEdges)
    r = std::max(r, f.ratio(std::sqrt(dist2(c.point(v[e[0]]), c.point(v[e[1]]))), v[e[0]], v[e[1]]));
  return r;
}

bool tet_oversized(const TetComplex& c, const SizeField& f, const Index* v) {
  if (!f.active()) return false;
  if (!f.per_node())
    return f.too_long(tet_longest_edge(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])), v[0], v[1]);
  for (const auto& e : kTetEdges)
    if (f.too_long(std::sqrt(dist2(c.point(v[e[0]]), c.point(v[e[1]]))), v[e[0]], v[e[1]])) return true;
  return false;
}

// Worst first; equal scores by lower tet index.
constexpr int kBallCandidates = 8;

struct Candidate {
  double score;
  Index tet;
  bool operator<(const Candidate& o) const { return score != o.score ? score < o.score : tet > o.tet; }
};

class Refiner {
 public:
  // c must remember its input adjacency (lineage walks the input mesh).
  Refiner(TetComplex& c, TetQualityCache& quality, const MeshModel* model, const RefineOptions& o,
          const QualityFloor* floor, const Mesh& input, SizeField& size, RefineResult& out, bool allow_loose)
      : c_(c), quality_(quality), model_(model), o_(o), strict_(floor), floor_(floor), input_(input), size_(size),
        out_(out), allow_loose_(allow_loose) {
    if (floor) {
      relaxed_ = floor->relaxed(o.sliver ? o.min_dihedral : 0);
      // New tets may exceed the bound (they are queued and refined again),
      // but not by orders of magnitude, and may not be nearly flat: that is
      // what lets insertions feed on their own tets and never end (with
      // the limit on chains of them, loose_depth_). 2x instead of 4x left
      // a graded size map on the tests' cylinder unmet.
      last_resort_ = QualityFloor::none();
      last_resort_.max_radius_edge = 4 * floor->max_radius_edge;
      last_resort_.min_dihedral = std::min(0.5, floor->min_dihedral);
    }
    min_split_length_ = o.min_split_fraction * bounding_box_diagonal(c.coords);
    if (o.min_edge_fraction > 0) {
      local_ = SizeField(local_edge_length(input));
      // Each model edge's length and each model face's extent (the square
      // root of its area) as the input has them.
      for (const ConstrainedEdge& e : c.edges)
        if (e.alive) edge_feature_[e.ref] += std::sqrt(dist2(c.point(e.nodes[0]), c.point(e.nodes[1])));
      for (const SurfaceTriangle& tri : c.triangles)
        if (tri.alive)
          face_feature_[tri.ref] += 0.5 * norm(triangle_normal(to_point(c.point(tri.nodes[0])),
                                                               to_point(c.point(tri.nodes[1])),
                                                               to_point(c.point(tri.nodes[2]))));
      for (auto& [ref, area] : face_feature_) area = std::sqrt(area);
    }
  }

  // > 1 for a tet refinement must treat.
  double score(Index t) {
    if (o_.criterion) return o_.criterion(c_, t, size_);
    double s = quality_.at(t).radius_edge / o_.radius_edge;
    if (size_.active()) s = std::max(s, tet_size_ratio(c_, size_, c_.tet(t)));
    return s;
  }

  // Insertions a size map or H asks for on top: splitting a tet whose edges
  // are r times their target makes about r^3 tets of it, a node for every
  // five or six; four nodes per r^3 is a margin. Without sizing, 0.
  std::int64_t sizing_budget() const {
    if (!size_.active()) return 0;
    double nodes = 0;
    for (Index t = 0; t < c_.tet_slots(); ++t) {
      if (!c_.alive(t)) continue;
      const double r = 1.5 * tet_size_ratio(c_, size_, c_.tet(t));
      if (r > 1.5) nodes += 4 * r * r * r;
    }
    return static_cast<std::int64_t>(std::min(nodes, 1e12));
  }

  void run() {
    RefineStats& st = out_.stats;
    for (Index t = 0; t < c_.tet_slots(); ++t) {
      if (!c_.alive(t)) continue;
      const double s = score(t);
      if (s > 1) {
        queue_.push({s, t});
        mark_over(t);
      }
    }
    over_history_.push_back(over_count_);
    std::int64_t budget = o_.max_insertions;
    if (budget < 0) budget = 10 * static_cast<std::int64_t>(queue_.size()) + 1000 + sizing_budget();
    st.max_insertions = budget;
    if (queue_.empty()) return;
    st.stop = RefineStop::QueueEmpty;
    while (!queue_.empty()) {
      if (st.insertions() >= budget) {
        st.stop = RefineStop::Budget;
        break;
      }
      const Candidate top = queue_.top();
      queue_.pop();
      const Index t = top.tet;
      if (!c_.alive(t)) continue;
      if (attempts_.size() <= static_cast<std::size_t>(t)) attempts_.resize(c_.tet_slots() + 1024, 0);
      if (attempts_[t] >= 3) continue;
      ++attempts_[t];
      if (!refine_tet(t, attempts_[t] == 3)) {
        ++st.rejected;
        continue;
      }
      if (c_.alive(t)) queue_.push(top);
      if (no_progress()) {
        st.stop = RefineStop::NoProgress;
        break;
      }
    }
  }

  // Before sliver removal moves input nodes: where they are now, for the
  // lineage of insertions made after it.
  void remember_input_nodes() {
    input_coords_.assign(c_.coords.begin(), c_.coords.begin() + 3 * static_cast<std::ptrdiff_t>(c_.input_nodes));
  }

  // Sliver removal by insertion, for the slivers flips and moves left: the
  // candidate points of best_alternative around each (worst first), tried
  // dry under a floor that admits no new tet below D or over B (and the
  // strict floor's other figures), the best inserted; when none passes and
  // the sliver has faces on the boundary, the split of one of them under
  // that floor. Returns the insertions made.
  std::int64_t insert_for_slivers(const std::vector<Index>& slivers) {
    QualityFloor f = strict_ ? *strict_ : QualityFloor::none();
    f.max_radius_edge = o_.radius_edge;
    f.min_dihedral = std::max(f.min_dihedral, o_.min_dihedral);
    RefineStats& st = out_.stats;
    const std::int64_t before = st.insertions(), alternatives = st.alternatives;
    for (Index t : slivers) {
      if (!c_.alive(t) || quality_.at(t).min_dihedral >= o_.min_dihedral) continue;
      // D itself first; then any gain of a degree, which the next round's
      // flips, moves and insertions take on from there.
      QualityFloor partial = f;
      partial.min_dihedral = std::max(strict_ ? strict_->min_dihedral : 0.0, quality_.at(t).min_dihedral + 1);
      bool done = false;
      for (const QualityFloor* floor : {&f, &partial}) {
        if (done || floor->min_dihedral > f.min_dihedral) break;
        floor_ = floor;
        done = best_alternative(t);
        // A sliver lying on the boundary (on booster, a tet with two faces
        // on the bore, folded 13 degrees apart): the split of one of them.
        for (int k = 0; k < 4 && !done && c_.alive(t); ++k) {
          const Index tri = c_.face_triangle(t, k);
          done = tri != kNoIndex && split_triangle(tri);
        }
      }
    }
    floor_ = strict_;
    st.alternatives = alternatives;
    const std::int64_t made = st.insertions() - before;
    st.insertions_sliver += made;
    return made;
  }

 private:
  // The circumcentre (or the boundary piece it encroaches) first; when that
  // fails the floor or finds no valid cavity, the best of the alternatives.
  // Strict floor first; the relaxed one only when nothing passes it.
  // A tet that outlived two operations (a boundary split whose cavity
  // left it in place) goes to the alternatives, which always remove it.
  bool refine_tet(Index t, bool alternatives_only) {
    floor_ = strict_;
    if ((!alternatives_only && circumcentre_insertion(t)) || best_alternative(t)) return true;
    if (!strict_ || !o_.relaxed_floors) return false;
    floor_ = &relaxed_;
    const std::int64_t before = out_.stats.insertions();
    bool done = (!alternatives_only && circumcentre_insertion(t)) || best_alternative(t);
    out_.stats.relaxed += out_.stats.insertions() - before;
    if (!done) {
      // Last resort, so that the radius-edge target is still reached:
      // first without making anything worse than t (last_resort_for), then
      // with last_resort_'s loose bounds only, unless t itself comes of a
      // chain of such loose insertions. Counted in the report.
      const std::int64_t n = out_.stats.insertions();
      const QualityFloor tied = last_resort_for(t);
      floor_ = &tied;
      done = (!alternatives_only && circumcentre_insertion(t)) || best_alternative(t);
      if (!done && allow_loose_ && loose_depth(t) < kMaxLooseDepth) {
        floor_ = &last_resort_;
        done = (!alternatives_only && circumcentre_insertion(t)) || best_alternative(t);
      }
      out_.stats.unfloored += out_.stats.insertions() - n;
    }
    floor_ = strict_;
    return done;
  }

  // Loose last-resort insertions among the insertions that made tet t.
  int loose_depth(Index t) const {
    return static_cast<std::size_t>(t) < loose_depth_.size() ? loose_depth_[static_cast<std::size_t>(t)] : 0;
  }

  // The first last resort for tet t: validity, last_resort_'s loose
  // bounds, and no new tet worse than t itself: radius-edge at most max(B,
  // t's) and min dihedral at least min(the relaxed bound, t's).
  QualityFloor last_resort_for(Index t) {
    QualityFloor f = last_resort_;
    const TetFigures& q = quality_.at(t);
    f.max_radius_edge = std::min(f.max_radius_edge, std::max(o_.radius_edge, q.radius_edge));
    f.min_dihedral = std::max(f.min_dihedral, std::min(relaxed_.min_dihedral, q.min_dihedral));
    return f;
  }

  // The shortest edge an interior insertion refining t may make:
  // kMinEdgeFraction of the shortest edge of the input tet t comes from
  // (input nodes stay put while refinement runs), or of the size asked for
  // on t's edges when that is smaller. A circumcentre of a Delaunay cavity
  // is at least its circumradius from every node, but the input is not
  // Delaunay and the alternatives are not circumcentres: on booster
  // stretched 3x along X only, with no limit, interior points piled up
  // just below the end face, each making worse tets to refine, nearly all
  // under the strict floor, and the run did not end. With 0.2 of the
  // input's edge it ends by itself, in seconds (docs/refine.md gives both
  // runs). booster's pipeline at both sizes never comes this near (the
  // same bytes).
  static constexpr double kMinEdgeFraction = 0.2;
  double interior_min_edge(Index t) const {
    const Index* v = c_.tet(c_.tet_origin[static_cast<std::size_t>(t)]);
    double h = tet_shortest_edge(input_point(v[0]), input_point(v[1]), input_point(v[2]), input_point(v[3]));
    const Index* u = c_.tet(t);
    if (size_.active())
      for (const auto& e : kTetEdges) h = std::min(h, size_.target(u[e[0]], u[e[1]]));
    return std::max(kMinEdgeFraction * h, guard_length({u, 4}, kNoFeature));
  }

  // The short-edge guard (RefineOptions::min_edge_fraction): the shortest
  // edge an insertion refining the simplex of these nodes may make, that
  // fraction of the input's local edge length there (the smallest of the
  // nodes' local sizes; a new node has the one interpolated where it was
  // inserted), or of the size asked for on the simplex's edges, or of the
  // model edge's or face's own size (feature) when those are smaller: a
  // small model feature may ask for edges the input did not have.
  static constexpr double kNoFeature = INFINITY;
  double guard_length(std::span<const Index> nodes, double feature) const {
    if (!(o_.min_edge_fraction > 0)) return 0;
    const std::span<const double> local = local_.node_sizes();
    double h = INFINITY;
    for (Index n : nodes) h = std::min(h, local[static_cast<std::size_t>(n)]);
    if (size_.active())
      for (std::size_t i = 0; i < nodes.size(); ++i)
        for (std::size_t j = i + 1; j < nodes.size(); ++j) h = std::min(h, size_.target(nodes[i], nodes[j]));
    return o_.min_edge_fraction * std::min(h, feature);
  }
  double feature_of(const std::map<Ref, double>& features, Ref ref) const {
    const auto it = features.find(ref);
    return it != features.end() ? it->second : kNoFeature;
  }

  bool circumcentre_insertion(Index t) {
    const Index* v = c_.tet(t);
    const Point cc = tet_circumcenter(c_.point(v[0]), c_.point(v[1]), c_.point(v[2]), c_.point(v[3]));
    if (!std::isfinite(cc[0]) || !std::isfinite(cc[1]) || !std::isfinite(cc[2])) return false;
    const WalkResult w = walk_to(c_, t, cc.data());
    if (w.blocked_tet != kNoIndex) return split_triangle(c_.face_triangle(w.blocked_tet, w.blocked_face));
    if (w.tet == kNoIndex) return false;
    grow_cavity(c_, cc.data(), w.path, {}, ws_);
    const std::vector<Index> cavity = ws_.cavity;
    const std::vector<Index> tris = cavity_triangles(c_, cavity);
    const Index e = encroached_edge(c_, tris, cc.data());
    if (e != kNoIndex) return split_edge(e);
    const Index f = encroached_triangle(c_, tris, cc.data());
    if (f != kNoIndex) return split_triangle(f);
    CavityRequest rq;
    rq.point = cc;
    rq.forced = w.path;
    rq.min_edge = interior_min_edge(t);
    if (insert(rq, lineage::InsertionKind::Interior, c_.tet_refs[w.tet], cc, kNoIndex)) return true;
    rq.forced = {w.tet};
    return insert(rq, lineage::InsertionKind::Interior, c_.tet_refs[w.tet], cc, kNoIndex);
  }

  // Candidate interior points for a tet whose circumcentre did not do:
  // Üngör's off-centre, points drawn in the circumball (fixed seed), the
  // centroid, and the midpoint of its longest edge when that edge is free.
  // Each is tried dry; the one whose worst new tet has the largest min
  // dihedral is inserted. Candidates outside the region, or encroaching a
  // boundary piece, are skipped (the circumcentre route has split those).
  bool best_alternative(Index t) {
    const Index* v = c_.tet(t);
    const double* x[4] = {c_.point(v[0]), c_.point(v[1]), c_.point(v[2]), c_.point(v[3])};
    const Point cc = tet_circumcenter(x[0], x[1], x[2], x[3]);
    std::vector<Point> points;
    if (std::isfinite(cc[0]) && std::isfinite(cc[1]) && std::isfinite(cc[2])) {
      points.push_back(off_centre(x, cc));
      const double r = std::sqrt(dist2(cc.data(), x[0]));
      std::mt19937 rng(o_.seed * 2246822519u + static_cast<std::uint32_t>(t));
      for (int i = 0; i < kBallCandidates; ++i) {
        double d[3];
        do {
          for (double& di : d) di = static_cast<double>(rng()) / 2147483648.0 - 1.0;
        } while (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 1.0);
        points.push_back({cc[0] + r * d[0], cc[1] + r * d[1], cc[2] + r * d[2]});
      }
    }
    Point g{0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) g[i] += 0.25 * x[k][i];
    points.push_back(g);

    const double min_edge = interior_min_edge(t);
    double best_score = -1;
    CavityRequest best;
    for (const Point& p : points) {
      const WalkResult w = walk_to(c_, t, p.data());
      if (w.tet == kNoIndex) continue;
      CavityRequest rq;
      rq.point = p;
      rq.forced = w.path;
      rq.min_edge = min_edge;
      // Under the relaxed floor a point near the boundary may stay interior
      // even when it encroaches: the floor, not Shewchuk's rule, guards it.
      const double s = try_dry(rq, floor_ == strict_);
      if (s > best_score) {
        best_score = s;
        best = rq;
      }
    }
    {
      // The longest edge's midpoint, when the edge is on no constrained
      // face (its star closes inside the region).
      int longest = 0;
      for (int i = 1; i < 6; ++i)
        if (dist2(x[kTetEdges[i][0]], x[kTetEdges[i][1]]) > dist2(x[kTetEdges[longest][0]], x[kTetEdges[longest][1]]))
          longest = i;
      const Index a = v[kTetEdges[longest][0]], b = v[kTetEdges[longest][1]];
      if (!c_.edge_constrained(a, b)) {
        std::vector<Index> star;
        c_.edge_star(a, b, t, false, star);
        bool closed = true;
        for (Index s : star)
          for (int k = 0; k < 4; ++k) {
            const Index n = c_.tet(s)[k];
            if (n != a && n != b && c_.face_constrained(s, k)) closed = false;
          }
        if (closed) {
          CavityRequest rq;
          const double *pa = c_.point(a), *pb = c_.point(b);
          rq.point = {0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])};
          rq.forced = star;
          rq.min_edge = min_edge;
          const double s = try_dry(rq, false);
          if (s > best_score) {
            best_score = s;
            best = rq;
          }
        }
      }
    }
    if (best_score < 0) return false;
    best.floor = nullptr;
    ++out_.stats.alternatives;
    return insert(best, lineage::InsertionKind::Interior, c_.tet_refs[best.forced.front()], best.point, kNoIndex);
  }

  // The worst new tet's min dihedral when the request passes (dry), -1 when not.
  double try_dry(CavityRequest& rq, bool check_encroachment) {
    if (check_encroachment) {
      grow_cavity(c_, rq.point.data(), rq.forced, {}, ws_);
      const std::vector<Index> tris = cavity_triangles(c_, ws_.cavity);
      if (encroached_edge(c_, tris, rq.point.data()) != kNoIndex) return -1;
      if (encroached_triangle(c_, tris, rq.point.data()) != kNoIndex) return -1;
    }
    rq.floor = floor_;
    rq.dry_run = true;
    CavityResult r;
    const bool ok = insert_point(c_, rq, ws_, r);
    rq.dry_run = false;
    return ok ? r.worst_min_dihedral : -1;
  }

  // Üngör's off-centre: on the way from the circumcentre of the tet's face
  // with the shortest edge toward the tet's circumcentre, at the distance
  // from that face's corners that gives the tet (face, point) a radius-edge
  // of about B; the circumcentre itself when that is nearer.
  Point off_centre(const double* const x[4], const Point& cc) const {
    int e = 0;
    for (int i = 1; i < 6; ++i)
      if (dist2(x[kTetEdges[i][0]], x[kTetEdges[i][1]]) < dist2(x[kTetEdges[e][0]], x[kTetEdges[e][1]])) e = i;
    const int i = kTetEdges[e][0], j = kTetEdges[e][1];
    // Of the two faces holding the edge, the one with the smaller circumradius.
    Point best_fc{};
    double best_r2 = INFINITY;
    for (int k = 0; k < 4; ++k) {
      if (k == i || k == j) continue;
      const Point fc = triangle_circumcenter(x[i], x[j], x[k]);
      const double r2 = dist2(fc.data(), x[i]);
      if (r2 < best_r2) {
        best_r2 = r2;
        best_fc = fc;
      }
    }
    const double target = o_.radius_edge * std::sqrt(dist2(x[i], x[j]));
    const double rc = std::sqrt(dist2(cc.data(), x[i]));
    if (!(target < rc) || !std::isfinite(best_r2)) return cc;
    // Distance to the corners grows from sqrt(best_r2) at fc to rc at cc
    // along the segment; take the fraction where it reaches target.
    const double r0 = std::sqrt(best_r2);
    double f = (target - r0) / std::max(rc - r0, 1e-300);
    f = std::clamp(f, 0.0, 1.0);
    return {best_fc[0] + f * (cc[0] - best_fc[0]), best_fc[1] + f * (cc[1] - best_fc[1]),
            best_fc[2] + f * (cc[2] - best_fc[2])};
  }

  bool split_triangle(Index tri) {
    const SurfaceTriangle s = c_.triangles[tri];
    const Point cf = triangle_circumcenter(c_.point(s.nodes[0]), c_.point(s.nodes[1]), c_.point(s.nodes[2]));
    if (!std::isfinite(cf[0]) || !std::isfinite(cf[1]) || !std::isfinite(cf[2])) return false;
    const SurfaceLocation loc = locate_on_surface(c_, tri, cf.data());
    if (loc.edge != kNoIndex) return split_edge(loc.edge);
    if (loc.triangle == kNoIndex) return false;
    const Index seed[1] = {loc.triangle};
    const std::vector<Index> sc = surface_cavity(c_, seed, cf.data());
    const Index e = encroached_edge(c_, sc, cf.data());
    if (e != kNoIndex) return split_edge(e);
    const SurfaceTriangle under = c_.triangles[loc.triangle];
    const Ref ref = under.ref;
    const double min_edge = guard_length(under.nodes, feature_of(face_feature_, ref));
    const Point p = project(EntityKey{2, ref}, cf);
    for (int attempt = 0; attempt < 2; ++attempt) {
      CavityRequest rq;
      rq.point = p;
      rq.surface_cavity = attempt == 0 ? sc : std::vector<Index>{loc.triangle};
      rq.forced = tets_on(rq.surface_cavity);
      rq.min_edge = min_edge;
      if (insert(rq, lineage::InsertionKind::BoundaryFace, ref, cf, kNoIndex)) return true;
    }
    return false;
  }

  bool split_edge(Index e) {
    const ConstrainedEdge edge = c_.edges[e];
    const double *a = c_.point(edge.nodes[0]), *b = c_.point(edge.nodes[1]);
    const double length = std::sqrt(dist2(a, b));
    if (length < min_split_length_) {
      ++out_.stats.skipped_short_edges;
      return false;
    }
    const double min_edge = guard_length(edge.nodes, feature_of(edge_feature_, edge.ref));
    if (0.5 * length < min_edge) {
      ++out_.stats.guarded_edge_splits;
      return false;
    }
    const Point mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
    const Index t0 = tet_with_edge(c_, edge.nodes[0], edge.nodes[1]);
    if (t0 == kNoIndex) return false;
    std::vector<Index> star;
    c_.edge_star(edge.nodes[0], edge.nodes[1], t0, true, star);
    std::vector<Index> seeds;
    for (Index t : star) {
      const int ia = c_.slot_of(t, edge.nodes[0]), ib = c_.slot_of(t, edge.nodes[1]);
      for (int k = 0; k < 4; ++k) {
        const Index tri = c_.face_triangle(t, k);
        if (k != ia && k != ib && tri != kNoIndex && std::find(seeds.begin(), seeds.end(), tri) == seeds.end())
          seeds.push_back(tri);
      }
    }
    const Point p = project(EntityKey{1, edge.ref}, mid);
    const std::vector<Index> sc = surface_cavity(c_, seeds, mid.data());
    for (int attempt = 0; attempt < 2; ++attempt) {
      CavityRequest rq;
      rq.point = p;
      rq.surface_cavity = attempt == 0 ? sc : seeds;
      rq.forced = tets_on(rq.surface_cavity);
      for (Index t : star)
        if (std::find(rq.forced.begin(), rq.forced.end(), t) == rq.forced.end()) rq.forced.push_back(t);
      rq.split_edge = e;
      rq.min_edge = min_edge;
      if (insert(rq, lineage::InsertionKind::BoundaryEdge, edge.ref, mid, e)) return true;
    }
    return false;
  }

  // The tets on either side of the triangles.
  std::vector<Index> tets_on(const std::vector<Index>& tris) const {
    std::vector<Index> out;
    for (Index tri : tris) {
      const Index t = c_.triangles[tri].tet;
      if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
      for (int k = 0; k < 4; ++k)
        if (c_.face_triangle(t, k) == tri) {
          const Index n = c_.neighbor(t, k);
          if (n != kNoIndex && std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
        }
    }
    return out;
  }

  // Onto the model entity when it has design geometry; unchanged otherwise
  // (no model, a split face of a virtual partition, a derived face ref 0).
  Point project(EntityKey key, const Point& p) {
    projected_ = false;
    if (!model_ || key.id == 0 || !model_->has(key) || !model_->has_geometry(key)) return p;
    const Projection pr = model_->project(key, Vec3{p[0], p[1], p[2]});
    projected_ = true;
    return {pr.point[0], pr.point[1], pr.point[2]};
  }

  bool insert(const CavityRequest& rq, lineage::InsertionKind kind, Ref entity, const Point& flat, Index split_edge) {
    const bool projected = projected_;
    // Lineage needs the edge before the split replaces it.
    std::array<Index, 2> origin{kNoIndex, kNoIndex};
    double edge_t = 0;
    if (split_edge != kNoIndex) {
      const ConstrainedEdge& e = c_.edges[split_edge];
      origin = e.origin;
      const double *a = c_.point(origin[0]), *b = c_.point(origin[1]);
      double num = 0, den = 0;
      for (int k = 0; k < 3; ++k) {
        num += (flat[k] - a[k]) * (b[k] - a[k]);
        den += (b[k] - a[k]) * (b[k] - a[k]);
      }
      edge_t = den > 0 ? num / den : 0;
    }
    const Index hint = c_.tet_origin[rq.forced.front()];
    CavityResult r;
    CavityRequest floored = rq;
    floored.floor = floor_;
    floored.dry_run = false;
    if (!insert_point(c_, floored, ws_, r)) return false;
    // The new tets' figures as the insertion measured them: scoring them
    // below would measure them again.
    for (std::size_t i = 0; i < r.created.size(); ++i) quality_.set(r.created[i], r.created_metrics[i]);
    RefineStats& st = out_.stats;
    int depth = floor_ == &last_resort_ ? 1 : 0;
    int inherited = 0;
    for (Index t : r.removed) inherited = std::max(inherited, loose_depth(t));
    depth = std::min(depth + inherited, 255);
    if (depth > 0 || !loose_depth_.empty()) {
      loose_depth_.resize(static_cast<std::size_t>(c_.tet_slots()), 0);
      for (Index t : r.created) loose_depth_[static_cast<std::size_t>(t)] = static_cast<std::uint8_t>(depth);
    }
    if (kind == lineage::InsertionKind::Interior) ++st.insertions_interior;
    if (kind == lineage::InsertionKind::BoundaryFace) ++st.insertions_face;
    if (kind == lineage::InsertionKind::BoundaryEdge) ++st.insertions_edge;
    st.max_projection = std::max(st.max_projection, std::sqrt(dist2(flat.data(), rq.point.data())));

    lineage::Insertion l;
    l.node = r.node;
    l.kind = kind;
    l.entity = entity;
    l.projected = projected && kind != lineage::InsertionKind::Interior;
    // In the input mesh: its tets are still in c_ as they were, and so are
    // its nodes until sliver removal moves some (then input_coords_ keeps
    // where they were).
    const WalkResult w = input_coords_.empty() ? walk_input(c_, hint, flat.data())
                                               : walk_input(c_, input_coords_, hint, flat.data());
    l.tet = w.tet != kNoIndex ? w.tet : w.blocked_tet != kNoIndex ? w.blocked_tet : hint;
    const Index* v = c_.tet(l.tet);
    l.tet_barycentric = tet_barycentric(input_point(v[0]), input_point(v[1]), input_point(v[2]),
                                        input_point(v[3]), flat.data());
    if (kind == lineage::InsertionKind::BoundaryFace) {
      // The input triangle of that tet nearest the point, when it has one.
      double best = INFINITY;
      for (int k = 0; k < 4; ++k) {
        const Index tri = c_.face_triangle(l.tet, k);
        if (tri == kNoIndex || c_.triangles[tri].input_index == kNoIndex) continue;
        const double off = std::abs(l.tet_barycentric[k]);
        if (off < best) {
          best = off;
          const SurfaceTriangle& s = c_.triangles[tri];
          l.triangle = s.input_index;
          l.triangle_barycentric = triangle_barycentric(input_point(s.nodes[0]), input_point(s.nodes[1]),
                                                        input_point(s.nodes[2]), flat.data());
        }
      }
    }
    if (kind == lineage::InsertionKind::BoundaryEdge) {
      l.edge = origin;
      l.edge_parameter = edge_t;
    }
    out_.insertions.push_back(l);
    // Sized before its tets are scored.
    const lineage::NodeWeights weights = input_weights(l, input_);
    size_.add_node(weights);
    local_.add_node(weights);

    for (Index t : r.removed)
      if (static_cast<std::size_t>(t) < over_.size() && over_[static_cast<std::size_t>(t)]) --over_count_;
    const Index first_new = r.created.empty() ? c_.tet_slots() : r.created.front();
    for (Index t = first_new; t < c_.tet_slots(); ++t) {
      if (!c_.alive(t)) continue;
      const double s = score(t);
      if (s > 1) {
        queue_.push({s, t});
        mark_over(t);
      }
    }
    return true;
  }

  // The early stop (RefineOptions::progress_window): the last W insertions
  // took fewer than W / 2 tets off the count over the bound while more
  // than that were left at their start (or did not clear it, when fewer
  // were). Not with a size: splitting an oversized tet makes several that
  // are still over their size, so that count may grow while refinement
  // converges.
  bool no_progress() {
    over_history_.push_back(over_count_);
    const std::int64_t w = o_.progress_window;
    if (w <= 0 || size_.active() || static_cast<std::int64_t>(over_history_.size()) <= w) return false;
    const std::int64_t before = over_history_[over_history_.size() - 1 - static_cast<std::size_t>(w)];
    return before - over_count_ < std::min(w / 2, before);
  }

  // Tet t is over the bound (or its size): counted until an insertion removes it.
  void mark_over(Index t) {
    if (over_.size() <= static_cast<std::size_t>(t)) over_.resize(static_cast<std::size_t>(c_.tet_slots()) + 1024, 0);
    over_[static_cast<std::size_t>(t)] = 1;
    ++over_count_;
  }

  // An input node where the input had it.
  const double* input_point(Index n) const {
    return input_coords_.empty() ? c_.point(n) : input_coords_.data() + 3 * static_cast<std::size_t>(n);
  }

  TetComplex& c_;
  TetQualityCache& quality_;
  const MeshModel* model_;
  const RefineOptions& o_;
  const QualityFloor* strict_;
  const QualityFloor* floor_;  // the one in force: strict_, &relaxed_ or a last resort
  QualityFloor relaxed_;
  QualityFloor last_resort_;  // validity + loose sanity bounds; last_resort_for(t) adds t's figures
  const Mesh& input_;
  SizeField& size_;
  RefineResult& out_;
  const bool allow_loose_;  // the loose step of the last resort (refine_tets runs without it on a miss)
  CavityWorkspace ws_;
  std::priority_queue<Candidate> queue_;
  std::vector<std::uint8_t> attempts_;
  // Per tet slot: loose last-resort insertions in the making of the tet
  // (the most along any chain of cavities it descends from). A chain may
  // hold kMaxLooseDepth of them. Unlimited, the last resort fed on its own
  // tets: on booster stretched 3x each new tet was worse than the one it
  // replaced, nodes piled up around one point, and refine ran for minutes
  // toward its insertion budget (docs/refine.md).
  static constexpr int kMaxLooseDepth = 2;
  std::vector<std::uint8_t> loose_depth_;
  double min_split_length_ = 0;
  bool projected_ = false;
  std::vector<double> input_coords_;  // the input nodes' coordinates, once sliver removal may move them
  // The short-edge guard's measures: the input's local edge length per node
  // (new nodes interpolated), each model edge's length and each model
  // face's extent by ref.
  SizeField local_;
  std::map<Ref, double> edge_feature_, face_feature_;
  // The early stop's count: live tets over the bound or their size (flags
  // per slot), and the count after each insertion (the first entry: before
  // any).
  std::vector<std::uint8_t> over_;
  std::int64_t over_count_ = 0;
  std::vector<std::int64_t> over_history_;
};

std::int64_t count_over(const TetComplex& c, TetQualityCache& quality, double radius_edge, const SizeField& size,
                        std::int64_t* oversized) {
  std::int64_t bad = 0, big = 0;
  for (Index t = 0; t < c.tet_slots(); ++t) {
    if (!c.alive(t)) continue;
    if (quality.at(t).radius_edge > radius_edge) ++bad;
    if (tet_oversized(c, size, c.tet(t))) ++big;
  }
  if (oversized) *oversized = big;
  return bad;
}

}  // namespace

const char* refine_stop_name(RefineStop s) {
  switch (s) {
    case RefineStop::NotRun: return "not run";
    case RefineStop::QueueEmpty: return "no tet left to refine";
    case RefineStop::Budget: return "insertion budget reached";
    case RefineStop::NoProgress: return "no progress";
    case RefineStop::GaveUp: return "gave up";
  }
  return "?";
}

RefineResult refine_tets(const Mesh& mesh, const MeshModel* model, const RefineOptions& o) {
  return refine_tets(mesh, [model] { return model; }, o);
}

namespace {

// Rounds of sliver insertion, each followed by flips and moves again.
constexpr int kSliverInsertionRounds = 3;

// One run of the four steps; allow_loose: the last resort's loose step.
RefineResult refine_run(const Mesh& mesh, const std::function<const MeshModel*()>& model_when_needed,
                        const RefineOptions& o, bool allow_loose) {
  if (mesh.block(ElementType::Tetrahedron).empty())
    throw_bad_input("cannot refine", "", 0, "the mesh has no tetrahedra");
  if (!mesh.block(ElementType::Hexahedron).empty() || !mesh.block(ElementType::Quadrilateral).empty())
    throw_bad_input("cannot refine", "", 0, "the mesh has hexahedra or quadrilaterals; refine works on simplices");
  if (!(o.radius_edge > 0)) throw_bad_input("cannot refine", "", 0, "--radius-edge must be positive");

  RefineResult out;
  RefineStats& st = out.stats;
  SizeField size = SizeField::of(mesh, o.size, o.size_map, &st.sizes_graded);
  TetComplex c = TetComplex::from_mesh(mesh, o.threads);
  c.remember_input_adjacency();
  TetQualityCache quality(c, o.threads);
  out.floor = o.quality_floor ? QualityFloor::of(c, quality, o.radius_edge) : QualityFloor::none();
  const QualityFloor* floor = o.quality_floor ? &out.floor : nullptr;

  if (o.swap) {
    FlipContext ctx;
    ctx.rule = FlipRule::Quality;
    ctx.radius_edge_bound = o.radius_edge;
    ctx.floor = floor;
    // Only the bad tets, and only flips that lower their worst radius-edge:
    // a Delaunay pass would rewrite good tets refinement has no reason to touch.
    std::vector<Index> start;
    for (Index t = 0; t < c.tet_slots(); ++t) {
      if (o.criterion) {
        if (c.alive(t) && o.criterion(c, t, size) > 1) start.push_back(t);
        continue;
      }
      if (!tet_oversized(c, size, c.tet(t)) && quality.at(t).radius_edge <= o.radius_edge) continue;
      start.push_back(t);
    }
    // With a criterion, Delaunay flips from the tets it asks for: their
    // circumspheres, its witnesses, are then Delaunay ones.
    if (o.criterion) ctx.rule = FlipRule::Delaunay;
    if (!start.empty()) flip_until_stable(c, start, ctx, 20 * static_cast<std::int64_t>(c.live_tet_count()) + 100);
    st.swap_flips = ctx.counts;
  }
  st.bad_before = count_over(c, quality, o.radius_edge, size, &st.oversized_before);
  const MeshModel* model = model_when_needed();
  std::optional<Refiner> refiner;
  if (o.insert) {
    refiner.emplace(c, quality, model, o, floor, mesh, size, out, allow_loose);
    refiner->run();
  }
  // Insertion stopped making headway and left more tets over the bound
  // than it started from: nothing after it reaches the target (RefineOptions::give_up).
  const bool gave_up = refiner && o.give_up && st.stop == RefineStop::NoProgress &&
                       count_over(c, quality, o.radius_edge, size, nullptr) > st.bad_before;
  if (gave_up) st.stop = RefineStop::GaveUp;
  const bool slivers_on = o.sliver && o.min_dihedral > 0;
  SliverOptions so;
  so.min_dihedral = o.min_dihedral;
  so.radius_edge_bound = o.radius_edge;
  so.seed = o.seed;
  so.floor = floor;
  so.quality = &quality;
  so.model = model;
  FailedSearches failed_searches;
  so.failed = &failed_searches;
  const auto remove = [&] {
    const SliverStats ss = remove_slivers(c, so);
    st.sliver_flips.flip23 += ss.flips.flip23;
    st.sliver_flips.flip32 += ss.flips.flip32;
    st.sliver_flips.edge_removal += ss.flips.edge_removal;
    st.perturbations += ss.perturbations;
    st.boundary_perturbations += ss.boundary_perturbations;
    return ss;
  };
  // Flips and moves, then insertion for what they left, then flips and
  // moves again around the new nodes; a few rounds while insertions are made.
  const auto sliver_rounds = [&] {
    const std::int64_t before = remove().slivers_before;
    for (int round = 0; round < kSliverInsertionRounds && refiner; ++round) {
      const std::vector<Index> left = sliver_tets(c, quality, o.min_dihedral);
      if (left.empty() || refiner->insert_for_slivers(left) == 0) break;
      remove();
    }
    return before;
  };
  if (slivers_on && gave_up) {
    st.slivers_before = count_slivers(c, quality, o.min_dihedral);
  } else if (slivers_on) {
    if (refiner) refiner->remember_input_nodes();
    st.slivers_before = sliver_rounds();
  }
  if (floor && !gave_up) {
    // Insertions under the relaxed floor, or none, may have left tets below
    // the input's worst figures; move their free nodes back above them,
    // first making no sliver below D that was not there; when that leaves
    // some below the floor, without that limit, and then the slivers'
    // rounds again (which keep the floor).
    FloorRepairOptions fo;
    fo.radius_edge_bound = o.radius_edge;
    fo.seed = o.seed;
    fo.min_dihedral_bound = slivers_on ? o.min_dihedral : 0;
    FloorRepairStats fs = repair_floor(c, quality, *floor, fo);
    st.floor_failing_before_repair = fs.failing_before;
    st.floor_repair_moves = fs.moves;
    if (fs.failing_after > 0 && slivers_on) {
      fo.min_dihedral_bound = 0;
      fs = repair_floor(c, quality, *floor, fo);
      st.floor_repair_moves += fs.moves;
      if (fs.moves > 0) sliver_rounds();
    }
    st.floor_failing_after = fs.failing_after;
  }
  st.bad_after = count_over(c, quality, o.radius_edge, size, &st.oversized_after);
  // The target is D itself: a sliver the input already had and nothing
  // could lift is still a sliver the gate after refine fails. The bound
  // min(D, the input's worst) is reported beside it (what refine could not
  // lift above the input's own worst).
  st.sliver_bound = o.quality_floor ? std::min(o.min_dihedral, out.floor.min_dihedral) : o.min_dihedral;
  if (slivers_on) {
    st.slivers_after = count_slivers(c, quality, o.min_dihedral);
    st.slivers_below_bound = count_slivers(c, quality, st.sliver_bound);
  }
  for (Index t = 0; t < c.tet_slots(); ++t) {
    if (!c.alive(t)) continue;
    st.worst_radius_edge_after = std::max(st.worst_radius_edge_after, quality.at(t).radius_edge);
    st.worst_min_dihedral_after = std::min(st.worst_min_dihedral_after, quality.at(t).min_dihedral);
    if (size.active()) st.worst_size_ratio_after = std::max(st.worst_size_ratio_after, tet_size_ratio(c, size, c.tet(t)));
  }
  st.target_met = st.bad_after == 0 && st.oversized_after == 0 && st.slivers_after == 0;

  for (Index t = 0; t < c.input_tets; ++t)
    if (c.alive(t)) ++st.kept;
  st.removed = c.input_tets - st.kept;
  st.created = c.live_tet_count() - st.kept;
  out.mesh = c.to_mesh(mesh, &out.element_source);
  interpolate_point_data(out.mesh, mesh, out.insertions);
  out.node_size = size.output_sizes(out.mesh.node_count());

  if (o.report_quality) {
    // The report's figures, in the blocks' element order: input tets as they
    // were, output tets as they are now (survivors first, then new ones).
    const std::vector<Ref>& input_refs = mesh.block(ElementType::Tetrahedron).refs;
    TetBlockQualityBuilder block(static_cast<std::size_t>(std::max(c.input_tets, c.live_tet_count())));
    for (Index t = 0; t < c.input_tets; ++t) block.add(quality.input(t), input_refs[t]);
    out.quality_before = block.finish(o.threads);
    for (Index t = 0; t < c.tet_slots(); ++t)
      if (c.alive(t)) block.add(quality.at(t), c.tet_refs[t]);
    out.quality_after = block.finish(o.threads);
  }
  return out;
}

// Lexicographic, smaller is better: tets left under the input's worst
// figures at all, then tets over B or their size, then slivers under D.
std::tuple<bool, std::int64_t, std::int64_t> shortfall(const RefineStats& s) {
  return {s.floor_failing_after > 0, s.bad_after + s.oversized_after, s.slivers_after};
}

}  // namespace

RefineResult refine_tets(const Mesh& mesh, const std::function<const MeshModel*()>& model_when_needed,
                         const RefineOptions& o) {
  RefineResult first = refine_run(mesh, model_when_needed, o, true);
  // The loose last resort is there to reach B; when it did not, and left
  // tets under the floor that the repair could not lift, refine runs again
  // without it and keeps the better result: on the pipeline's smoothed
  // copies far from their new model (booster stretched 3x along X, 4x
  // along X and Z; bracket hole15) the run without it leaves fewer tets
  // over B and better worst figures (docs/refine.md's table). Where it
  // reaches B (the tests' cylinder, displaced box and graded size map,
  // booster at 0.5x) the first run stands.
  const RefineStats& s = first.stats;
  if (s.target_met || s.floor_failing_after == 0 || s.unfloored == 0 || s.stop == RefineStop::GaveUp) return first;
  RefineResult second = refine_run(mesh, model_when_needed, o, false);
  if (shortfall(second.stats) >= shortfall(first.stats)) {
    first.stats.loose_rerun = true;
    return first;
  }
  second.stats.loose_rerun = true;
  second.stats.loose_rerun_kept = true;
  return second;
}

}  // namespace pam::refine
