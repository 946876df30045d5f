#include "refine/refine_tets.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/error.h"
#include "refine/cavity_insertion.h"
#include "refine/encroachment.h"
#include "refine/simplex_geometry.h"
#include "refine/sliver_removal.h"
#include "refine/tet_complex.h"
#include "refine/tet_walk.h"

namespace pam::refine {

const char* insertion_kind_name(InsertionKind k) {
  switch (k) {
    case InsertionKind::Interior: return "interior";
    case InsertionKind::BoundaryFace: return "boundary_face";
    case InsertionKind::BoundaryEdge: return "boundary_edge";
  }
  return "interior";
}

namespace {

// Worst first; equal scores by lower tet index.
struct Candidate {
  double score;
  Index tet;
  bool operator<(const Candidate& o) const { return score != o.score ? score < o.score : tet > o.tet; }
};

class Refiner {
 public:
  Refiner(TetComplex& c, const TetComplex& original, const MeshModel* model, const RefineOptions& o,
          RefineResult& out)
      : c_(c), original_(original), model_(model), o_(o), out_(out) {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (Index n = 0; n < c.node_count(); ++n)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], c.point(n)[k]);
        hi[k] = std::max(hi[k], c.point(n)[k]);
      }
    const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                  (hi[2] - lo[2]) * (hi[2] - lo[2]));
    min_split_length_ = o.min_split_fraction * diag;
  }

  // > 1 for a tet refinement must treat.
  double score(Index t) const {
    const Index* v = c_.tet(t);
    const double *a = c_.point(v[0]), *b = c_.point(v[1]), *d = c_.point(v[2]), *e = c_.point(v[3]);
    double s = tet_radius_edge(a, b, d, e) / o_.radius_edge;
    if (o_.size > 0) s = std::max(s, tet_longest_edge(a, b, d, e) / (1.5 * o_.size));
    return s;
  }

  void run() {
    RefineStats& st = out_.stats;
    for (Index t = 0; t < c_.tet_slots(); ++t) {
      if (!c_.alive(t)) continue;
      const double s = score(t);
      if (s > 1) queue_.push({s, t});
    }
    std::int64_t budget = o_.max_insertions;
    if (budget < 0) budget = 10 * static_cast<std::int64_t>(queue_.size()) + 1000;
    st.max_insertions = budget;
    while (!queue_.empty() && st.insertions() < budget) {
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
    }
  }

 private:
  bool refine_tet(Index t, bool last_try) {
    const Index* v = c_.tet(t);
    Point g{0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) g[i] += 0.25 * c_.point(v[k])[i];
    CavityRequest inside;
    inside.point = g;
    inside.forced = {t};
    // A tet that outlived its circumcentre's insertion twice (the mesh
    // around it is far from Delaunay) gets a point inside itself, its
    // centroid, which always has a valid cavity holding the tet.
    if (last_try) return insert(inside, InsertionKind::Interior, c_.tet_refs[t], g, kNoIndex);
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
    if (insert(rq, InsertionKind::Interior, c_.tet_refs[w.tet], cc, kNoIndex)) return true;
    rq.forced = {w.tet};
    if (insert(rq, InsertionKind::Interior, c_.tet_refs[w.tet], cc, kNoIndex)) return true;
    return insert(inside, InsertionKind::Interior, c_.tet_refs[t], g, kNoIndex);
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
    const Ref ref = c_.triangles[loc.triangle].ref;
    const Point p = project(EntityKey{2, ref}, cf);
    for (int attempt = 0; attempt < 2; ++attempt) {
      CavityRequest rq;
      rq.point = p;
      rq.surface_cavity = attempt == 0 ? sc : std::vector<Index>{loc.triangle};
      rq.forced = tets_on(rq.surface_cavity);
      if (insert(rq, InsertionKind::BoundaryFace, ref, cf, kNoIndex)) return true;
    }
    return false;
  }

  bool split_edge(Index e) {
    const ConstrainedEdge edge = c_.edges[e];
    const double *a = c_.point(edge.nodes[0]), *b = c_.point(edge.nodes[1]);
    if (std::sqrt(dist2(a, b)) < min_split_length_) {
      ++out_.stats.skipped_short_edges;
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
      if (insert(rq, InsertionKind::BoundaryEdge, edge.ref, mid, e)) return true;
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

  bool insert(const CavityRequest& rq, InsertionKind kind, Ref entity, const Point& flat, Index split_edge) {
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
    if (!insert_point(c_, rq, ws_, r)) return false;
    RefineStats& st = out_.stats;
    if (kind == InsertionKind::Interior) ++st.insertions_interior;
    if (kind == InsertionKind::BoundaryFace) ++st.insertions_face;
    if (kind == InsertionKind::BoundaryEdge) ++st.insertions_edge;
    st.max_projection = std::max(st.max_projection, std::sqrt(dist2(flat.data(), rq.point.data())));

    NodeLineage l;
    l.node = r.node;
    l.kind = kind;
    l.entity = entity;
    l.projected = projected && kind != InsertionKind::Interior;
    const WalkResult w = walk_to(original_, hint, flat.data());
    l.tet = w.tet != kNoIndex ? w.tet : w.blocked_tet != kNoIndex ? w.blocked_tet : hint;
    const Index* v = original_.tet(l.tet);
    l.tet_barycentric = tet_barycentric(original_.point(v[0]), original_.point(v[1]), original_.point(v[2]),
                                        original_.point(v[3]), flat.data());
    if (kind == InsertionKind::BoundaryFace) {
      // The input triangle of that tet nearest the point, when it has one.
      double best = INFINITY;
      for (int k = 0; k < 4; ++k) {
        const Index tri = original_.face_triangle(l.tet, k);
        if (tri == kNoIndex || original_.triangles[tri].input_index == kNoIndex) continue;
        const double off = std::abs(l.tet_barycentric[k]);
        if (off < best) {
          best = off;
          const SurfaceTriangle& s = original_.triangles[tri];
          l.triangle = s.input_index;
          l.triangle_barycentric = triangle_barycentric(original_.point(s.nodes[0]), original_.point(s.nodes[1]),
                                                        original_.point(s.nodes[2]), flat.data());
        }
      }
    }
    if (kind == InsertionKind::BoundaryEdge) {
      l.edge = origin;
      l.edge_parameter = edge_t;
    }
    out_.lineage.push_back(l);

    const Index first_new = r.created.empty() ? c_.tet_slots() : r.created.front();
    for (Index t = first_new; t < c_.tet_slots(); ++t) {
      if (!c_.alive(t)) continue;
      const double s = score(t);
      if (s > 1) queue_.push({s, t});
    }
    return true;
  }

  TetComplex& c_;
  const TetComplex& original_;
  const MeshModel* model_;
  const RefineOptions& o_;
  RefineResult& out_;
  CavityWorkspace ws_;
  std::priority_queue<Candidate> queue_;
  std::vector<std::uint8_t> attempts_;
  double min_split_length_ = 0;
  bool projected_ = false;
};

std::int64_t count_over(const TetComplex& c, double radius_edge, double size, std::int64_t* oversized) {
  std::int64_t bad = 0, big = 0;
  for (Index t = 0; t < c.tet_slots(); ++t) {
    if (!c.alive(t)) continue;
    const Index* v = c.tet(t);
    const double *a = c.point(v[0]), *b = c.point(v[1]), *d = c.point(v[2]), *e = c.point(v[3]);
    if (tet_radius_edge(a, b, d, e) > radius_edge) ++bad;
    if (size > 0 && tet_longest_edge(a, b, d, e) > 1.5 * size) ++big;
  }
  if (oversized) *oversized = big;
  return bad;
}

}  // namespace

