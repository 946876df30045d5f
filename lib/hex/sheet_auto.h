#pragma once
// The automatic use of the two sheet operations (paper §5.2.2): "removal
// and split operations are applied to sheets with extremely high or low
// aspect ratios respectively". Each round takes the sheet furthest out of
// [min_ar, max_ar] (by |log AR|, the lowest id on a tie, figures compared
// within figure_tolerance.h's relative tolerance) that has not been
// refused: above max_ar it is removed; below min_ar it is split into
// K = max(2, round(1 / AR)) layers (64 at most), fewer when K layers
// would pass max_ar.
// Rounds go on until every sheet is within the bounds, or none out of them
// can be edited, or max_operations are done. Smoothing after is the
// caller's (changed_hexes() gives the region).
//
// Before those, on a mesh where some sheet is out of the bounds (so not an
// unchanged model's), the removals a sheet's mean hides: a sheet whose mean AR is
// within the bounds but some of whose hexes are pressed past max_ar along
// its axis (the cone's layers that run its whole height, pressed where it
// narrows and wide where it widens: Figure 15 removes them). Such a removal
// trades hexes pressed at one end for hexes stretched at the other, so it
// is tried (most pressed hex first), the result smoothed with
// `smooth`, and kept only when fewer of the mesh's hexes are out of
// [min_ar, max_ar] in some direction (per hex of the mesh: the removal takes
// the sheet's own away) and the mesh's min scaled Jacobian is not lower; a
// trial not kept is reported refused (no_gain). This goes on until no
// candidate is kept or max_removal_trials trials are spent; the count of
// removals comes from that balance (where the model contracted against
// where it grew), the size ratio of §5.2.2's last paragraph read off the
// hexes.
//
// First of all, the removals across a narrowed sweep (sweep_auto.h): for
// each volume in narrowed_parts (a sweep out of bounds as a whole whose
// length per layer did not change) while its layers are still out of
// bounds as a whole (the mean AR along its sweep), a sheet whose hexes in
// the part all lie across its sweep and that contracted there (size ratio,
// geometric mean over those hexes, 1/sqrt(2) or less) is removed on a
// copy, the result smoothed, and kept when fewer of the mesh's hexes are
// out of bounds (per hex of the mesh) and the min scaled Jacobian is not
// lower, as for the pressed-hexes removals (the same trial budget); the
// most contracted first, a near tie to the lowest id. The paper's
// operation for the crank's board (Figure 17: a sheet removed in it).
//
// After the sheets' means, the mirror of the first step, the splits a
// sheet's mean hides: a sheet within the bounds on average with hexes
// stretched below min_ar along its axis (a quad mesh's chords turn, so one
// layer runs across a stretched leg in one place and along it in another:
// lshape's). With the old mesh only hexes that grew along the axis (size
// ratio 2 layers or more) count, and K is the layer count of their size
// ratio (geometric mean), else split_parts of the most stretched one. The
// most stretched sheet is split on a copy, smoothed, and kept when fewer
// of the mesh's hexes are out of bounds (counted: a split adds hexes
// within them) and the min scaled Jacobian is not lower; otherwise
// refused (no_gain) and not tried again; until none is kept or
// max_split_trials are spent.

#include <functional>
#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/sheet_removal.h"
#include "hex/sheet_size_ratio.h"
#include "hex/whisker_sheets.h"
#include "vt/mesh_model.h"

namespace pam::hex {

struct AutoOptions {
  double max_ar = 2.0;
  double min_ar = 0.6;
  int max_operations = 200;
  // No split that would take the mesh past this many hexes (0: no limit).
  // Splits can cascade: one makes the sheets across it thinner, so with a
  // narrow [min_ar, max_ar] those fall below min_ar in turn, and the mesh
  // would grow without end; the caller sets a multiple of its input's.
  std::size_t max_hexes = 0;
  // The pressed-hexes removals (above): trials at most (0: none), and the
  // smoothing a trial's result gets before it is judged, given the hexes
  // the removal changed (none: judged as edited).
  int max_removal_trials = 24;
  // The stretched-hexes splits (above): trials at most (0: none).
  int max_split_trials = 0;

  std::function<void(HexMesh&, const std::vector<std::uint8_t>&)> smooth;
  // The mesh the input was copied from and the copy before smoothing
  // (sheet_size_ratio.h; no old mesh: not known). With it the size ratios decide:
  // a pressed hex counts for the pressed-hexes removals only where it
  // contracted along the sheet's axis, a sheet above max_ar is removed
  // only where it contracted (one pressed because its hexes grew across
  // its axis is refused, not_contracted), and a split's K is the size
  // ratio's layer count where that is 2 or more.
  SizeRatioMeshes size_ratio_meshes;
  // Sweep parts (volume refs) to narrow by removals across their sweep
  // (above); needs size_ratio_meshes.
  std::vector<Ref> narrowed_parts;
  // Return right after those removals when one of narrowed_parts is left
  // out of bounds without any removal applied to it (no candidate, or none
  // kept): narrowed_sweeps.h re-sweeps it and starts again, so the edits
  // after would be thrown away. auto_rounds keeps it for its first round
  // only.
  bool stop_when_a_narrowed_part_is_unmended = false;
};

// One operation tried, applied or refused.
struct SheetOperation {
  std::string kind;  // "remove" or "split"
  bool pressed_hexes = false;  // a pressed-hexes removal (above), not the sheet's mean AR
  bool stretched_hexes = false;  // a stretched-hexes split (above)
  Ref narrowed_part = 0;  // a removal across this narrowed part's sweep (above); 0: not one
  // pressed_hexes: the largest AR along the axis over the sheet's (counted) hexes;
  // stretched_hexes: the smallest
  double most_pressed = 0;
  std::size_t out_of_bounds_before = 0, out_of_bounds_after = 0;  // either: hexes_out_of_bounds()
  int sheet = 0;     // its id in the mesh as it was before the operation
  int parts = 0;     // split: K
  std::size_t hexes = 0;  // of the sheet
  double aspect_ratio_before = 0;
  double aspect_ratio_after = 0;  // split: the new layers' mean AR; remove: 0
  double size_ratio = 0;  // with AutoOptions::old_points: the sheet's (sheet_size_ratio.h); NaN: unknown
  bool parts_from_size_ratio = false;  // split: K is layers_for_size_ratio(size_ratio)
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
  int removal_trials = 0;                  // pressed-hexes trials spent
  int split_trials = 0;                    // stretched-hexes trials spent
  // Per narrowed part the removals left out of bounds with no candidate:
  // why none was left (the sheets across its sweep that cross themselves,
  // that did not contract).
  std::vector<std::pair<Ref, std::string>> narrowed_unmended;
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

// The split count for a sheet of aspect ratio `ar` (see above; a half
// rounds up, within figure_tolerance.h's tolerance).
int split_parts(double ar, const AutoOptions& options);
// The split count for a sheet of aspect ratio `ar` and size ratio
// `size_ratio` (NaN: unknown): layers_for_size_ratio where that is 2 or
// more (fewer while K layers would pass max_ar), else split_parts(ar).
int split_parts(double ar, double size_ratio, const AutoOptions& options);

}  // namespace pam::hex
