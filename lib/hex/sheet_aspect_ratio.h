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

// True when hex e's AR through some direction is below min_ar or above
// max_ar (beyond figure_tolerance.h's tolerance): a hex pressed or stretched however its sheets' means lie (a
// sheet's mean can hide hexes pressed at one end and stretched at the
// other, the cone's layers along its height).
bool hex_out_of_bounds(const HexMesh& h, Index e, double min_ar, double max_ar);
// How many hexes of `h` are out of bounds so.
std::size_t hexes_out_of_bounds(const HexMesh& h, double min_ar, double max_ar);

}  // namespace pam::hex
