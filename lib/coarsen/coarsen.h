#pragma once
// Coarsening by edge contraction where the model shrank (paper §5.1.3):
// the copied mesh is denser there than the original, and refinement never
// removes anything. Edges shorter than min_length times their target
// (collapse_candidates.h) are contracted, shortest first, each checked on
// its would-be cavity before it is applied, by phase as Omega_h's coarsen
// is laid out:
//   candidates   collapse_candidates.h  which edges are short
//   rules        collapse_rules.h       what may merge into what (classification)
//   topology     collapse_topology.h    the would-be connectivity, the link condition
//   qualities    collapse_qualities.h   the would-be elements against the old cavity and the bounds
//   driver       coarsen_tets.h, coarsen_triangles.h: passes until no
//                collapse applies, then face swaps and guarded smoothing
//                of the cavities touched; whether the target was met.
// The survivor of a collapse stays where it was, so a node on a curved
// entity stays on the model; nodes the smoothing moves are interior ones
// (tets) or are projected back onto their face or edge (triangles). Refs of
// boundary faces and interfaces stay as they were. The output is compacted
// (removed nodes left out, the rest renumbered in order) and the result
// says, per input node, where it went.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "coarsen/rejection.h"
#include "lineage/lineage.h"
#include "mesh/mesh.h"
#include "size/size_field.h"
#include "size/size_map.h"
#include "vt/mesh_model.h"

