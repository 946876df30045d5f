#pragma once
// The re-sweeps `hexsheet --auto` makes (paper §5.2.1) before it edits
// sheets: each volume of the mesh whose hexes are a sweep
// (sweep_detection.h) with its layers stretched or pressed past the bounds
// as a whole -- the mean over the part's hexes of the aspect ratio along
// the sweep (sheet_aspect_ratio.h, equation (3)) below min_ar or above
// max_ar -- is re-swept (resweep.h) with the layer count its new length
// and its old layer thickness give. A volume that is not a sweep, or whose
// re-sweep is refused, is left to the sheet edits, with the reason.
//
// With the old mesh, a part out of bounds whose length along the sweep
// still holds its layers at the old thickness (its columns' length now
// over their length in the old mesh, times its layers, rounds to its
// layers) did not change along its sweep: its cross-section contracted or
// grew (the crank's board, narrowed across its sweep), which makes its
// hexes deeper than wide, not its layers thicker. A re-sweep would replace
// every hex to fix what the removal of sheets across the sweep fixes, so
// such a part is left to the sheet edits (`narrowed`, with the reason;
// AutoOptions::narrowed_parts), and re-swept only when they cannot mend
// it (narrowed_sweeps.h asks again with the volume in `resweep_anyway`).

#include <functional>
#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/resweep.h"
#include "hex/sweep_detection.h"
#include "vt/mesh_model.h"

namespace pam::hex {

// One volume as --auto or --resweep found it, and what became of it.
struct PartResweep {
  std::string criterion;  // "requested" or "layer_aspect_ratio"
  SweepPart part;         // as found before the re-sweep
  double layer_aspect_ratio = 0;  // the mean AR along the sweep (0 when not a sweep)
  double layer_thickness = 0;     // the thickness the layer count came from
  bool tried = false;             // --auto: out of bounds, so re-swept or refused
  // The columns' mean length in the old mesh (0: no old mesh), and whether
  // the part was left to the sheet edits because its length per layer did
  // not change (above).
  double old_length = 0;
  bool narrowed = false;
  // When the sheet edits were tried first and could not mend the part: what
  // they did (why it was re-swept after all); empty otherwise.
  std::string sheet_edits_first;
  ResweepResult result;
};

// The mean over the part's hexes of the AR along its sweep direction.
double layer_aspect_ratio(const HexMesh& h, const SweepPart& part);

// The old layer thickness of a part (found on `h` as it is now): > 0 when
// known (from the old mesh), else the source face's mean edge length is
// taken (cube-shaped layers).
using LayerThickness = std::function<double(const SweepPart&)>;
// A part's columns' mean length in the old mesh (0: not known).
using OldLength = std::function<double(const SweepPart&)>;

// The layer count a part's length now gives at its old layer thickness
// (old_length / layers, not scaled): layers * length / old_length, a half
// rounding up within figure_tolerance.h's tolerance; 0 when old_length is
// not known. Equal to the part's layers: its length per layer did not change.
int layers_at_old_thickness(const SweepPart& part, double old_length);

// Re-sweeps volume `volume` of `h` with `layers` layers (0: from its length
// and `thickness`).
// `unsmoothed`: as resweep() takes it (may be null).
PartResweep resweep_volume(HexMesh& h, Ref volume, int layers, const LayerThickness& thickness, const MeshModel* model,
                           const std::vector<double>* unsmoothed);

// --auto's re-sweeps, every volume of the mesh in increasing ref order; no
// re-sweep that takes the mesh past `max_hexes` hexes (0: no limit).
// `old_length` (may be empty: no part is left to the sheet edits as
// narrowed) tells a part whose length per layer did not change; those in
// `resweep_anyway` are re-swept all the same.
std::vector<PartResweep> auto_resweeps(HexMesh& h, double min_ar, double max_ar, const LayerThickness& thickness,
                                       const MeshModel* model, const std::vector<double>* unsmoothed,
                                       std::size_t max_hexes, const OldLength& old_length = {},
                                       const std::vector<Ref>& resweep_anyway = {});

}  // namespace pam::hex
