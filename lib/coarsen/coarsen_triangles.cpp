#include "coarsen/coarsen_triangles.h"

#include <algorithm>
#include <map>

#include "coarsen/collapse_candidates.h"
#include "coarsen/collapse_qualities.h"
#include "coarsen/collapse_rules.h"
#include "coarsen/collapse_topology.h"
#include "core/sort_unique.h"
#include "geom/predicates.h"
#include "quality/simplex_metrics.h"
#include "simplex/simplex_geometry.h"
#include "simplex/tri_complex.h"
#include "simplex/tri_face_geometry.h"
#include "simplex/tri_flips.h"

namespace pam::coarsen {

using simplex::TriComplex;
using simplex::TriFaceGeometry;
using simplex::TriFlipContext;
using simplex::flip_to_delaunay;
using simplex::keeps_orientation;

namespace {

CoarsenQuality measure(const TriComplex& c, const QualityBounds& b, std::map<Ref, long double>* areas) {
  CoarsenQuality q;
  for (Index t = 0; t < c.slots(); ++t) {
    if (!c.alive(t)) continue;
    const auto& v = c.tri(t).nodes;
    const double *p0 = c.point(v[0]), *p1 = c.point(v[1]), *p2 = c.point(v[2]);
    ++q.elements;
    if (c.planar() ? orient2d(p0, p1, p2) != Sign::Positive : collinear3d(p0, p1, p2)) ++q.inverted;
    const TriangleMetrics m = triangle_metrics(p0, p1, p2, c.planar());
    q.worst_radius_edge = std::max(q.worst_radius_edge, m.radius_edge);
    q.min_angle = std::min(q.min_angle, m.min_angle);
    if (m.radius_edge > b.radius_edge) ++q.over_radius_edge;
    if (areas) (*areas)[c.tri(t).ref] += m.area;
  }
  return q;
}

struct Attempt {
  bool edge = true;  // false: the two nodes are no longer joined (an earlier collapse); nothing is counted
  Rejection why = Rejection::None;
  TriCollapse col;
  CavityFigures after;
};

class TriCoarsener {
 public:
  TriCoarsener(TriComplex& c, const NodeClasses& classes, const EdgeTargets& targets, const QualityBounds& bounds,
               const CavityFigures& mesh, const TriFlipContext& fold, CoarsenStats& stats,
               std::vector<Index>& merged_into)
      : c_(c), classes_(classes), targets_(targets), bounds_(bounds), mesh_(mesh), fold_(fold), stats_(stats),
        merged_into_(merged_into) {}

  void evaluate(Index removed, Index kept, Attempt& at) {
    at.why = Rejection::None;
    at.edge = tri_collapse(c_, removed, kept, at.col);
    if (!at.edge) return;
    at.why = check_collapse_class(classes_.entity[static_cast<std::size_t>(removed)],
                                  classes_.entity[static_cast<std::size_t>(kept)], edge_entity(c_, removed, kept));
    if (at.why != Rejection::None) return;
    for (const auto& t : at.col.filling)
      if (exposes_boundary_entity(classes_, t.nodes)) {
        at.why = Rejection::Exposure;
        return;
      }
    if (!tri_link_condition(c_, at.col)) {
      at.why = Rejection::Link;
      return;
    }
    if (makes_long_edge(c_, at.col, targets_)) {
      at.why = Rejection::LongEdge;
      return;
    }
    at.after = figures_after(c_, at.col);
    if (!at.after.valid) {
      at.why = Rejection::Inverted;
      return;
    }
    if (!c_.planar() && !keeps_faces(at.col)) {
      at.why = Rejection::Fold;
      return;
    }
    if (!admits(figures_before(c_, at.col), at.after, bounds_, mesh_)) at.why = Rejection::Quality;
  }

  bool collapse(Index a, Index b, std::vector<Index>& touched) {
    evaluate(a, b, first_);
    if (!first_.edge) return false;
    evaluate(b, a, second_);
    Attempt* best = nullptr;
    if (first_.why == Rejection::None && second_.why == Rejection::None)
      best = second_.after.worst_radius_edge < first_.after.worst_radius_edge ? &second_ : &first_;
    else if (first_.why == Rejection::None)
      best = &first_;
    else if (second_.why == Rejection::None)
      best = &second_;
    if (!best) {
      ++stats_.rejected[static_cast<int>(std::max(first_.why, second_.why))];
      return false;
    }
    const TriCollapse& col = best->col;
    if (!c_.remove_node(col.removed, col.filling, col.new_segments)) {
      ++stats_.rejected[static_cast<int>(Rejection::Link)];
      return false;
    }
    ++stats_.collapses_by_dim[static_cast<std::size_t>(classes_.entity[static_cast<std::size_t>(col.removed)].dim)];
    merged_into_[static_cast<std::size_t>(col.removed)] = col.kept;
    for (const auto& v : col.old_triangles)
      for (Index u : v)
        if (u != col.removed) touched.push_back(u);
    return true;
  }