namespace pam::coarsen {

// One pass over the candidates, as CoarsenOptions::on_pass reports it.
struct CoarsenPass {
  bool quality_pass = false;   // the tets' quality pass, not the short edges'
  int pass = 0;                // from 1, counted within its kind
  std::int64_t candidates = 0;  // edges tried
  std::int64_t collapses = 0;   // of which collapsed
  std::int64_t elements = 0;    // top-dimension elements after its collapses (before its flips)
};

struct CoarsenOptions {
  double size = 0;              // H: one target edge length
  sizing::SizeMap size_map;     // or one per input node
  // Or the mesh the input was copied from (same node ids): its local edge
  // length at each node is the target, and an edge it had is measured
  // against the shorter of that and its own length there.
  const Mesh* size_from = nullptr;
  // With size_from, a size_map (one per input node) is the target at each
  // node instead of the original's own size, and the original's edges are
  // still measured against no more than their length there; the input's
  // nodes are size_from's by id up to its node count, later ones new, or,
  // with size_lineage, its node sources (lib/packing's removals between
  // its insertions).
  // With size_from, when the input's nodes are not size_from's by id (a
  // chain of changes: a second pipeline run's old mesh is the first run's
  // result): the lineage from size_from to the input (pam.lineage/1, its
  // output nodes the input's). Each input node takes the size of the
  // size_from node it is, an inserted one the mix of its sources' sizes,
  // and edges are matched to size_from's through the node sources.
  const lineage::Lineage* size_lineage = nullptr;
  double min_length = sizing::SizeField::kDefaultMinLength;  // an edge is short below this fraction of its target
  double radius_edge = 2.0;     // B: the bound a collapse may go up to (tets and triangles)
  double min_dihedral = 5.0;    // D in degrees: the bound a collapse may go down to (tets)
  bool swap = true;             // face swaps (flips) of the touched cavities
  bool smooth = true;           // guarded smoothing of the touched nodes
  int max_passes = 50;          // rounds over the short edges
  // Tets: after the short edges, collapse edges still below their target
  // of the tets past the bounds, where that makes the cavity better.
  bool quality_pass = true;
  // Tets: where a collapse onto either end fails on its new elements, the
  // same collapse onto the edge's midpoint (collapse_relocation.h).
  bool relocate = true;
  // Tets: building the complex and listing the short edges run on up to
  // this many threads; the collapses run in order on one. The result does
  // not depend on how many.
  int threads = 1;
  // Called after each pass over the candidates (a long run's progress; the
  // result does not depend on it).
  std::function<void(const CoarsenPass&)> on_pass;
};

// The area (2D, surfaces) or volume (tets) of one ref, before and after.
struct RegionMeasure {
  Ref ref = 0;
  double before = 0;
  double after = 0;
  double relative_change() const { return before != 0 ? (after - before) / before : after; }
};

// Quality of the top-dimension elements (and, for tets, the constrained
// triangles) of a mesh.
struct CoarsenQuality {
  std::int64_t elements = 0;
  std::int64_t inverted = 0;
  double worst_radius_edge = 0;
  double min_dihedral = 180;              // tets only
  double min_angle = 180;                 // triangle meshes only, degrees
  double worst_triangle_radius_edge = 0;  // a tet mesh's boundary and interface triangles
  std::int64_t over_radius_edge = 0;      // elements over B
  std::int64_t under_min_dihedral = 0;    // tets under D
};

struct CoarsenStats {
  bool tets = true;  // false: a 2D or surface triangle mesh
  bool planar = false;
  std::int64_t nodes_before = 0, nodes_after = 0;
  // Collapses by the dimension of the removed node's entity (1 edge, 2
  // face, 3 volume; a vertex never moves).
  std::array<std::int64_t, 4> collapses_by_dim{};
  // Of those, the quality pass's (tets past the bounds; coarsen_tets.h).
  std::int64_t quality_collapses = 0;
  // Of those, the ones onto the edge's midpoint (collapse_relocation.h).
  std::int64_t relocated_collapses = 0;
  // Candidate edges not collapsed, by the reason of the direction that got
  // furthest through the checks, counted per attempt (an edge refused in one
  // pass may be tried again when its neighbourhood changed).
  std::array<std::int64_t, kRejectionCount> rejected{};
  std::int64_t short_before = 0;  // short edges of the input
  std::int64_t short_after = 0;   // left in the output
  int passes = 0;
  std::int64_t flips = 0;
  std::int64_t smoothing_moves = 0;
  CoarsenQuality quality_before, quality_after;
  std::vector<RegionMeasure> regions;  // by increasing ref
  double max_relative_region_change = 0;
  std::int64_t kept = 0, created = 0, removed = 0;  // top-dimension elements
  bool target_met = true;                            // no short edge left
  std::int64_t collapses() const { return collapses_by_dim[1] + collapses_by_dim[2] + collapses_by_dim[3]; }
};

struct CoarsenResult {
  Mesh mesh;
  CoarsenStats stats;
  // Per output element, the input element it is (cell order), kNoIndex when created.
  std::vector<Index> element_source;
  // Per input node: its output id, kNoIndex when it was removed.
  std::vector<Index> old_to_new;
  // Per input node: the input node it merged into (following later merges
  // to the one that stayed), kNoIndex for a node that stayed.
  std::vector<Index> merged_into;
};

// Tets go to coarsen_tets, triangle-only meshes to coarsen_triangles (a
// planar 2D mesh in the plane, otherwise a surface, each face in its own
// geometry). model may be null (the discrete mesh is the geometry); with
// one, every ref of the mesh must be an entity of it. Throws BadInput for a
// mesh coarsen cannot work on (hexahedra or quadrilaterals, no target
// size, a bad size map, a --size-from mesh of another node count, refs the
// model lacks, an inverted element).
CoarsenResult coarsen(const Mesh& mesh, const MeshModel* model, const CoarsenOptions& options);

// The sizes the options ask for (checked): a SizeField that is active.
sizing::SizeField coarsen_size_field(const Mesh& mesh, const CoarsenOptions& options);

// Throws BadInput naming the first element or corner whose ref is no entity
// of the model (tets: volumes; triangles: faces; edges: model edges;
// corners: vertices; 2D meshes: triangles are faces).
void check_refs_in_model(const Mesh& mesh, const MeshModel& model);

}  // namespace pam::coarsen
