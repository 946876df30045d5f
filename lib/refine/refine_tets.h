#pragma once
// Delaunay refinement of a tetrahedral mesh after its model changed (paper
// §5.1.1, the four steps): (1) flips toward Delaunay and better quality,
// (2) the quality of every tet, (3) while a tet's radius-edge ratio exceeds
// the bound (or an edge exceeds 1.5 times its target size: one H, or the
// mean of its nodes' sizes in a size map),
// insertion of its circumcentre, or of the midpoint / circumcentre of the
// boundary edge / face the circumcentre encroaches, the new boundary node
// projected onto its model entity, (4) sliver removal by flips, edge
// removal, vertex perturbation and, for what those leave, insertion.
// Tets are taken worst first, ties by index. Insertion never makes an
// edge much shorter than the input had there (the short-edge guard) and
// stops when it no longer takes tets off the bound (the early stop); the
// target is met only when every bound asked for holds on the output.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lineage/insertion.h"
#include "mesh/mesh.h"
#include "simplex/flips.h"
#include "simplex/quality_floor.h"
#include "simplex/tet_quality_cache.h"
#include "size/size_field.h"
#include "size/size_map.h"
#include "vt/mesh_model.h"

namespace pam::simplex {
class TetComplex;
}

namespace pam::refine {

using sizing::SizeMap;

using simplex::FlipCounts;
using simplex::QualityFloor;
using simplex::TetBlockQuality;

struct RefineOptions {
  double radius_edge = 2.0;  // B: the target worst radius-edge ratio
  // D in degrees: tets with a smaller dihedral angle are slivers to remove.
  double min_dihedral = 5.0;
  double size = 0;           // H; 0: no sizing
  SizeMap size_map;          // one target size per input node instead of one H
  bool swap = true;
  bool insert = true;
  bool sliver = true;
  // Insertions allowed; negative: 10 * (bad tets after step 2) + 1000.
  std::int64_t max_insertions = -1;
  // Shewchuk's guard: a constrained edge shorter than this fraction of the
  // mesh's bounding-box diagonal is never split.
  double min_split_fraction = 1e-4;
  // The short-edge guard: no insertion may make an edge shorter than this
  // fraction of the input's local edge length where it inserts (the mean
  // length of the input's edges at the nodes around it,
  // size/local_edge_length.h), or of the size asked for, or, for a split of
  // a model edge or face, of that edge's length or that face's extent
  // (square root of its area) when smaller. 0: off.
  double min_edge_fraction = 0.1;
  // The early stop, W: insertion ends when the last W insertions took fewer
  // than W / 2 tets off the count of tets over the bound (fewer than all,
  // when fewer than W / 2 were left W insertions ago). Not with a size.
  // 0: never.
  std::int64_t progress_window = 500;
  // Giving up: when the early stop ended insertion and more tets are over
  // the bound than when it began, refinement is making the copy worse
  // where it is far from its model (the pipeline's large changes), and no
  // later step brings it to the target: refine stops there (RefineStop::
  // GaveUp), without sliver removal, the floor repair or the run without
  // the loose last resort, which on such copies took most of its time for a
  // target still missed (docs/refine.md). The output is the mesh as
  // insertion left it. Off: those steps run as they do otherwise.
  bool give_up = true;
  std::uint32_t seed = 1;  // perturbation's and candidate points' random sequence
  // Every operation must keep its new tets above the input's worst figures
  // (refine/quality_floor.h). Off only to compare with plain refinement.
  bool quality_floor = true;
  // Also summarise the input's and the output's tet quality and region
  // volumes for the report (RefineResult::quality_before/after) from the
  // figures refine measured anyway; off: the report measures both meshes.
  bool report_quality = false;
  // Threads for measuring every input tet once at the start (the result is
  // the same for any count); the refinement itself runs on one.
  int threads = 1;
  // Another reason for step 3 instead of radius-edge and size (lib/packing's
  // gaps): a live tet is refined while this is > 1, worst first, as a bad
  // tet is; it is given the complex, the tet and the size field (the map,
  // new nodes interpolated). Step 1 then flips toward Delaunay from the
  // tets it asks for. Steps 4 and on run as they do. Empty for refine.
  std::function<double(const simplex::TetComplex&, Index, const sizing::SizeField&)> criterion;
  // Step 3's relaxed floor and last resorts, for a tet whose circumcentre
  // and alternatives all fail the strict floor. Off: that tet is left as it
  // is (lib/packing's gap rounds, whose next round and final step take what
  // is left; refine's own runs keep them on).
  bool relaxed_floors = true;
};

// Why insertion stopped (RefineStats::stop).
enum class RefineStop : std::uint8_t {
  NotRun,      // --no-insert, or nothing over the bound after step 1
  QueueEmpty,  // every tet over the bound was refined or had no admissible operation
  Budget,      // the insertion budget ran out
  NoProgress,  // insertions stopped lowering the tets over the bound (RefineOptions::progress_window)
  GaveUp,      // NoProgress with more tets over the bound than at the start (RefineOptions::give_up)
};
const char* refine_stop_name(RefineStop s);

struct RefineStats {
  std::int64_t bad_before = 0;        // tets over the bound after step 1
  std::int64_t bad_after = 0;
  std::int64_t oversized_before = 0;  // tets with an edge over 1.5 x its target (with a size)
  std::int64_t oversized_after = 0;
  std::int64_t sizes_graded = 0;       // map sizes lowered by the gradation limit
  std::int64_t slivers_before = 0;
  std::int64_t slivers_after = 0;      // below D, in the output
  // min(D, the input's worst min dihedral), and the output's tets below it:
  // what refine could not lift above the input's own worst. Reported, never
  // the target: the target is D itself.
  double sliver_bound = 0;
  std::int64_t slivers_below_bound = 0;
  // The output's worst figures (what is left when the target is not met).
  double worst_radius_edge_after = 0;
  double worst_min_dihedral_after = 180;
  double worst_size_ratio_after = 0;  // longest edge / (1.5 x its target); 0 without a size
  std::int64_t insertions_interior = 0;
  std::int64_t insertions_face = 0;
  std::int64_t insertions_edge = 0;
  std::int64_t rejected = 0;          // bad tets for which no candidate passed
  std::int64_t relaxed = 0;           // insertions under the relaxed floor (none passed the strict one)
  std::int64_t unfloored = 0;         // insertions no floor admitted (validity only), to reach B
  std::int64_t alternatives = 0;      // insertions of an alternative point (circumcentre failed)
  std::int64_t insertions_sliver = 0; // interior insertions that removed a sliver flips and moves could not
  std::int64_t skipped_short_edges = 0;
  std::int64_t guarded_edge_splits = 0;  // edge splits refused: the halves would be under the short-edge guard
  std::int64_t max_insertions = 0;
  FlipCounts swap_flips;              // step 1
  FlipCounts sliver_flips;            // step 4
  std::int64_t perturbations = 0;
  std::int64_t boundary_perturbations = 0;  // of which a boundary node slid on its model entity
  std::int64_t floor_failing_before_repair = 0;  // tets under the strict floor after refinement (floor_repair.h)
  std::int64_t floor_failing_after = 0;           // ... after the repair moves
  std::int64_t floor_repair_moves = 0;
  std::int64_t kept = 0, created = 0, removed = 0;
  double max_projection = 0;          // largest distance a boundary node moved onto the model
  // Every bound asked for holds on the output: no tet over B, none over
  // 1.5 x its size (with a size), and with sliver removal on none with a
  // dihedral below D.
  bool target_met = true;
  RefineStop stop = RefineStop::NotRun;
  // The first run missed its target after loose last-resort insertions and
  // left tets under the floor: it ran again without them (loose_rerun), and
  // this is that run's result when it did better (loose_rerun_kept).
  bool loose_rerun = false;
  bool loose_rerun_kept = false;
  std::int64_t insertions() const { return insertions_interior + insertions_face + insertions_edge; }
};

struct RefineResult {
  Mesh mesh;
  RefineStats stats;
  std::vector<lineage::Insertion> insertions;  // one per new node, in node order
  // Per output element, the input element it is (cell order), kNoIndex when created.
  std::vector<Index> element_source;
  // With a size map: the map at every output node (new nodes interpolated).
  std::vector<double> node_size;
  QualityFloor floor;                // the floor applied (none() when off)
  // With RefineOptions::report_quality: the input's and the output's tets
  // summarised for the report.
  TetBlockQuality quality_before, quality_after;
};

// model may be null: boundary splits then stay on the discrete boundary,
// which is exact for polyhedral models. Throws BadInput for a mesh refine
// cannot work on (no tets, hexes, an inverted tet, non-manifold faces).
RefineResult refine_tets(const Mesh& mesh, const MeshModel* model, const RefineOptions& options);

// The same, with the model asked for once, only when the first step that
// may use it (insertion) begins: the mesh's adjacency, its quality and the
// swaps come first and need none, so a caller can load the model meanwhile
// (at 1M tets those steps take longer than loading the design model).
RefineResult refine_tets(const Mesh& mesh, const std::function<const MeshModel*()>& model,
                         const RefineOptions& options);

}  // namespace pam::refine
