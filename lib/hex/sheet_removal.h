#pragma once
// Sheet removal (paper §5.2.2, Figure 14 (a) to (b)): the layer of hexes of
// one whisker sheet collapsed, each axis edge to one node, so the hexes on
// either side of the layer meet. Applied only when the result is valid:
// - the sheet does not cross itself (a hex in it through two directions);
// - no hex of the sheet has both faces across the axis on the boundary
//   (the paper's example of a sheet that cannot go: the layer is the
//   model's whole thickness there);
// - no two axis edges share a node (a node merged twice);
// - the two ends of each axis edge are on the same model entity, or one's
//   entity lies on the other's boundary (entity_closure.h); the merged
//   node is the one on the lower entity, where it was, or for one entity
//   the midpoint placed on it (node_placement.h);
// - the result keeps every invariant of hex_validity.h, with a positive
//   scaled Jacobian at every corner of the hexes that changed;
// - the paper's fourth STC condition: each remaining sheet still meets two
//   other sheets at a hex (the first three hold for any removal, §5.2.2).
// A refused removal leaves the mesh as it was and says why.

#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/whisker_sheets.h"
#include "vt/mesh_model.h"

namespace pam::hex {

enum class Refusal {
  None,
  NoSuchSheet,
  SelfIntersecting,
  OppositeBoundaryFaces,
  SharedAxisNode,
  DifferentEntities,
  Invalid,         // an invariant of hex_validity.h would break
  LonelySheet,     // STC condition 4
  NoGain,          // --auto's pressed-hexes removal: valid, but the smoothed result was not better
  NotContracted,   // --auto with the old mesh: pressed, but its size ratio along the axis says it did not contract
};
// "none", "no_such_sheet", "self_intersecting", ...
const char* refusal_name(Refusal r);

struct RemovalResult {
  Refusal refusal = Refusal::None;
  std::string reason;  // a sentence when refused
  std::size_t hexes_removed = 0;
  std::size_t nodes_merged = 0;
  // Per hex of the edited mesh: 1 when it has a node the removal merged or
  // moved (the region to smooth).
  std::vector<std::uint8_t> changed_hexes;
};

// Removes sheet `sheet` of `sheets` (computed on `h` as it is). `model`
// places merged nodes on their entities; may be null.
RemovalResult remove_sheet(HexMesh& h, const SheetSet& sheets, int sheet, const MeshModel* model);

}  // namespace pam::hex
