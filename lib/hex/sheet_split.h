#pragma once
// Sheet split (paper §5.2.2, Figure 14 (a) to (c)): every hex of one
// whisker sheet cut into K across its axis, so the layer becomes K layers
// (the new sheets are copies of the old one, which is why any sheet can be
// split and the STC conditions still hold). Each axis edge gets K - 1 new
// nodes, on the entity the edge lies on: a model edge's at equal arc-length
// steps along it, a face's at equal steps along the edge and projected onto
// the face, a volume's at equal steps. The boundary quads and model-edge
// elements along the axis are cut with the hexes, keeping their refs.
// A split whose new hexes would not all have a positive scaled Jacobian at
// every corner (a projection onto a curved face folding one) is refused and
// leaves the mesh as it was; so is a sheet that crosses itself, which would
// need its hexes cut in two directions at once.

#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/sheet_removal.h"
#include "hex/whisker_sheets.h"
#include "vt/mesh_model.h"

namespace pam::hex {

struct SplitResult {
  Refusal refusal = Refusal::None;
  std::string reason;
  std::size_t hexes_split = 0;
  std::size_t nodes_added = 0;
  // Per hex of the edited mesh: 1 for the new hexes (the region to smooth).
  std::vector<std::uint8_t> changed_hexes;
  double aspect_ratio_after = 0;  // mean AR of the new hexes along the axis
};

// Splits sheet `sheet` of `sheets` (computed on `h` as it is) into `parts`
// (2 or more) layers. `model` places the new nodes; may be null.
SplitResult split_sheet(HexMesh& h, const SheetSet& sheets, int sheet, int parts, const MeshModel* model);

}  // namespace pam::hex
