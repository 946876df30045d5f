#pragma once
// hexsheet --auto's rounds (paper Figure 15 (c)-(e)): auto_sheets' edits,
// then the smoothing of the hexes they changed, again while the smoothing
// left sheets out of bounds (it can move a layer next to an edited one out
// of them), up to max_rounds; then the sheets out of bounds in the final
// mesh, each with what the driver found on it (its refusal, the growth
// bound) or, where it found nothing, that the last round's smoothing moved
// it out. The smoothing is the caller's (the hex stage sits beside smooth,
// not above it).

#include <functional>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/sheet_auto.h"
#include "vt/mesh_model.h"

namespace pam::hex {

struct RoundsResult {
  std::vector<SheetOperation> operations;  // every round's, in order
  std::vector<SheetLeft> left;             // in the final mesh's sheet ids
  std::vector<std::pair<Ref, std::string>> narrowed_unmended;  // every round's (AutoResult)
  int rounds = 0;
};

// True when some operation of `ops` was applied.
bool any_applied(const std::vector<SheetOperation>& ops);

// `smooth_changed` smooths the hexes the edits changed so far (empty: no
// smoothing, one round); `round_started` is told each round's number.
// `options.max_removal_trials` is one budget for all the rounds.
RoundsResult auto_rounds(HexMesh& h, const MeshModel* model, AutoOptions options, int max_rounds,
                         const std::function<void()>& smooth_changed, const std::function<void(int)>& round_started);

}  // namespace pam::hex
