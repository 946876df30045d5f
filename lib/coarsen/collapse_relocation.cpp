#include "coarsen/collapse_relocation.h"

#include <algorithm>

#include "core/sort_unique.h"
#include "geom/predicates.h"
#include "quality/simplex_metrics.h"

namespace pam::coarsen {

using simplex::TetComplex;

std::optional<std::array<double, 3>> relocation_point(const TetComplex& c, const NodeClasses& classes,
                                                      const MeshModel* model, Index removed, Index kept) {
  const EntityKey a = classes.entity[static_cast<std::size_t>(removed)];
  const EntityKey b = classes.entity[static_cast<std::size_t>(kept)];
  if (a != b || a.dim == 0) return std::nullopt;
  const double* p = c.point(removed);
  const double* q = c.point(kept);
  const Vec3 mid{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2};
  if (a.dim == 3) return mid;
  if (!model || !model->has(a) || !model->has_geometry(a)) return std::nullopt;
  return model->project(a, mid).point;
}

void kept_star(const TetComplex& c, const TetCollapse& col, std::span<const Index> star, KeptStar& out) {
  out.tets.clear();
  out.triangles.clear();
  out.neighbours.clear();
  for (Index t : star)
    if (c.slot_of(t, col.removed) < 0) out.tets.push_back(t);
  out.marks.clear(static_cast<std::size_t>(c.node_count()));
  out.marks.add(col.kept);
  for (Index t : out.tets) {
    const int sk = c.slot_of(t, col.kept);
    for (int k = 0; k < 4; ++k) {
      if (out.marks.add(c.tet(t)[k])) out.neighbours.push_back(c.tet(t)[k]);
      if (k == sk) continue;
      const Index tri = c.face_triangle(t, k);
      if (tri != kNoIndex) out.triangles.push_back(tri);
    }
  }
  for (const simplex::NewTet& t : col.filling)
    for (Index u : t.nodes)
      if (out.marks.add(u)) out.neighbours.push_back(u);
  sort_unique(out.triangles);
}

namespace {

// Figures of tets and triangles given by their nodes, `moved` read at `at`.
class Figures {
 public:
  Figures(const TetComplex& c, Index moved, const double* at) : c_(c), moved_(moved), at_(at) {}
  const double* point(Index n) const { return n == moved_ && at_ ? at_ : c_.point(n); }
  void tet(const Index* v) {
    if (!f.valid) return;
    const double *a = point(v[0]), *b = point(v[1]), *d = point(v[2]), *e = point(v[3]);
    if (orient3d(a, b, d, e) != Sign::Positive) {
      f.valid = false;
      return;
    }
    const TetMetrics m = tet_radius_and_angles(a, b, d, e);
    f.worst_radius_edge = std::max(f.worst_radius_edge, m.radius_edge);
    f.min_dihedral = std::min(f.min_dihedral, m.min_dihedral);
  }
  void triangle(const std::array<Index, 3>& v) {
    f.worst_triangle_radius_edge = std::max(
        f.worst_triangle_radius_edge, triangle_radius_edge_only(point(v[0]), point(v[1]), point(v[2]), false));
  }
  // Whether the tet is positive (exact orient3d).
  bool positive(const Index* v) const {
    return orient3d(point(v[0]), point(v[1]), point(v[2]), point(v[3])) == Sign::Positive;
  }
  // Within limits, for a tet found positive: false once one is past them.
  bool tet_within(const Index* v, const CavityFigures& limits, std::vector<TetFiguresCache::Figures>* each) {
    const double *a = point(v[0]), *b = point(v[1]), *d = point(v[2]), *e = point(v[3]);
    const TetMetrics m = tet_radius_and_min_dihedral_of_positive(a, b, d, e);
    if (each) each->push_back({true, m.radius_edge, m.min_dihedral});
    if (m.radius_edge > limits.worst_radius_edge || m.min_dihedral < limits.min_dihedral) return false;
    f.worst_radius_edge = std::max(f.worst_radius_edge, m.radius_edge);
    f.min_dihedral = std::min(f.min_dihedral, m.min_dihedral);
    return true;
  }
  bool triangle_within(const std::array<Index, 3>& v, const CavityFigures& limits) {
    const double r = triangle_radius_edge_only(point(v[0]), point(v[1]), point(v[2]), false);
    if (r > limits.worst_triangle_radius_edge) return false;
    f.worst_triangle_radius_edge = std::max(f.worst_triangle_radius_edge, r);
    return true;
  }
  CavityFigures f;

