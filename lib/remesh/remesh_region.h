#pragma once
// remesh-region (paper §5.2.1, first paragraph; docs/remesh.md): where
// refinement cannot finish, the tets that fail the gate (or are inverted)
// are cut out with K rings of tets around them, the region grown until
// each of its parts is bounded by a closed manifold surface (region.h),
// and each part's hole filled again by TetGen's constrained Delaunay
// refinement of that surface (fill_hole.h). Every triangle of the surface
// stays as it is, so the result conforms to the kept mesh and keeps every
// boundary triangle, edge element and ref.
//
// A part TetGen cannot fill (its surface folds, TetGen fails or dies on
// it) fails the attempt, and a filling that leaves new tets failing is
// tried again too: the region grows by one more ring and every part is
// filled again, up to max_attempts times, or until a filling fails in
// more figures than the best so far (a larger region that did worse);
// the filling with the fewest failing new tets is kept. With a model, when
// no attempt makes one, the whole mesh is filled inside the model's own
// surface (model_surface.h); when that fails too, or without a model, the
// mesh comes back unchanged with the reason.
//
// Stitched back: every kept tet, triangle and edge in its order (tets:
// the kept ones first, then the new ones part by part); the nodes inside
// the region that no element uses any more (the old interior of the hole)
// are dropped and the rest numbered densely in their order
// (mesh/compact_nodes.h), the surface remesh's new nodes and then TetGen's
// appended after them. The lineage says which tets (and triangles and
// edges, where the surface was meshed again) were removed and, for each
// new node, the old element it lies in (a new surface node: the old
// boundary triangle under it; a new interior node: the old tet of its part
// it lies in or is nearest to) and its barycentric weights there.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lineage/lineage.h"
#include "mesh/mesh.h"
#include "vt/mesh_model.h"

namespace pam::remesh {

struct RemeshOptions {
  double radius_edge = 2.5;   // a tet fails over it; TetGen's -q bound
  double min_dihedral = 10;   // degrees: a tet fails under it; TetGen's /D bound (0: no dihedral bound)
  int layers = 1;             // K: rings of tets around the failing ones
  int max_attempts = 4;       // fillings tried, each with one more ring
  // A region whose rings take in more than this share of the mesh's tets
  // is widened to the whole mesh at once: the rings after it would each
  // fill nearly the whole mesh again for the few tets they keep, and the
  // whole mesh's filling is the one such a search ends at (docs/remesh.md,
  // "Most of the mesh"). 1 turns it off.
  double whole_above = 0.5;
  // With a model: the radius-edge bound the region's model-face triangles
  // are refined to (surface_remesh.h; at most radius_edge). Below the
  // gate's B because a tet on a triangle near B is over B and TetGen's -Y
  // cannot split the triangle; 1.6 is a smallest angle of about 18 degrees,
  // above the sqrt(2) (20.7 degrees) where Ruppert-style refinement stops
  // being sure to end (docs/remesh.md has the measurements).
  double surface_radius_edge = 1.6;
  // With a model: where no region around the failing tets could be filled
  // (the copy's boundary crosses itself there, or every filling failed),
  // the whole mesh is filled again inside the model's own surface
  // (model_surface.h) as a last attempt.
  bool model_surface_fallback = true;
  // With a model: only that, the whole mesh inside the model's surface,
  // without looking for a region (the pipeline's last round, where the
  // rounds before it left the gate failed: docs/pipeline.md).
  bool whole_from_model = false;
  // The sizes the mesh inside the model's surface should have: the
  // original mesh's own (coarsen's --size-from), through the lineage from
  // it to the input when the input's nodes are not its by id. Null: the
  // model's surface as it is (model_surface.h).
  const Mesh* size_from = nullptr;
  const lineage::Lineage* size_lineage = nullptr;
};

struct RemeshPart {
  Ref ref = 0;
  std::int64_t tets_removed = 0, tets_created = 0, nodes_inserted = 0;
  std::int64_t surface_triangles = 0;
};

struct RemeshStats {
  std::int64_t tets_before = 0, nodes_before = 0;
  std::int64_t failing_before = 0, inverted_before = 0;  // failing counts inverted ones
  int attempts = 0;  // fillings tried (0: nothing failed)
  int layers = 0;    // rings around the failing tets in the attempt kept
  bool whole = false;  // that attempt's region was widened to the whole mesh (whole_above)
  std::int64_t pinched_edges = 0, pinched_vertices = 0;  // grown over, in the attempt kept
  std::vector<RemeshPart> parts;
  std::int64_t region_tets = 0;  // removed
  std::int64_t tets_kept = 0, tets_created = 0;
  std::int64_t nodes_deleted = 0, nodes_inserted = 0;
  std::int64_t tets_after = 0, nodes_after = 0;
  std::int64_t failing_after = 0, inverted_after = 0;
  double worst_radius_edge_after = 0, min_dihedral_after = 180;
  // The surface remesh (with a model; surface_remesh.h), in the attempt kept.
  bool surface = false;                                  // asked for (a model given)
  std::int64_t bad_triangles_before = 0, bad_triangles_after = 0;  // the mesh's, over the bound
  std::int64_t patch_triangles = 0;       // triangles whose every tet was cut out
  std::int64_t triangles_removed = 0, triangles_created = 0, surface_nodes_inserted = 0;
  std::string switches;  // TetGen's
  // The filling kept is the whole mesh inside the model's own surface
  // (model_surface.h): asked for, or the last resort.
  bool from_model_surface = false;
  std::int64_t model_surface_collapses = 0;  // the model's surface coarsened to the sizes (size_from)
  bool remeshed = false;    // a filling was stitched in
  std::string failure;      // why the last attempt failed, when none succeeded
  bool target_met = false;  // no tet fails after (with a model: and no triangle is over the bound)
};

struct RemeshResult {
  Mesh mesh;
  lineage::Lineage lineage;
  RemeshStats stats;
};

// With a model (the new one), the region takes the tets on triangles over
// the radius-edge bound too, and the model's faces inside it are meshed
// again on it (surface_remesh.h) before the hole is filled; without one,
// every boundary triangle stays as it is.
// Throws BadInput for a mesh without tets, with hexahedra or quadrilaterals,
// or with a face shared by three tets.
RemeshResult remesh_region(const Mesh& mesh, const RemeshOptions& options, const MeshModel* model = nullptr);

// The same from the tets flagged in `seeds` (one flag per tet) instead of
// the failing ones; the failing counts are still the bounds'.
RemeshResult remesh_tets(const Mesh& mesh, std::span<const std::uint8_t> seeds, const RemeshOptions& options,
                         const MeshModel* model = nullptr);

// Per tet: 1 when it is inverted (exact orient3d not positive), over the
// radius-edge bound or under the dihedral bound.
std::vector<std::uint8_t> failing_tets(const Mesh& mesh, double radius_edge, double min_dihedral);

}  // namespace pam::remesh
