#include "hex/narrowed_sweeps.h"

#include <cmath>
#include <optional>
#include <utility>

namespace pam::hex {

std::vector<NarrowedUnmended> unmended_narrowed_parts(const std::vector<Ref>& narrowed_parts,
                                                      const RoundsResult& rounds) {
  std::vector<NarrowedUnmended> unmended;
  for (const Ref v : narrowed_parts) {
    std::size_t tried = 0, applied = 0;
    std::string first_refusal, none_left;
    for (const auto& [volume, sentence] : rounds.narrowed_unmended)
      if (volume == v && none_left.empty()) none_left = sentence;
    for (const SheetOperation& x : rounds.operations)
      if (x.narrowed_part == v) {
        ++tried;
        applied += x.refusal == Refusal::None;
        if (first_refusal.empty() && x.refusal != Refusal::None) first_refusal = x.reason;
      }
    if (applied > 0 && rounds.left.empty()) continue;
    std::string why;
    if (applied > 0) {
      why = std::to_string(applied) + " removals across its sweep applied, but " + std::to_string(rounds.left.size()) +
            " sheets left out of bounds";
    } else {
      why = tried == 0 ? "no removal across its sweep tried"
                       : std::to_string(tried) + " removals across its sweep tried, none applied (the first: " +
                             first_refusal + ")";
      if (!none_left.empty()) why += "; " + none_left;
    }
    unmended.push_back({v, std::move(why)});
  }
  return unmended;
}

ResweepsAndRounds auto_resweeps_and_rounds(HexMesh& h, const MeshModel* model, const AutoOptions& options,
                                           const ResweepsAndRoundsOptions& sweeps,
                                           const ResweepsAndRoundsCallbacks& callbacks) {
  ResweepsAndRounds r;
  const auto growth_bound = [&](std::size_t hexes) {
    return static_cast<std::size_t>(std::floor(sweeps.max_growth * static_cast<double>(hexes)));
  };
  const std::size_t entry_hexes = h.hexes.size();
  const auto resweeps = [&](const std::vector<Ref>& resweep_anyway) {
    return auto_resweeps(h, options.min_ar, options.max_ar, sweeps.thickness, model, sweeps.unsmoothed,
                         growth_bound(entry_hexes), sweeps.old_length, resweep_anyway);
  };
  // The mesh before its re-sweeps, for the second start.
  std::optional<HexMesh> before_resweeps;
  if (sweeps.resweep) {
    if (callbacks.resweeps_started) callbacks.resweeps_started();
    if (sweeps.old_length) before_resweeps = h;
    r.resweeps = resweeps({});
  }
  AutoOptions rounds_options = options;
  const auto rounds = [&](bool first_start) {
    rounds_options.max_hexes = growth_bound(h.hexes.size());
    rounds_options.narrowed_parts.clear();
    for (const PartResweep& p : r.resweeps)
      if (p.narrowed) rounds_options.narrowed_parts.push_back(p.result.volume);
    rounds_options.stop_when_a_narrowed_part_is_unmended = first_start && before_resweeps.has_value();
    return auto_rounds(h, model, rounds_options, sweeps.max_rounds, callbacks.smooth_changed, callbacks.round_started);
  };
  r.rounds = rounds(true);
  if (!before_resweeps) return r;
  const std::vector<NarrowedUnmended> unmended = unmended_narrowed_parts(rounds_options.narrowed_parts, r.rounds);
  if (unmended.empty()) return r;

  for (const NarrowedUnmended& u : unmended) r.unmended.push_back(u.volume);
  h = std::move(*before_resweeps);
  if (callbacks.second_start) callbacks.second_start();
  r.resweeps = resweeps(r.unmended);
  for (PartResweep& p : r.resweeps)
    for (const NarrowedUnmended& u : unmended)
      if (p.result.volume == u.volume)
        p.sheet_edits_first = "left to the sheet edits first (its length per layer did not change): " + u.why +
                              (p.result.applied ? "; re-swept after all" : "; then not re-swept either (see reason)");
  r.rounds = rounds(false);
  r.second_start = true;
  return r;
}

}  // namespace pam::hex
