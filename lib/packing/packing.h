#pragma once
// Sphere-packing maintenance (paper §5.1.2, Figure 9; Li, Teng and Üngör's
// simultaneous refinement and coarsening, its reference [32]): the copied
// mesh's nodes are taken as a packing of balls B(p, gns(p)/2) on the new
// model, and the packing is repaired by oversampling then removal, so one
// pass fills the gaps where the model stretched and thins the nodes where
// it was pressed:
//   1. the spacing gns = min(lfs, nsf) on the new model (spacing.h);
//   2. the packing check before (packing_check.h);
//   3. oversampling: the circumcentre of every simplex that witnesses a
//      gap goes in, worst first, by refine's engine with the gap test as
//      its criterion (a local cavity insertion and flips; a circumcentre
//      beyond or encroaching a boundary edge or face splits that instead, on
//      the model: Ruppert's rule);
//   4. removal: every node whose ball overlaps a neighbour's is taken out
//      by coarsen's guarded edge contraction against gns (the overlap
//      fraction is coarsen's short-edge fraction; its rules, link condition,
//      orientation and quality guards all hold);
//   5. the packing check; where the removals opened gaps again, another
//      round of 3 and 4 (PackingOptions::max_rounds);
//   6. a final step where elements past the bounds (B; tets: also D, by
//      refine's sliver removal) or gaps are left: refine's engine once more,
//      the gap test or the bound as its criterion, no removal after it;
//   7. the guarded smoothing of the elements still past the bounds and a
//      ring around them (pass_smoothing.h), when a model is given;
//   8. the quality after; the output numbered as the input where it can
//      be (input_node_ids.h: a kept node keeps its id).
// Both steps change the mesh locally; it is never triangulated again.

#include <array>
#include <cstdint>
#include <vector>

#include "coarsen/rejection.h"
#include "lineage/lineage.h"
#include "mesh/mesh.h"
#include "packing/packing_check.h"
#include "packing/spacing.h"
#include "vt/mesh_model.h"

namespace pam::packing {

struct PackingOptions {
  SpacingSource spacing;
  PackingBounds bounds;
  double radius_edge = 2.0;   // B: the quality bound (removal keeps within it; the target)
  double min_dihedral = 5.0;  // D, tets: removal's dihedral bound and the target's
  std::int64_t max_insertions = -1;  // refine's budget; negative: its default
  bool remove = true;                // step 4
  // Rounds of insertion then removal: a removal can open a gap again (its
  // survivor's ball does not reach everything the removed one did), which
  // the next round's insertions fill; a round ends the pass when it
  // leaves no gap and no overlap, or changes nothing.
  int max_rounds = 6;
  // Tets: refine's relaxed floor and last resorts in the rounds
  // (RefineOptions::relaxed_floors). Off by default: a gap nothing fills
  // under refine's strict floor is left to the next round, after the
  // removals changed the mesh around it, and to the final step, which has
  // them; the retries under the looser floors were half the pass's time
  // (docs/packing.md has both runs).
  bool round_relaxed_floors = false;
  // Step 7: the guarded smoothing of what is left past the bounds (needs
  // the model), its sweeps and rings.
  bool smooth = true;
  int smooth_iterations = 2;
  int smooth_layers = 1;
  int threads = 1;
};

struct PackingQuality {
  std::int64_t elements = 0;
  double worst_radius_edge = 0;
  double min_angle = 180;          // triangles: smallest angle; tets: smallest dihedral (degrees)
  std::int64_t over_radius_edge = 0;
  std::int64_t under_min_dihedral = 0;  // tets
  std::int64_t boundary_over_radius_edge = 0;  // tets: boundary triangles over B
};

struct PackingStats {
  bool tets = false;
  int rounds = 0;
  std::int64_t nodes_before = 0, nodes_after_insertion = 0, nodes_after = 0;
  std::int64_t feature_samples = 0, feature_bound = 0, spacing_limited = 0;
  double spacing_min = 0, spacing_max = 0;
  PackingCheck before, after_insertion, after;  // after_insertion: the first round's insertions
  // Insertions by the dimension of the entity the new node lies on (1 a
  // model edge, 2 a face (the domain of a 2D mesh), 3 a volume) and
  // removals by the dimension of the removed node's entity.
  std::array<std::int64_t, 4> insertions_by_dim{}, removals_by_dim{};
  // The last removal's refused contractions by the guard that refused them
  // (coarsen/rejection.h, counted per attempt): why the overlaps left stay.
  std::array<std::int64_t, coarsen::kRejectionCount> removals_refused{};
  // Tets: of the insertions, those refine's sliver removal made (its flips
  // and moves run after the gaps' insertions, as in refine).
  std::int64_t sliver_insertions = 0;
  // The final step (refine on what the rounds left past the bounds or
  // gapped) ran, and its insertions (counted in insertions_by_dim too).
  bool final_step = false;
  std::int64_t final_insertions = 0;
  PackingQuality quality_before, quality_after;
  // Step 7: the quality before it, whether it ran, its region (elements)
  // and the nodes it moved.
  PackingQuality quality_before_smoothing;
  bool smoothed = false;
  std::int64_t smoothing_region = 0, smoothing_moved = 0;
  std::int64_t kept = 0, created = 0, removed = 0;  // top-dimension elements against the input
  bool target_met = false;  // no gap, no overlap, nothing past the quality bounds
  std::int64_t insertions() const { return insertions_by_dim[1] + insertions_by_dim[2] + insertions_by_dim[3]; }
  std::int64_t removals() const { return removals_by_dim[1] + removals_by_dim[2] + removals_by_dim[3]; }
};

struct PackingResult {
  Mesh mesh;
  PackingStats stats;
  lineage::Lineage lineage;   // input -> output (the rounds' "refine" and "coarsen", then "smooth", composed)
  std::vector<double> spacing;  // gns at every output node (inserted nodes interpolated)
};

// A 2D or surface triangle mesh, or a tet mesh. model may be null (lfs is
// then not bounded by features; new boundary nodes stay on the discrete
// boundary). Throws BadInput for what refine or coarsen refuse, or a bad
// spacing source.
PackingResult pack(const Mesh& mesh, const MeshModel* model, const PackingOptions& options);

}  // namespace pam::packing
