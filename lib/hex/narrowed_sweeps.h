#pragma once
// hexsheet --auto's re-sweeps (sweep_auto.h) and sheet rounds
// (sheet_rounds.h) together, for the second start a sweep narrowed across
// its sweep may need. Such a part (its length per layer did not change) is
// not re-swept but left to the sheet edits, which first try removing
// sheets across its sweep (sheet_auto.h). Where they cannot mend it -- no
// removal across its sweep applied, or sheets left out of bounds -- the
// mesh is put back as it was before the re-sweeps, the re-sweeps run again
// with that part re-swept after all (its entry's sheet_edits_first says
// what the sheet edits found), and the rounds run again on the result. The
// first start returns as soon as a narrowed part is left with no removal
// applied (its other edits would be thrown away); the second start runs
// its rounds through. Without a way to tell a narrowed part (no old
// mesh), or without re-sweeps, there is one start. The smoothing and the
// progress are the caller's, as for auto_rounds (the hex stage sits beside
// smooth, not above it).

#include <functional>
#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/sheet_auto.h"
#include "hex/sheet_rounds.h"
#include "hex/sweep_auto.h"
#include "vt/mesh_model.h"

namespace pam::hex {

struct ResweepsAndRoundsOptions {
  bool resweep = true;  // false: the sheet edits alone, one start
  // The re-sweeps' old layer thickness, and a part's columns' old length
  // (empty: no part is left to the sheet edits as narrowed; one start).
  LayerThickness thickness;
  OldLength old_length;
  const std::vector<double>* unsmoothed = nullptr;  // resweep()'s (may be null)
  // No re-sweep takes the mesh past max_growth times the hexes it had on
  // entry, no split past max_growth times the hexes it has after its
  // re-sweeps (AutoOptions::max_hexes).
  double max_growth = 4;
  int max_rounds = 4;  // auto_rounds'
};

struct ResweepsAndRoundsCallbacks {
  std::function<void()> smooth_changed;    // auto_rounds' (empty: no smoothing, one round)
  std::function<void(int)> round_started;  // auto_rounds' (may be empty)
  std::function<void()> resweeps_started;  // before the first start's re-sweeps (may be empty)
  // Before the second start's re-sweeps, the mesh put back as it was: what
  // the caller gathered from the first start (its smoothing's figures) no
  // longer holds. May be empty.
  std::function<void()> second_start;
};

struct ResweepsAndRounds {
  std::vector<PartResweep> resweeps;  // the last start's, every volume of the mesh
  RoundsResult rounds;                // the last start's
  bool second_start = false;          // the narrowed parts in `unmended` re-swept after all
  std::vector<Ref> unmended;          // the first start's narrowed parts the sheet edits could not mend
};

// A narrowed part the sheet edits did not mend in `rounds`, and what they
// did on it: the removals across its sweep tried (the first refusal's
// reason) or that none was, with why none was left (AutoResult's
// narrowed_unmended), or the removals applied and the sheets left out of
// bounds.
struct NarrowedUnmended {
  Ref volume = 0;
  std::string why;
};

// Those of `narrowed_parts` (in their order) that `rounds` did not mend:
// no removal across the part's sweep applied, or any sheet of the mesh
// left out of bounds.
std::vector<NarrowedUnmended> unmended_narrowed_parts(const std::vector<Ref>& narrowed_parts,
                                                      const RoundsResult& rounds);

// --auto's re-sweeps of `h` (with `options`' min_ar and max_ar), then its
// sheet rounds (auto_rounds with `options`, whose max_hexes,
// narrowed_parts and stop_when_a_narrowed_part_is_unmended are set here),
// and the second start above where a narrowed part is left unmended.
ResweepsAndRounds auto_resweeps_and_rounds(HexMesh& h, const MeshModel* model, const AutoOptions& options,
                                           const ResweepsAndRoundsOptions& sweeps,
                                           const ResweepsAndRoundsCallbacks& callbacks);

}  // namespace pam::hex
