#include "coarsen/collapse_qualities.h"

#include <algorithm>

#include "geom/predicates.h"
#include "quality/simplex_metrics.h"

namespace pam::coarsen {

using simplex::TetComplex;
using simplex::TriComplex;

namespace {

void add_tet(CavityFigures& f, const double* a, const double* b, const double* c, const double* d) {
  if (orient3d(a, b, c, d) != Sign::Positive) {
    f.valid = false;
    return;
  }
  const TetMetrics m = tet_radius_and_min_dihedral(a, b, c, d);
  f.worst_radius_edge = std::max(f.worst_radius_edge, m.radius_edge);
  f.min_dihedral = std::min(f.min_dihedral, m.min_dihedral);
}

void add_surface_triangle(CavityFigures& f, const double* a, const double* b, const double* c) {
  f.worst_triangle_radius_edge = std::max(f.worst_triangle_radius_edge, triangle_radius_edge_only(a, b, c, false));
}

}  // namespace

CavityFigures figures_before(const TetComplex& c, const TetCollapse& col) {
  CavityFigures f;
  for (Index t : col.star) {
    const Index* v = c.tet(t);
    add_tet(f, c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3]));
  }
  for (Index tri : col.old_triangles) {
    const auto& v = c.triangles[tri].nodes;
    add_surface_triangle(f, c.point(v[0]), c.point(v[1]), c.point(v[2]));
  }
  return f;
}

const TetFiguresCache::Figures& TetFiguresCache::of(const TetComplex& c, Index t) {
  const std::size_t i = static_cast<std::size_t>(t);
  if (i >= figures_.size()) figures_.resize(static_cast<std::size_t>(c.tet_slots()), Figures{false, kUnknown, 0});
  if (figures_[i].radius_edge == kUnknown) {
    const Index* v = c.tet(t);
    const double *a = c.point(v[0]), *b = c.point(v[1]), *d = c.point(v[2]), *e = c.point(v[3]);
    Figures& f = figures_[i];
    // The validity is the exact orient3d's.
    const TetMetrics m = tet_radius_and_min_dihedral(a, b, d, e);
    f.positive = m.validity == Validity::Valid;
    f.radius_edge = m.radius_edge;
    f.min_dihedral = m.min_dihedral;
  }
  return figures_[i];
}

void TetFiguresCache::remember(Index t, const Figures& f) {
  const std::size_t i = static_cast<std::size_t>(t);
  if (i >= figures_.size()) figures_.resize(i + 1, Figures{false, kUnknown, 0});
  figures_[i] = f;
}

double TetFiguresCache::triangle_radius_edge(const TetComplex& c, Index tri) {
  const std::size_t i = static_cast<std::size_t>(tri);
  if (i >= triangle_radius_edge_.size()) triangle_radius_edge_.resize(c.triangles.size(), kUnknown);
  if (triangle_radius_edge_[i] == kUnknown) {
    const auto& v = c.triangles[tri].nodes;
    triangle_radius_edge_[i] = triangle_radius_edge_only(c.point(v[0]), c.point(v[1]), c.point(v[2]), false);
  }
  return triangle_radius_edge_[i];
}

void add_cached_tets(CavityFigures& f, const TetComplex& c, std::span<const Index> tets, TetFiguresCache& cache) {
  for (Index t : tets) {
    const TetFiguresCache::Figures& m = cache.of(c, t);
    if (!m.positive) {
      f.valid = false;
      continue;
    }
    f.worst_radius_edge = std::max(f.worst_radius_edge, m.radius_edge);
    f.min_dihedral = std::min(f.min_dihedral, m.min_dihedral);
  }
}

CavityFigures figures_before(const TetComplex& c, const TetCollapse& col, TetFiguresCache& cache) {
  CavityFigures f;
  add_cached_tets(f, c, col.star, cache);
  for (Index tri : col.old_triangles)
    f.worst_triangle_radius_edge = std::max(f.worst_triangle_radius_edge, cache.triangle_radius_edge(c, tri));
  return f;
}

CavityFigures figures_after(const TetComplex& c, const TetCollapse& col) {
  CavityFigures f;
  for (const simplex::NewTet& t : col.filling) {
    add_tet(f, c.point(t.nodes[0]), c.point(t.nodes[1]), c.point(t.nodes[2]), c.point(t.nodes[3]));
    if (!f.valid) return f;
  }
  for (const simplex::SurfaceTriangle& s : col.new_triangles)
    add_surface_triangle(f, c.point(s.nodes[0]), c.point(s.nodes[1]), c.point(s.nodes[2]));
  return f;
}

CavityFigures figures_before(const TriComplex& c, const TriCollapse& col) {
  CavityFigures f;
  for (const auto& v : col.old_triangles)
    f.worst_radius_edge =
        std::max(f.worst_radius_edge, triangle_radius_edge_only(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.planar()));
  return f;
}

CavityFigures figures_after(const TriComplex& c, const TriCollapse& col) {
  CavityFigures f;
  for (const auto& t : col.filling) {
    const double *a = c.point(t.nodes[0]), *b = c.point(t.nodes[1]), *d = c.point(t.nodes[2]);
    if (c.planar() ? orient2d(a, b, d) != Sign::Positive : collinear3d(a, b, d)) {
      f.valid = false;
      return f;
    }
    f.worst_radius_edge = std::max(f.worst_radius_edge, triangle_radius_edge_only(a, b, d, c.planar()));
  }
  return f;
}

