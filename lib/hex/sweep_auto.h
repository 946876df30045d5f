#pragma once
// The re-sweeps `hexsheet --auto` makes (paper §5.2.1) before it edits
// sheets: each volume of the mesh whose hexes are a sweep
// (sweep_detection.h) with its layers stretched or pressed past the bounds
// as a whole -- the mean over the part's hexes of the aspect ratio along
// the sweep (sheet_aspect_ratio.h, equation (3)) below min_ar or above
// max_ar -- is re-swept (resweep.h) with the layer count its new length
// and its old layer thickness give. A volume that is not a sweep, or whose
// re-sweep is refused, is left to the sheet edits, with the reason.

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
  ResweepResult result;
};

// The mean over the part's hexes of the AR along its sweep direction.
double layer_aspect_ratio(const HexMesh& h, const SweepPart& part);

// The old layer thickness of a part (found on `h` as it is now): > 0 when
// known (from the old mesh), else the source face's mean edge length is
// taken (cube-shaped layers).
using LayerThickness = std::function<double(const SweepPart&)>;

// Re-sweeps volume `volume` of `h` with `layers` layers (0: from its length
// and `thickness`).
// `unsmoothed`: as resweep() takes it (may be null).
PartResweep resweep_volume(HexMesh& h, Ref volume, int layers, const LayerThickness& thickness, const MeshModel* model,
                           const std::vector<double>* unsmoothed);

// --auto's re-sweeps, every volume of the mesh in increasing ref order; no
// re-sweep that takes the mesh past `max_hexes` hexes (0: no limit).
std::vector<PartResweep> auto_resweeps(HexMesh& h, double min_ar, double max_ar, const LayerThickness& thickness,
                                       const MeshModel* model, const std::vector<double>* unsmoothed,
                                       std::size_t max_hexes);

}  // namespace pam::hex