 private:
  const TetComplex& c_;
  Index moved_;
  const double* at_;
};

}  // namespace

CavityFigures figures_before(const TetComplex& c, const TetCollapse& col, const KeptStar& kept) {
  Figures g(c, kNoIndex, nullptr);
  for (Index t : col.star) g.tet(c.tet(t));
  for (Index t : kept.tets) g.tet(c.tet(t));
  for (Index tri : col.old_triangles) g.triangle(c.triangles[tri].nodes);
  for (Index tri : kept.triangles) g.triangle(c.triangles[tri].nodes);
  return g.f;
}

CavityFigures figures_after(const TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                            const std::array<double, 3>& at) {
  Figures g(c, col.kept, at.data());
  for (const simplex::NewTet& t : col.filling) g.tet(t.nodes.data());
  for (Index t : kept.tets) g.tet(c.tet(t));
  if (!g.f.valid) return g.f;
  for (const simplex::SurfaceTriangle& s : col.new_triangles) g.triangle(s.nodes);
  for (Index tri : kept.triangles) g.triangle(c.triangles[tri].nodes);
  return g.f;
}

CavityFigures figures_before(const TetComplex& c, const TetCollapse& col, const KeptStar& kept, TetFiguresCache& cache) {
  CavityFigures f = figures_before(c, col, cache);
  add_cached_tets(f, c, kept.tets, cache);
  for (Index tri : kept.triangles)
    f.worst_triangle_radius_edge = std::max(f.worst_triangle_radius_edge, cache.triangle_radius_edge(c, tri));
  return f;
}

bool figures_after_within(const TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                          const std::array<double, 3>& at, const CavityFigures& limits, CavityFigures& out) {
  return tets_after_within(c, col, kept, at, limits, out) && triangles_after_within(c, col, kept, at, limits, out);
}

bool tets_after_within(const TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                       const std::array<double, 3>& at, const CavityFigures& limits, CavityFigures& out,
                       std::vector<TetFiguresCache::Figures>* each, std::size_t first) {
  Figures g(c, col.kept, at.data());
  if (each) each->clear();
  // The tet that refused the endpoint collapse, first: its orientation, and
  // its figures once every orientation has passed (kept for its turn below).
  const bool hinted = first < col.filling.size();
  if (hinted && !g.positive(col.filling[first].nodes.data())) return out = g.f, out.valid = false, false;
  // Every orientation first, as the endpoint collapse does: the cheap test
  // refuses before any tet is measured (either refusal gives false).
  for (const simplex::NewTet& t : col.filling)
    if (!g.positive(t.nodes.data())) return out = g.f, out.valid = false, false;
  for (Index t : kept.tets)
    if (!g.positive(c.tet(t))) return out = g.f, out.valid = false, false;
  TetFiguresCache::Figures hint;
  if (hinted) {
    Figures h(c, col.kept, at.data());
    if (!h.tet_within(col.filling[first].nodes.data(), limits, nullptr)) return out = h.f, false;
    hint = {true, h.f.worst_radius_edge, h.f.min_dihedral};
  }
  for (std::size_t i = 0; i < col.filling.size(); ++i) {
    if (hinted && i == first) {
      // As tet_within would measure and fold it.
      if (each) each->push_back(hint);
      g.f.worst_radius_edge = std::max(g.f.worst_radius_edge, hint.radius_edge);
      g.f.min_dihedral = std::min(g.f.min_dihedral, hint.min_dihedral);
      continue;
    }
    if (!g.tet_within(col.filling[i].nodes.data(), limits, each)) return out = g.f, false;
  }
  for (Index t : kept.tets)
    if (!g.tet_within(c.tet(t), limits, each)) return out = g.f, false;
  out = g.f;
  return true;
}

bool triangles_after_within(const TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                            const std::array<double, 3>& at, const CavityFigures& limits, CavityFigures& out) {
  Figures g(c, col.kept, at.data());
  g.f = out;
  for (const simplex::SurfaceTriangle& s : col.new_triangles)
    if (!g.triangle_within(s.nodes, limits)) return out = g.f, false;
  for (Index tri : kept.triangles)
    if (!g.triangle_within(c.triangles[tri].nodes, limits)) return out = g.f, false;
  out = g.f;
  return true;
}

}  // namespace pam::coarsen
