#pragma once
// The paper's sheet aspect ratio (§5.2.2, equation 3): for a hex E of a
// sheet with its axis z, AR(E) = (sum e_x + sum e_y) / (2 sum e_z), the
// four edges of each direction; the sheet's is the mean over its hexes
// ("the average of the aspect ratios of the sheet elements in the
// direction of the sheet axis"). A cube gives 1; a layer pressed flat
// across its axis a large AR (removal), one stretched along it a small AR
// (split).

#include "hex/hex_mesh.h"

namespace pam::hex {

// AR of hex `e` with its axis along direction d (kHexEdges).
double hex_aspect_ratio(const HexMesh& h, Index e, int direction);

}  // namespace pam::hex
