#include "hex/sheet_rounds.h"

#include <algorithm>
#include <string>

#include "hex/figure_tolerance.h"
#include "hex/whisker_sheets.h"

namespace pam::hex {

bool any_applied(const std::vector<SheetOperation>& ops) {
  return std::any_of(ops.begin(), ops.end(), [](const SheetOperation& x) { return x.refusal == Refusal::None; });
}

RoundsResult auto_rounds(HexMesh& h, const MeshModel* model, AutoOptions options, int max_rounds,
                         const std::function<void()>& smooth_changed, const std::function<void(int)>& round_started) {
  RoundsResult r;
  std::vector<SheetLeft> left;
  const auto out_of_bounds = [&](const Sheet& s) {
    return clearly_above(s.aspect_ratio, options.max_ar) || clearly_above(options.min_ar, s.aspect_ratio);
  };
  for (r.rounds = 1; r.rounds <= max_rounds; ++r.rounds) {
    if (round_started) round_started(r.rounds);
    AutoResult a = auto_sheets(h, model, options);
    options.max_removal_trials -= a.removal_trials;
    options.stop_when_a_narrowed_part_is_unmended = false;
    const bool edited = any_applied(a.operations);
    r.operations.insert(r.operations.end(), a.operations.begin(), a.operations.end());
    r.narrowed_unmended.insert(r.narrowed_unmended.end(), a.narrowed_unmended.begin(), a.narrowed_unmended.end());
    left = std::move(a.left);
    if (!edited || !smooth_changed) break;
    smooth_changed();
    const SheetSet now = whisker_sheets(h);
    if (std::none_of(now.sheets.begin(), now.sheets.end(), out_of_bounds)) break;
  }
  r.rounds = std::min(r.rounds, max_rounds);
  // Sheet ids do not move with the smoothing, so the driver's findings
  // name the final mesh's sheets.
  for (const Sheet& s : whisker_sheets(h).sheets) {
    if (!out_of_bounds(s)) continue;
    SheetLeft l{s.id, s.aspect_ratio, s.hexes.size(),
                "the smoothing after the last round's edits moved it out of bounds (--max-rounds " +
                    std::to_string(max_rounds) + ")"};
    for (const SheetLeft& x : left)
      if (x.sheet == s.id) l.why = x.why;
    r.left.push_back(l);
  }
  return r;
}

}  // namespace pam::hex
