#pragma once
// The would-be quality of a collapse, against what its cavity had: a
// collapse is applied only when no new element is inverted (exact
// orientation) and, figure by figure,
//   - a cavity that meets the gate's bound stays within it: worst
//     radius-edge <= B, smallest dihedral >= D (the margin good elements
//     have under the bounds may be spent, nothing more);
//   - a cavity already past the bound may get no worse than its own worst
//     figure or, where that is better, the input mesh's worst: a flattened
//     layer is coarsened through states as bad as the copy already was
//     elsewhere, never worse (the elements past the bounds are refine's and
//     smoothing's to repair afterwards; docs/coarsen.md has the runs that
//     chose this over the cavity's own worst alone).
// The figures: worst radius-edge of the tets (or of the triangles of a 2D
// or surface mesh), smallest dihedral of the tets, worst radius-edge of a
// tet mesh's constrained triangles.

#include <cstdint>
#include <span>
#include <vector>

#include "coarsen/collapse_topology.h"
#include "simplex/tet_complex.h"
#include "simplex/tri_complex.h"

namespace pam::coarsen {

struct QualityBounds {
  double radius_edge = 2.0;  // B
  double min_dihedral = 5.0;  // D, degrees (tets)
};

// The figures of a set of elements.
struct CavityFigures {
  bool valid = true;                     // every element positive (exact orientation)
  double worst_radius_edge = 0;          // tets, or the triangles of a 2D or surface mesh
  double min_dihedral = 180;             // tets
  double worst_triangle_radius_edge = 0; // a tet mesh's constrained triangles
};

// The figures of the live tets of a complex, each measured once: while no
// node moves (coarsen's passes), a tet's figures stay what they were, and a
// tet is in the cavity of every candidate at its nodes.
class TetFiguresCache {
 public:
  struct Figures {
    bool positive = false;  // exact orientation
    double radius_edge = 0;   // tet_radius_and_min_dihedral's, whatever the orientation
    double min_dihedral = 0;
  };
  const Figures& of(const simplex::TetComplex& c, Index t);
  // Tet t's nodes moved: measured again when next asked for.
  void forget(Index t) {
    if (static_cast<std::size_t>(t) < figures_.size()) figures_[static_cast<std::size_t>(t)].radius_edge = kUnknown;
  }
  // Tet t's nodes moved and its figures at the new positions are `f`, as
  // of() would measure them.
  void remember(Index t, const Figures& f);
  // The radius-edge of constrained triangle `tri` (triangle_metrics' on a
  // surface), the same way: a triangle is in the old cavity of every
  // candidate at its nodes.
  double triangle_radius_edge(const simplex::TetComplex& c, Index tri);
  void forget_triangle(Index tri) {
    if (static_cast<std::size_t>(tri) < triangle_radius_edge_.size())
      triangle_radius_edge_[static_cast<std::size_t>(tri)] = kUnknown;
  }

 private:
  // A radius-edge no element has (they are positive or kMetricMax): not
  // measured yet. Kept in the figures themselves, not beside them, so that a
  // look-up reads one place (the tets are read all over the mesh).
  static constexpr double kUnknown = -1;
  std::vector<Figures> figures_;
  std::vector<double> triangle_radius_edge_;
};

// The cavity before (removed's star and its constrained triangles) and after.
CavityFigures figures_before(const simplex::TetComplex& c, const TetCollapse& col);
// The same with the star's tets measured through `cache`.
CavityFigures figures_before(const simplex::TetComplex& c, const TetCollapse& col, TetFiguresCache& cache);
// Folds the cached figures of `tets` into f (a tet not positive makes it invalid).
void add_cached_tets(CavityFigures& f, const simplex::TetComplex& c, std::span<const Index> tets, TetFiguresCache& cache);
CavityFigures figures_after(const simplex::TetComplex& c, const TetCollapse& col);
CavityFigures figures_before(const simplex::TriComplex& c, const TriCollapse& col);
// Planar meshes: every new triangle counter-clockwise (exact orient2d); on a
// surface, none flat (the fold test is the caller's).
CavityFigures figures_after(const simplex::TriComplex& c, const TriCollapse& col);

// The same in steps that stop early, for a caller that refuses most
// candidates: whether every new tet is positive (figures_after's `valid`),
// the most the new elements may reach for admits (or improves) to hold
// (worst_radius_edge and worst_triangle_radius_edge the ceilings,
// min_dihedral the floor), and the figures of a positive filling, false as
// soon as one new element is past those limits (`out` is then partial);
// figures_after_within takes a filling filling_positive has passed (it does
// not test the orientations again). `each`, when given, gets every new tet's
// figures in the filling's order as TetFiguresCache measures them (complete
// when the answer is true), so that a caller applying the collapse can
// remember them for the tets it makes.
// `first_not_positive` / `failed`, when given, get the position in the
// filling of the tet that refused (filling_positive: the first not
// positive; figures_after_within: the one past the limits, or the filling's
// size when a triangle was): the tet a relocated attempt tests first.
// figures_after_within's `first`, a position in the filling, is measured
// before the others (a conjunction in another order: the same answer, and
// the same figures when it is true, found sooner where that tet refuses).
bool filling_positive(const simplex::TetComplex& c, const TetCollapse& col, std::size_t* first_not_positive = nullptr);
CavityFigures admits_limits(const CavityFigures& before, const QualityBounds& bounds, const CavityFigures& mesh);
CavityFigures improves_limits(const CavityFigures& before, const QualityBounds& bounds);
bool figures_after_within(const simplex::TetComplex& c, const TetCollapse& col, const CavityFigures& limits,
                          CavityFigures& out, std::vector<TetFiguresCache::Figures>* each = nullptr,
                          std::size_t* failed = nullptr, std::size_t first = static_cast<std::size_t>(-1));

// The rule above; `mesh` is the input's figures (the worst of the whole
// mesh). False for an invalid `after`.
bool admits(const CavityFigures& before, const CavityFigures& after, const QualityBounds& bounds,
            const CavityFigures& mesh);

// The quality pass's rule: a cavity past a bound comes out strictly better
// in a figure it fails (a larger smallest dihedral under D, or a smaller
// worst radius-edge over B), and no figure gets worse than the cavity's own
// or the bound, whichever is worse. False for an invalid `after`.
bool improves(const CavityFigures& before, const CavityFigures& after, const QualityBounds& bounds);

}  // namespace pam::coarsen