 private:
  // Every face of the star keeps its orientation on a surface.
  bool keeps_faces(const TriCollapse& col) const {
    std::vector<Ref> refs;
    for (Index t : col.star) refs.push_back(c_.tri(t).ref);
    std::sort(refs.begin(), refs.end());
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    std::vector<std::array<Index, 3>> before, after;
    for (Ref r : refs) {
      before.clear();
      after.clear();
      for (Index t : col.star)
        if (c_.tri(t).ref == r) before.push_back(c_.tri(t).nodes);
      for (const auto& f : col.filling)
        if (f.ref == r) after.push_back(f.nodes);
      if (!after.empty() && !keeps_orientation(c_, before, after, r, fold_)) return false;
    }
    return true;
  }

  TriComplex& c_;
  const NodeClasses& classes_;
  const EdgeTargets& targets_;
  const QualityBounds& bounds_;
  const CavityFigures& mesh_;
  const TriFlipContext& fold_;
  CoarsenStats& stats_;
  std::vector<Index>& merged_into_;
  Attempt first_, second_;
};

double worst_radius_edge(const TriComplex& c, const std::vector<Index>& tris) {
  double w = 0;
  for (Index t : tris) {
    const auto& v = c.tri(t).nodes;
    w = std::max(w, triangle_radius_edge_only(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.planar()));
  }
  return w;
}

// Guarded moves of the touched face nodes (classes: on one face, no segment).
std::int64_t smooth_touched(TriComplex& c, const std::vector<Index>& nodes, const NodeClasses& classes,
                            const TriFaceGeometry& geometry, const TriFlipContext& fold, const QualityBounds& b) {
  std::int64_t moves = 0;
  for (int sweep = 0; sweep < 2; ++sweep)
    for (Index v : nodes) {
      const EntityKey e = classes.entity[static_cast<std::size_t>(v)];
      if (!c.node_alive(v) || e.dim != 2) continue;
      const std::vector<Index> star = c.triangles_around(v);
      if (star.empty()) continue;
      std::vector<Index> neighbours;
      for (Index t : star)
        for (Index u : c.tri(t).nodes)
          if (u != v) neighbours.push_back(u);
      std::sort(neighbours.begin(), neighbours.end());
      neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
      Vec3 centre{0, 0, 0};
      for (Index u : neighbours) centre = centre + (1.0 / static_cast<double>(neighbours.size())) * c.vec(u);
      double moved = 0;
      if (!c.planar()) centre = geometry.project_to_face(e.id, centre, &moved);
      const Vec3 home = c.vec(v);
      std::vector<std::array<Index, 3>> tris;
      for (Index t : star) tris.push_back(c.tri(t).nodes);
      const double old = worst_radius_edge(c, star);
      // The triangles at v are the same node triples before and after the
      // move; keeps_orientation reads the positions, so compare normals by
      // taking the old ones first.
      std::vector<Vec3> old_normals;
      for (const auto& t : tris) old_normals.push_back(simplex::triangle_normal(c.vec(t[0]), c.vec(t[1]), c.vec(t[2])));
      c.set_point(v, centre);
      bool ok = worst_radius_edge(c, star) < old && worst_radius_edge(c, star) <= std::max(b.radius_edge, old);
      for (std::size_t i = 0; i < tris.size() && ok; ++i) {
        const auto& t = tris[i];
        if (c.planar()) {
          ok = orient2d(c.point(t[0]), c.point(t[1]), c.point(t[2])) == Sign::Positive;
        } else {
          const Vec3 n = simplex::triangle_normal(c.vec(t[0]), c.vec(t[1]), c.vec(t[2]));
          ok = !collinear3d(c.point(t[0]), c.point(t[1]), c.point(t[2])) &&
               dot(normalized(n), normalized(old_normals[i])) >= std::cos(fold.fold_angle * 3.14159265358979323846 / 180.0);
        }
      }
      if (ok) {
        ++moves;
      } else {
        c.set_point(v, home);
      }
    }
  return moves;
}

}  // namespace

CoarsenResult coarsen_triangles(const Mesh& mesh, const MeshModel* model, const CoarsenOptions& o) {
  CoarsenResult out;
  CoarsenStats& st = out.stats;
  st.tets = false;
  st.planar = mesh.dimension == 2;
  const EdgeTargets targets = coarsen_targets(mesh, o);
  TriComplex c = TriComplex::from_mesh(mesh, st.planar);
  const NodeClasses classes = node_classes(c, mesh);
  const QualityBounds bounds{o.radius_edge, o.min_dihedral};
  const TriFaceGeometry geometry(model);
  TriFlipContext fold;
  fold.geometry = &geometry;
  std::map<Ref, long double> area_before, area_after;
  st.quality_before = measure(c, bounds, &area_before);
  st.nodes_before = c.node_count();

  std::vector<Index>& merged_into = out.merged_into;
  merged_into.assign(static_cast<std::size_t>(c.node_count()), kNoIndex);
  CavityFigures input_figures;
  input_figures.worst_radius_edge = st.quality_before.worst_radius_edge;
  TriCoarsener coarsener(c, classes, targets, bounds, input_figures, fold, st, merged_into);
  std::vector<Index> around, touched, all_touched;
  TriFlipContext flips = fold;
  for (int pass = 0; pass < o.max_passes; ++pass) {
    const std::vector<ShortEdge> candidates = short_edges(c, targets, around);
    if (pass == 0) st.short_before = static_cast<std::int64_t>(candidates.size());
    if (candidates.empty()) break;
    ++st.passes;
    touched.clear();
    c.created().clear();
    std::int64_t applied = 0;
    for (const ShortEdge& e : candidates) {
      if (!c.node_alive(e.a) || !c.node_alive(e.b)) continue;
      if (coarsener.collapse(e.a, e.b, touched)) ++applied;
    }
    if (o.on_pass) {
      std::int64_t live = 0;
      for (Index t = 0; t < c.slots(); ++t) live += c.alive(t) ? 1 : 0;
      o.on_pass({false, st.passes, static_cast<std::int64_t>(candidates.size()), applied, live});
    }
    if (applied == 0) break;
    // Flips toward Delaunay of what the pass made: they shorten the long
    // sides a collapse would have joined, so a collapse refused for a long
    // edge may pass in the next round.
    if (o.swap) {
      std::vector<Index> start;
      for (Index t : c.created())
        if (c.alive(t)) start.push_back(t);
      flip_to_delaunay(c, start, flips, 10 * static_cast<std::int64_t>(start.size()) + 100);
      for (Index t : c.created())
        if (c.alive(t))
          for (Index u : c.tri(t).nodes) touched.push_back(u);
    }
    sort_unique(touched);
    around.clear();
    for (Index n : touched)
      if (c.node_alive(n)) around.push_back(n);
    all_touched.insert(all_touched.end(), around.begin(), around.end());
  }
  st.flips = flips.flips;
  sort_unique(all_touched);

  if (o.smooth) st.smoothing_moves = smooth_touched(c, all_touched, classes, geometry, fold, bounds);

  st.short_after = static_cast<std::int64_t>(short_edges(c, targets).size());
  st.target_met = st.short_after == 0;
  st.quality_after = measure(c, bounds, &area_after);
  for (const auto& [ref, a] : area_before) st.regions.push_back({ref, static_cast<double>(a), static_cast<double>(area_after[ref])});
  for (const RegionMeasure& r : st.regions)
    st.max_relative_region_change = std::max(st.max_relative_region_change, std::abs(r.relative_change()));
  std::int64_t live = 0;
  for (Index t = 0; t < c.slots(); ++t)
    if (c.alive(t)) {
      ++live;
      if (t < c.input_count()) ++st.kept;
    }
  st.removed = c.input_count() - st.kept;
  st.created = live - st.kept;

  out.mesh = c.to_mesh(mesh, &out.element_source, &out.old_to_new);
  st.nodes_after = static_cast<std::int64_t>(out.mesh.node_count());
  for (std::size_t n = 0; n < merged_into.size(); ++n) {
    Index m = merged_into[n];
    while (m != kNoIndex && merged_into[static_cast<std::size_t>(m)] != kNoIndex) m = merged_into[static_cast<std::size_t>(m)];
    merged_into[n] = m;
  }
  return out;
}

}  // namespace pam::coarsen
