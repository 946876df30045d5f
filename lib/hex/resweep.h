#pragma once
// Partial re-sweep of a sweepable part (paper §5.2.1, Figure 11): the
// part's interior layers removed and its source face mesh swept again to
// its target with a new number of layers, conforming to the kept rest of
// the mesh, which is left as it was (its hexes keep their nodes, its nodes
// their positions). The source and target faces keep their nodes (they are
// what the part shares with the rest); each column between them gets new
// nodes at the sweep's node distribution (sweep_detection.h), resampled to
// the new layer count:
// - a column on a model edge by arc length along the edge of the new
//   model (node_placement.h);
// - a column on a linking face at that arc length along the old column,
//   projected onto the face;
// - an inner column by the sweep projection of swept meshers: at each
//   level, the least-squares affine map that takes the source face's
//   boundary columns to that level's (and one from the target's), applied
//   to the column's source (target) node, blended by the level's fraction.
// The hexes are the part's first layer repeated up the new columns; the
// quads and model-edge elements along the sweep likewise, refs kept.
//
// Refused, with the mesh left as it was, when the part is not a sweep,
// when a linking face is shared with hexes outside the part (its mesh would
// change under them), when a column's inner nodes lie on different
// entities or on a model vertex (a model edge or face split across the
// sweep), when the part holds an interface quad or model edge across the
// sweep between its ends, or when a new hex fails hex_validity.h.
//
// Lineage: every new node is the mix of the two old column nodes around
// its place (by the old levels), in a hex that held that stretch of the
// column; the part's old inner nodes are deleted, its hexes and its
// elements along the sweep removed and the new ones created.

#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/sweep_detection.h"
#include "vt/mesh_model.h"

namespace pam::hex {

struct ResweepResult {
  bool applied = false;
  std::string reason;  // a sentence when refused
  Ref volume = 0;
  int layers_before = 0, layers_after = 0;
  std::size_t hexes_removed = 0, hexes_added = 0, nodes_removed = 0, nodes_added = 0;
  double length = 0;  // the columns' mean length
  double min_scaled_jacobian_before = 0, min_scaled_jacobian_after = 0;  // over the part's hexes
  // Per hex of the edited mesh: 1 for the new hexes.
  std::vector<std::uint8_t> new_hexes;
};

// The layer count for a part of mean column length `length` with layers
// of thickness `thickness` (at least 1).
int resweep_layers(double length, double thickness);

// Re-sweeps `part` (find_sweep on `h` as it is) with `layers` layers.
// `model` places the new nodes on their entities; may be null.
// `unsmoothed` (optional, 3 coordinates per input node): the mesh before a
// smoothing that tried to mend the part's stretched hexes; the part's
// source and target nodes go back there first, so the hexes of the rest
// that share them are the copy's again (the smoothing's reason is gone with
// the hexes the re-sweep replaces).
ResweepResult resweep(HexMesh& h, const SweepPart& part, int layers, const MeshModel* model,
                      const std::vector<double>* unsmoothed = nullptr);

}  // namespace pam::hex
