#pragma once
// The automatic use of the two sheet operations (paper §5.2.2): "removal
// and split operations are applied to sheets with extremely high or low
// aspect ratios respectively". Each round takes the sheet furthest out of
// [min_ar, max_ar] (by |log AR|, the lowest id on a tie) that has not been
// refused: above max_ar it is removed; below min_ar it is split into
// K = max(2, round(1 / AR)) layers (64 at most), fewer when K layers
// would pass max_ar.
// Rounds go on until every sheet is within the bounds, or none out of them
// can be edited, or max_operations are done. Smoothing after is the
// caller's (changed_hexes() gives the region).

#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/sheet_removal.h"
#include "hex/whisker_sheets.h"
#include "vt/mesh_model.h"

namespace pam::hex {

struct AutoOptions {
  double max_ar = 2.0;
  double min_ar = 0.6;
  int max_operations = 200;
};

// One operation tried, applied or refused.
struct SheetOperation {
  std::string kind;  // "remove" or "split"
  int sheet = 0;     // its id in the mesh as it was before the operation
  int parts = 0;     // split: K
  std::size_t hexes = 0;  // of the sheet
  double aspect_ratio_before = 0;
  double aspect_ratio_after = 0;  // split: the new layers' mean AR; remove: 0
  double min_scaled_jacobian_before = 0, min_scaled_jacobian_after = 0;  // the whole mesh
  // The sheet's hexes before; after, the hexes the operation made or
  // changed (a split's new hexes, a removal's neighbours); 0 when refused.
  double sheet_min_scaled_jacobian_before = 0, sheet_min_scaled_jacobian_after = 0;
  Refusal refusal = Refusal::None;
  std::string reason;
};

// A sheet left out of the bounds at the end, and why.
struct SheetLeft {
  int sheet = 0;
  double aspect_ratio = 0;
  std::size_t hexes = 0;
  std::string why;
};

struct AutoResult {
  std::vector<SheetOperation> operations;  // in order, refused ones included
  std::vector<SheetLeft> left;             // in the final mesh's sheet ids
  bool within_bounds() const { return left.empty(); }
};

// Edits `h` in place.
AutoResult auto_sheets(HexMesh& h, const MeshModel* model, const AutoOptions& options);

// Per hex: 1 when it is not an input hex (made by a split, or renamed by a
// removal) or has a node that is not an input node at its input position
// (`input_points`: the input's coordinates) -- the region to smooth.
std::vector<std::uint8_t> changed_hexes(const HexMesh& h, const std::vector<double>& input_points);

// The smallest scaled Jacobian over the hexes of sheet `s` of `h`.
double sheet_min_scaled_jacobian(const HexMesh& h, const Sheet& s);

// The split count for a sheet of aspect ratio `ar` (see above).
int split_parts(double ar, const AutoOptions& options);

}  // namespace pam::hex
