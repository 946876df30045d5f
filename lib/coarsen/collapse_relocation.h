#pragma once
// A collapse onto the edge's midpoint. Contracting an edge onto one of its
// ends (Omega_h, MMG) fails where the mesh was pressed flat: in a layer
// squashed to a third, the short edges between two nodes of one face have
// tets on both sides that either end would turn over, and refine then
// splits what coarsen could not remove. Moving the survivor to the middle
// of the edge halves the distance every one of its tets is dragged. Only
// when both ends lie on one entity (the same model edge, the same face, or
// both inside), so the survivor stays on it: on a model edge or face the
// midpoint is projected onto the model's geometry; inside, it is the
// midpoint. The cavity is then both ends' stars: the survivor's own tets
// change shape too, and are checked like the new ones.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "coarsen/collapse_qualities.h"
#include "coarsen/collapse_rules.h"
#include "coarsen/collapse_topology.h"
#include "coarsen/node_marks.h"
#include "simplex/tet_complex.h"
#include "vt/mesh_model.h"

namespace pam::coarsen {

// Where the survivor of collapsing (removed, kept) goes: the midpoint, on
// the entity both lie on; nullopt when they lie on different entities, on
// a model vertex, or on a model edge or face without geometry to place it
// on (no model, or a split).
std::optional<std::array<double, 3>> relocation_point(const simplex::TetComplex& c, const NodeClasses& classes,
                                                      const MeshModel* model, Index removed, Index kept);

// The part of a relocated collapse's cavity beyond the removed node's star:
// the survivor's tets without the removed node, and its constrained
// triangles without it (both keep their nodes and change shape).
struct KeptStar {
  std::vector<Index> tets;
  std::vector<Index> triangles;
  std::vector<Index> neighbours;  // the survivor's neighbours after the collapse, each once, in no set order
  NodeMarks marks;                // scratch
};
// `star`: the survivor's star (node_star).
void kept_star(const simplex::TetComplex& c, const TetCollapse& col, std::span<const Index> star, KeptStar& out);

// The cavity's figures before (both stars, their constrained triangles) and
// after (the filling and the survivor's tets, the survivor at `at`).
CavityFigures figures_before(const simplex::TetComplex& c, const TetCollapse& col, const KeptStar& kept);
CavityFigures figures_after(const simplex::TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                            const std::array<double, 3>& at);
// The same in the steps coarsen takes (collapse_qualities.h): the cavity
// before with its tets measured through `cache` (every live tet of the
// complex is positive), and the cavity after, false as soon as one of its
// elements is inverted or past `limits` (`out` is then partial).
CavityFigures figures_before(const simplex::TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                             TetFiguresCache& cache);
bool figures_after_within(const simplex::TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                          const std::array<double, 3>& at, const CavityFigures& limits, CavityFigures& out);
// figures_after_within in its two steps: the tets (every orientation first,
// then each tet up to the first past `limits`), then, with `out` as the tets
// left it, the constrained triangles. The tets' step gives the same answer
// in both directions of an edge: the cavity's tets are the two stars'
// without the edge's, the survivor at `at` in either, so their figures are
// the same, and `limits` for them come from the two stars' tets alone
// (admits_limits, improves_limits); the triangles may differ. `each`, when
// given, gets the tets' figures as TetFiguresCache measures them, the
// filling's then kept.tets' (complete when the answer is true). `first`, a
// position in the filling (the tet that refused the collapse onto the end),
// is tested before the others, orientation and figures: a conjunction in
// another order, the same answer, found sooner where that tet refuses again.
bool tets_after_within(const simplex::TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                       const std::array<double, 3>& at, const CavityFigures& limits, CavityFigures& out,
                       std::vector<TetFiguresCache::Figures>* each = nullptr,
                       std::size_t first = static_cast<std::size_t>(-1));
bool triangles_after_within(const simplex::TetComplex& c, const TetCollapse& col, const KeptStar& kept,
                            const std::array<double, 3>& at, const CavityFigures& limits, CavityFigures& out);

}  // namespace pam::coarsen