bool filling_positive(const TetComplex& c, const TetCollapse& col, std::size_t* first_not_positive) {
  for (std::size_t i = 0; i < col.filling.size(); ++i) {
    const simplex::NewTet& t = col.filling[i];
    if (orient3d(c.point(t.nodes[0]), c.point(t.nodes[1]), c.point(t.nodes[2]), c.point(t.nodes[3])) != Sign::Positive) {
      if (first_not_positive) *first_not_positive = i;
      return false;
    }
  }
  return true;
}

CavityFigures admits_limits(const CavityFigures& before, const QualityBounds& b, const CavityFigures& mesh) {
  // admits' ceilings and floor, as it computes them.
  const auto ceiling = [&](double old_worst, double mesh_worst) {
    return old_worst <= b.radius_edge ? b.radius_edge : std::max(old_worst, mesh_worst);
  };
  CavityFigures l;
  l.worst_radius_edge = ceiling(before.worst_radius_edge, mesh.worst_radius_edge);
  l.min_dihedral = before.min_dihedral >= b.min_dihedral ? b.min_dihedral : std::min(before.min_dihedral, mesh.min_dihedral);
  l.worst_triangle_radius_edge = ceiling(before.worst_triangle_radius_edge, mesh.worst_triangle_radius_edge);
  return l;
}

CavityFigures improves_limits(const CavityFigures& before, const QualityBounds& b) {
  CavityFigures l;
  l.worst_radius_edge = std::max(b.radius_edge, before.worst_radius_edge);
  l.min_dihedral = std::min(b.min_dihedral, before.min_dihedral);
  l.worst_triangle_radius_edge = std::max(b.radius_edge, before.worst_triangle_radius_edge);
  return l;
}

bool figures_after_within(const TetComplex& c, const TetCollapse& col, const CavityFigures& limits, CavityFigures& f,
                          std::vector<TetFiguresCache::Figures>* each, std::size_t* failed, std::size_t first) {
  f = CavityFigures{};
  if (each) each->clear();
  if (failed) *failed = col.filling.size();
  const auto measure = [&](std::size_t i) {
    const simplex::NewTet& t = col.filling[i];
    return tet_radius_and_min_dihedral_of_positive(c.point(t.nodes[0]), c.point(t.nodes[1]), c.point(t.nodes[2]),
                                                   c.point(t.nodes[3]));
  };
  const auto past = [&](const TetMetrics& m) {
    return m.radius_edge > limits.worst_radius_edge || m.min_dihedral < limits.min_dihedral;
  };
  // The tet given first, measured before the others and kept for its turn.
  const bool hinted = first < col.filling.size();
  TetMetrics hint;
  if (hinted) {
    hint = measure(first);
    if (past(hint)) {
      if (failed) *failed = first;
      return false;
    }
  }
  // filling_positive has found every new tet positive.
  for (std::size_t i = 0; i < col.filling.size(); ++i) {
    const TetMetrics m = hinted && i == first ? hint : measure(i);
    if (each) each->push_back({true, m.radius_edge, m.min_dihedral});
    if (m.radius_edge > limits.worst_radius_edge || m.min_dihedral < limits.min_dihedral) {
      if (failed) *failed = i;
      return false;
    }
    f.worst_radius_edge = std::max(f.worst_radius_edge, m.radius_edge);
    f.min_dihedral = std::min(f.min_dihedral, m.min_dihedral);
  }
  for (const simplex::SurfaceTriangle& s : col.new_triangles) {
    const double r = triangle_radius_edge_only(c.point(s.nodes[0]), c.point(s.nodes[1]), c.point(s.nodes[2]), false);
    if (r > limits.worst_triangle_radius_edge) return false;
    f.worst_triangle_radius_edge = std::max(f.worst_triangle_radius_edge, r);
  }
  return true;
}

bool admits(const CavityFigures& before, const CavityFigures& after, const QualityBounds& b, const CavityFigures& mesh) {
  if (!after.valid) return false;
  // Upper limits (radius-edge): B for a cavity within it, else its own
  // worst or the mesh's, whichever is worse.
  const auto ceiling = [&](double old_worst, double mesh_worst) {
    return old_worst <= b.radius_edge ? b.radius_edge : std::max(old_worst, mesh_worst);
  };
  const auto floor = [&](double old_min, double mesh_min) {
    return old_min >= b.min_dihedral ? b.min_dihedral : std::min(old_min, mesh_min);
  };
  if (after.worst_radius_edge > ceiling(before.worst_radius_edge, mesh.worst_radius_edge)) return false;
  if (after.min_dihedral < floor(before.min_dihedral, mesh.min_dihedral)) return false;
  if (after.worst_triangle_radius_edge > ceiling(before.worst_triangle_radius_edge, mesh.worst_triangle_radius_edge))
    return false;
  return true;
}

bool improves(const CavityFigures& before, const CavityFigures& after, const QualityBounds& b) {
  if (!after.valid) return false;
  if (after.worst_radius_edge > std::max(b.radius_edge, before.worst_radius_edge)) return false;
  if (after.min_dihedral < std::min(b.min_dihedral, before.min_dihedral)) return false;
  if (after.worst_triangle_radius_edge > std::max(b.radius_edge, before.worst_triangle_radius_edge)) return false;
  const bool sliver = before.min_dihedral < b.min_dihedral && after.min_dihedral > before.min_dihedral;
  const bool long_circle = before.worst_radius_edge > b.radius_edge && after.worst_radius_edge < before.worst_radius_edge;
  return sliver || long_circle;
}

}  // namespace pam::coarsen