RefineResult refine_tets(const Mesh& mesh, const MeshModel* model, const RefineOptions& o) {
  if (mesh.block(ElementType::Tetrahedron).empty())
    throw_bad_input("cannot refine", "", 0, "the mesh has no tetrahedra");
  if (!mesh.block(ElementType::Hexahedron).empty() || !mesh.block(ElementType::Quadrilateral).empty())
    throw_bad_input("cannot refine", "", 0, "the mesh has hexahedra or quadrilaterals; refine works on simplices");
  if (!(o.radius_edge > 0)) throw_bad_input("cannot refine", "", 0, "--radius-edge must be positive");

  RefineResult out;
  RefineStats& st = out.stats;
  TetComplex c = TetComplex::from_mesh(mesh);
  const TetComplex original = c;

  if (o.swap) {
    FlipContext ctx;
    ctx.rule = FlipRule::Delaunay;
    ctx.radius_edge_bound = o.radius_edge;
    // Only around the bad tets: flipping the whole mesh to Delaunay would
    // rewrite good tets that refinement has no reason to touch.
    std::vector<Index> start;
    for (Index t = 0; t < c.tet_slots(); ++t) {
      const Index* v = c.tet(t);
      const double *a = c.point(v[0]), *b = c.point(v[1]), *d = c.point(v[2]), *e = c.point(v[3]);
      const bool big = o.size > 0 && tet_longest_edge(a, b, d, e) > 1.5 * o.size;
      if (!big && tet_radius_edge(a, b, d, e) <= o.radius_edge) continue;
      start.push_back(t);
      for (int k = 0; k < 4; ++k)
        if (c.neighbor(t, k) != kNoIndex) start.push_back(c.neighbor(t, k));
    }
    if (!start.empty()) flip_until_stable(c, start, ctx, 20 * static_cast<std::int64_t>(c.live_tet_count()) + 100);
    st.swap_flips = ctx.counts;
  }
  st.bad_before = count_over(c, o.radius_edge, o.size, &st.oversized_before);
  if (o.insert) {
    Refiner r(c, original, model, o, out);
    r.run();
  }
  const bool slivers_on = o.sliver && o.min_dihedral > 0;
  if (slivers_on) {
    SliverOptions so;
    so.min_dihedral = o.min_dihedral;
    so.radius_edge_bound = o.radius_edge;
    so.seed = o.seed;
    const SliverStats ss = remove_slivers(c, so);
    st.slivers_before = ss.slivers_before;
    st.slivers_after = ss.slivers_after;
    st.sliver_flips = ss.flips;
    st.perturbations = ss.perturbations;
  }
  st.bad_after = count_over(c, o.radius_edge, o.size, &st.oversized_after);
  st.target_met = st.bad_after == 0 && st.oversized_after == 0 && (!slivers_on || st.slivers_after == 0);

  for (Index t = 0; t < c.input_tets; ++t)
    if (c.alive(t)) ++st.kept;
  st.removed = c.input_tets - st.kept;
  st.created = c.live_tet_count() - st.kept;
  out.mesh = c.to_mesh(mesh);
  return out;
}

}  // namespace pam::refine
