#include "hex/sheet_auto.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>

#include "hex/figure_tolerance.h"
#include "hex/hex_validity.h"
#include "hex/sheet_aspect_ratio.h"
#include "hex/sheet_size_ratio.h"
#include "hex/sheet_split.h"
#include "hex/sweep_auto.h"
#include "hex/sweep_detection.h"
#include "hex/whisker_sheets.h"

namespace pam::hex {
namespace {

bool out_of_bounds(double ar, const AutoOptions& o) {
  return clearly_above(ar, o.max_ar) || clearly_above(o.min_ar, ar);
}

double size_ratio_of(const HexMesh& h, const Sheet& s, const AutoOptions& o) {
  return o.size_ratio_meshes.old_points ? sheet_size_ratio(h, s, o.size_ratio_meshes) : std::numeric_limits<double>::quiet_NaN();
}

// What identifies a sheet across operations that do not touch it: its
// axis edges by their end nodes (node ids are stable while editing).
std::vector<std::uint64_t> signature(const SheetSet& s, const Sheet& sh) {
  std::vector<std::uint64_t> k;
  for (Index e : sh.axis_edges) k.push_back(edge_key(s.edges.ends[e][0], s.edges.ends[e][1]));
  return k;
}

// The largest AR along its axis over the hexes of s; with the old mesh,
// over those that contracted along it (a hex pressed because it grew
// across the axis is no removal's case).
double most_pressed_hex(const HexMesh& h, const Sheet& s, const AutoOptions& o) {
  double m = 0;
  for (const SheetHex& x : s.hexes)
    if (!o.size_ratio_meshes.old_points || contracted(hex_size_ratio(h, x.hex, x.direction, o.size_ratio_meshes)))
      m = std::max(m, hex_aspect_ratio(h, x.hex, x.direction));
  return m;
}

// The removals tried and not kept stay so for the call: a sheet is held by
// its axis edges' ends, followed through later merges (node ids are
// stable), so a removal elsewhere that renames its edges does not bring it
// back.
class RemovalsRefused {
 public:
  bool holds(const HexMesh& h, const SheetSet& sheets, const Sheet& sh) const {
    std::set<std::uint64_t> mine;
    for (Index e : sh.axis_edges) mine.insert(edge_key(sheets.edges.ends[e][0], sheets.edges.ends[e][1]));
    for (const auto& x : edges_)
      if (mine.count(edge_key(h.representative(x[0]), h.representative(x[1])))) return true;
    return false;
  }
  void add(const SheetSet& sheets, const Sheet& sh) {
    for (Index e : sh.axis_edges) edges_.push_back(sheets.edges.ends[e]);
  }

 private:
  std::vector<std::array<Index, 2>> edges_;
};

// The candidates, (figure, id) in id order, one at a time by the figure:
// the largest first (or the smallest), a near tie (figure_tolerance.h) to
// the lowest id (a tolerance is no strict weak order to sort by).
std::vector<std::pair<double, int>> in_trial_order(std::vector<std::pair<double, int>> candidates, bool largest_first) {
  std::vector<std::pair<double, int>> ordered;
  while (!candidates.empty()) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < candidates.size(); ++i)
      if (largest_first ? clearly_above(candidates[i].first, candidates[best].first)
                        : clearly_above(candidates[best].first, candidates[i].first))
        best = i;
    ordered.push_back(candidates[best]);
    candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return ordered;
}

// A sheet trial (the removal rules of sheet_auto.h): sheet `id` of `sheets`
// removed from a copy of `h`, smoothed, and kept when fewer hexes per hex
// of the mesh are out of bounds and the min scaled Jacobian is not lower
// than `sj_before`; `h` becomes the copy then. Fills op's refusal, reason
// and after figures; `what` names the removal in a refusal's reason.
bool try_removal(HexMesh& h, const SheetSet& sheets, int id, const MeshModel* model, const AutoOptions& o,
                 std::size_t out_before, double sj_before, const std::string& what, SheetOperation& op) {
  HexMesh trial = h;
  const RemovalResult x = remove_sheet(trial, sheets, id, model);
  op.refusal = x.refusal;
  op.reason = x.reason;
  op.min_scaled_jacobian_after = sj_before;
  if (x.refusal == Refusal::None) {
    if (o.smooth) o.smooth(trial, x.changed_hexes);
    op.out_of_bounds_after = hexes_out_of_bounds(trial, o.min_ar, o.max_ar);
    const double sj_after = min_scaled_jacobian(trial);
    // Fewer out of bounds per hex of the mesh: after / |after| < before / |before|.
    const bool fewer = op.out_of_bounds_after * h.hexes.size() < out_before * trial.hexes.size();
    if (fewer && at_least(sj_after, sj_before)) {
      op.min_scaled_jacobian_after = sj_after;
      op.sheet_min_scaled_jacobian_after = min_scaled_jacobian(trial, x.changed_hexes);
    } else {
      op.refusal = Refusal::NoGain;
      op.reason = what + " and smoothing leaves " + std::to_string(op.out_of_bounds_after) + " of " +
                  std::to_string(trial.hexes.size()) + " hexes out of bounds (" + std::to_string(out_before) + " of " +
                  std::to_string(h.hexes.size()) + " before) and a min scaled Jacobian of " + std::to_string(sj_after) +
                  " (" + std::to_string(sj_before) + " before)";
    }
  }
  if (op.refusal != Refusal::None) return false;
  h = std::move(trial);
  return true;
}

// The trials of `ordered` ((figure, id), in trial order) on `h` until one
// is kept (true) or the call's trial budget is spent: each is described by
// `describe` (the criterion's fields of its operation, from its figure),
// tried (try_removal, named by `what`) and reported; one not kept is
// refused for the rest of the call.
bool removal_trials(HexMesh& h, const SheetSet& sheets, const std::vector<std::pair<double, int>>& ordered,
                    const MeshModel* model, const AutoOptions& o, RemovalsRefused& refused, AutoResult& r,
                    const std::function<void(SheetOperation&, double, const Sheet&)>& describe,
                    const std::function<std::string(int)>& what) {
  const std::size_t out_before = hexes_out_of_bounds(h, o.min_ar, o.max_ar);
  const double sj_before = min_scaled_jacobian(h);
  for (const auto& [figure, id] : ordered) {
    if (r.removal_trials >= o.max_removal_trials) break;
    ++r.removal_trials;
    const Sheet& sh = sheets.sheets[id];
    SheetOperation op;
    op.kind = "remove";
    op.sheet = id;
    op.hexes = sh.hexes.size();
    op.aspect_ratio_before = sh.aspect_ratio;
    describe(op, figure, sh);
    op.min_scaled_jacobian_before = sj_before;
    op.sheet_min_scaled_jacobian_before = sheet_min_scaled_jacobian(h, sh);
    op.out_of_bounds_before = out_before;
    const bool kept = try_removal(h, sheets, id, model, o, out_before, sj_before, what(id), op);
    if (!kept) refused.add(sheets, sh);
    r.operations.push_back(std::move(op));
    if (kept) return true;
  }
  return false;
}

// The pressed-hexes removals (sheet_auto.h).
void remove_pressed_sheets(HexMesh& h, const MeshModel* model, const AutoOptions& o, AutoResult& r) {
  RemovalsRefused refused;
  while (r.removal_trials < o.max_removal_trials) {
    const SheetSet sheets = whisker_sheets(h);
    std::vector<std::pair<double, int>> candidates;  // (most pressed hex, id)
    for (const Sheet& sh : sheets.sheets) {
      if (sh.self_intersecting || out_of_bounds(sh.aspect_ratio, o)) continue;
      const double m = most_pressed_hex(h, sh, o);
      if (clearly_above(m, o.max_ar) && !refused.holds(h, sheets, sh)) candidates.emplace_back(m, sh.id);
    }
    const bool kept = removal_trials(
        h, sheets, in_trial_order(std::move(candidates), true), model, o, refused, r,  // the most pressed first
        [&](SheetOperation& op, double pressed, const Sheet& sh) {
          op.pressed_hexes = true;
          op.most_pressed = pressed;
          op.size_ratio = size_ratio_of(h, sh, o);
        },
        [](int id) { return "removing sheet " + std::to_string(id); });
    if (!kept) break;
  }
}

// The removals across a narrowed sweep (sheet_auto.h).
void remove_across_narrowed_parts(HexMesh& h, const MeshModel* model, const AutoOptions& o, AutoResult& r) {
  if (!o.size_ratio_meshes.old_points) return;
  RemovalsRefused refused;
  for (Ref volume : o.narrowed_parts) {
    while (r.removal_trials < o.max_removal_trials) {
      const SweepPart part = find_sweep(h, volume);
      if (!part.sweep) break;
      const double layer_ar = layer_aspect_ratio(h, part);
      if (!out_of_bounds(layer_ar, o)) break;
      const SheetSet sheets = whisker_sheets(h);
      std::vector<std::pair<double, int>> candidates;  // (size ratio across the sweep, id), in id order
      // Why none may be left: the sheets across the sweep that cross
      // themselves, and those that did not contract (the least ratio).
      int crossing = 0, crossing_themselves = 0, not_contracted = 0;
      double least_ratio = std::numeric_limits<double>::infinity();
      for (const Sheet& sh : sheets.sheets) {
        if (refused.holds(h, sheets, sh)) continue;
        double log_sum = 0;
        int across = 0;
        bool along = false, unknown = false;
        for (const SheetHex& x : sh.hexes) {
          if (h.hex_refs[x.hex] != volume) continue;
          if (x.direction == part.hex_direction[x.hex]) {
            along = true;  // a layer of the sweep: removing it is the re-sweep's business
            break;
          }
          const double g = hex_size_ratio(h, x.hex, x.direction, o.size_ratio_meshes);
          if (!(g > 0)) {
            unknown = true;
            break;
          }
          log_sum += std::log(g);
          ++across;
        }
        if (along || unknown || across == 0) continue;
        ++crossing;
        const double ratio = std::exp(log_sum / across);
        if (sh.self_intersecting)
          ++crossing_themselves;
        else if (!contracted(ratio)) {
          ++not_contracted;
          least_ratio = std::min(least_ratio, ratio);
        } else
          candidates.emplace_back(ratio, sh.id);
      }
      if (candidates.empty()) {
        std::string why = "no sheet across the sweep of volume " + std::to_string(volume) + " left to remove (" +
                          std::to_string(crossing) + " cross it, not tried before";
        if (crossing_themselves > 0) why += "; " + std::to_string(crossing_themselves) + " cross themselves";
        if (not_contracted > 0)
          why += "; " + std::to_string(not_contracted) + " did not contract to 1/sqrt(2) or less (size ratio " +
                 std::to_string(least_ratio) + " at the least)";
        r.narrowed_unmended.emplace_back(volume, why + ")");
        break;
      }
      const bool kept = removal_trials(
          h, sheets, in_trial_order(std::move(candidates), false), model, o, refused, r,  // the most contracted first
          [&](SheetOperation& op, double ratio, const Sheet&) {
            op.narrowed_part = volume;
            op.most_pressed = layer_ar;
            op.size_ratio = ratio;
          },
          [&](int id) {
            return "removing sheet " + std::to_string(id) + " across the sweep of volume " + std::to_string(volume);
          });
      if (!kept) break;
    }
  }
}

// The stretched-hexes splits (sheet_auto.h): the mirror of the above.
void split_stretched_sheets(HexMesh& h, const MeshModel* model, const AutoOptions& o, AutoResult& r) {
  // A sheet tried and not kept, by its axis edges (a later split adds edges
  // to the sheets across it, so it is known by any one of its old ones).
  std::set<std::uint64_t> rejected;
  const auto was_rejected = [&](const SheetSet& sheets, const Sheet& sh) {
    for (Index e : sh.axis_edges)
      if (rejected.count(edge_key(sheets.edges.ends[e][0], sheets.edges.ends[e][1]))) return true;
    return false;
  };
  while (r.split_trials < o.max_split_trials) {
    const SheetSet sheets = whisker_sheets(h);
    struct Candidate {
      double most_stretched;
      int id;
      int parts;
    };
    std::vector<Candidate> candidates;  // in id order
    for (const Sheet& sh : sheets.sheets) {
      if (sh.self_intersecting || out_of_bounds(sh.aspect_ratio, o) || was_rejected(sheets, sh)) continue;
      double least = std::numeric_limits<double>::infinity(), log_sum = 0;
      int grown = 0;
      for (const SheetHex& x : sh.hexes) {
        const double ar = hex_aspect_ratio(h, x.hex, x.direction);
        if (!clearly_above(o.min_ar, ar)) continue;
        const double g = o.size_ratio_meshes.old_points ? hex_size_ratio(h, x.hex, x.direction, o.size_ratio_meshes) : 0;
        if (o.size_ratio_meshes.old_points && !(layers_for_size_ratio(g) >= 2)) continue;  // stretched, but it did not grow
        least = std::min(least, ar);
        if (g > 0) log_sum += std::log(g);
        ++grown;
      }
      if (grown == 0) continue;
      // How many times: the stretched hexes' size ratio where the old mesh
      // gives it (their geometric mean), else the most stretched hex's AR.
      const int parts = o.size_ratio_meshes.old_points ? layers_for_size_ratio(std::exp(log_sum / grown)) : split_parts(least, o);
      if (o.max_hexes > 0 && h.hexes.size() + sh.hexes.size() * static_cast<std::size_t>(parts - 1) > o.max_hexes)
        continue;
      candidates.push_back({least, sh.id, parts});
    }
    if (candidates.empty()) break;
    std::size_t best = 0;  // the most stretched, a near tie to the lowest id
    for (std::size_t i = 1; i < candidates.size(); ++i)
      if (clearly_above(candidates[best].most_stretched, candidates[i].most_stretched)) best = i;
    const Candidate c = candidates[best];
    const Sheet& sh = sheets.sheets[c.id];
    ++r.split_trials;
    SheetOperation op;
    op.kind = "split";
    op.stretched_hexes = true;
    op.most_pressed = c.most_stretched;
    op.sheet = c.id;
    op.parts = c.parts;
    op.parts_from_size_ratio = o.size_ratio_meshes.old_points != nullptr;
    op.hexes = sh.hexes.size();
    op.aspect_ratio_before = sh.aspect_ratio;
    op.size_ratio = size_ratio_of(h, sh, o);
    const double sj_before = min_scaled_jacobian(h);
    op.min_scaled_jacobian_before = sj_before;
    op.min_scaled_jacobian_after = sj_before;
    op.sheet_min_scaled_jacobian_before = sheet_min_scaled_jacobian(h, sh);
    op.out_of_bounds_before = hexes_out_of_bounds(h, o.min_ar, o.max_ar);
    HexMesh trial = h;
    const SplitResult x = split_sheet(trial, sheets, c.id, c.parts, model);
    op.refusal = x.refusal;
    op.reason = x.reason;
    op.aspect_ratio_after = x.aspect_ratio_after;
    if (x.refusal == Refusal::None) {
      if (o.smooth) o.smooth(trial, x.changed_hexes);
      op.out_of_bounds_after = hexes_out_of_bounds(trial, o.min_ar, o.max_ar);
      const double sj_after = min_scaled_jacobian(trial);
      // Fewer hexes out of bounds, counted (a split adds hexes within them).
      if (op.out_of_bounds_after < op.out_of_bounds_before && at_least(sj_after, sj_before)) {
        op.min_scaled_jacobian_after = sj_after;
        op.sheet_min_scaled_jacobian_after = min_scaled_jacobian(trial, x.changed_hexes);
      } else {
        op.refusal = Refusal::NoGain;
        op.reason = "splitting sheet " + std::to_string(c.id) + " into " + std::to_string(c.parts) +
                    " and smoothing leaves " + std::to_string(op.out_of_bounds_after) + " hexes out of bounds (" +
                    std::to_string(op.out_of_bounds_before) + " before) and a min scaled Jacobian of " +
                    std::to_string(sj_after) + " (" + std::to_string(sj_before) + " before)";
      }
    }
    if (op.refusal == Refusal::None)
      h = std::move(trial);
    else
      for (Index e : sh.axis_edges) rejected.insert(edge_key(sheets.edges.ends[e][0], sheets.edges.ends[e][1]));
    r.operations.push_back(std::move(op));
  }
}

}  // namespace

double sheet_min_scaled_jacobian(const HexMesh& h, const Sheet& s) {
  std::vector<std::uint8_t> in(h.hexes.size(), 0);
  for (const SheetHex& x : s.hexes) in[x.hex] = 1;
  return min_scaled_jacobian(h, in);
}

int split_parts(double ar, const AutoOptions& o) {
  // A sheet of flat hexes (AR 0) or one past 64 parts is cut into 64.
  constexpr int kMostParts = 64;
  if (!(ar * kMostParts > 1)) return kMostParts;
  const double q = 1.0 / ar;
  int k = static_cast<int>(std::floor(q));
  if (at_least(q - k, 0.5)) ++k;  // a half rounds up, within the tolerance
  k = std::max(2, k);
  while (k > 2 && clearly_above(k * ar, o.max_ar)) --k;
  return k;
}

int split_parts(double ar, double size_ratio, const AutoOptions& o) {
  int k = layers_for_size_ratio(size_ratio);
  if (k < 2) return split_parts(ar, o);
  while (k > 2 && clearly_above(k * ar, o.max_ar)) --k;
  return k;
}

std::vector<std::uint8_t> changed_hexes(const HexMesh& h, const std::vector<double>& input_points) {
  std::vector<std::uint8_t> moved(h.node_count(), 1);
  for (Index n = 0; n < h.input_nodes; ++n)
    moved[n] = std::memcmp(h.points[n].data(), input_points.data() + 3 * static_cast<std::size_t>(n),
                           3 * sizeof(double)) != 0;
  std::vector<std::uint8_t> changed(h.hexes.size(), 0);
  for (std::size_t e = 0; e < h.hexes.size(); ++e) {
    bool c = h.hex_source[e] == kNoIndex;
    for (Index n : h.hexes[e]) c = c || moved[n];
    changed[e] = c;
  }
  return changed;
}

AutoResult auto_sheets(HexMesh& h, const MeshModel* model, const AutoOptions& o) {
  AutoResult r;
  // The trials run only where the sheet rule has work: a mesh whose sheets
  // all lie within the bounds (an unchanged model's) is left as it is.
  const SheetSet first = whisker_sheets(h);
  const bool work = std::any_of(first.sheets.begin(), first.sheets.end(),
                                [&](const Sheet& sh) { return out_of_bounds(sh.aspect_ratio, o); });
  remove_across_narrowed_parts(h, model, o, r);
  if (o.stop_when_a_narrowed_part_is_unmended)
    for (const auto& [volume, why] : r.narrowed_unmended)
      if (std::none_of(r.operations.begin(), r.operations.end(), [v = volume](const SheetOperation& x) {
            return x.narrowed_part == v && x.refusal == Refusal::None;
          }))
        return r;
  if (work) remove_pressed_sheets(h, model, o, r);
  std::set<std::vector<std::uint64_t>> refused;
  int applied = 0;
  std::set<std::vector<std::uint64_t>> too_big;  // sheets whose split would pass max_hexes
  while (applied < o.max_operations) {
    const SheetSet sheets = whisker_sheets(h);
    const Sheet* pick = nullptr;
    double worst = 0;
    for (const Sheet& sh : sheets.sheets) {
      if (!out_of_bounds(sh.aspect_ratio, o) || refused.count(signature(sheets, sh))) continue;
      const double badness = std::fabs(std::log(sh.aspect_ratio));
      if (!pick || clearly_above(badness, worst)) {  // a near tie keeps the lower id
        pick = &sh;
        worst = badness;
      }
    }
    if (!pick) break;
    const double size_ratio = size_ratio_of(h, *pick, o);
    const bool split = clearly_above(o.min_ar, pick->aspect_ratio);
    const int parts = split ? split_parts(pick->aspect_ratio, size_ratio, o) : 0;
    if (split && o.max_hexes > 0 &&
        h.hexes.size() + pick->hexes.size() * static_cast<std::size_t>(parts - 1) > o.max_hexes) {
      // Left as it is (reported with the sheets out of bounds); smaller ones may still fit.
      too_big.insert(signature(sheets, *pick));
      refused.insert(signature(sheets, *pick));
      continue;
    }
    SheetOperation op;
    op.sheet = pick->id;
    op.hexes = pick->hexes.size();
    op.aspect_ratio_before = pick->aspect_ratio;
    op.size_ratio = size_ratio;
    op.min_scaled_jacobian_before = min_scaled_jacobian(h);
    op.sheet_min_scaled_jacobian_before = sheet_min_scaled_jacobian(h, *pick);
    if (!split) {
      op.kind = "remove";
      if (size_ratio > 0 && !contracted(size_ratio)) {
        // Pressed by its hexes growing across its axis (a stretch), not by a
        // contraction along it: a removal would coarsen what grew.
        op.refusal = Refusal::NotContracted;
        op.reason = "sheet " + std::to_string(pick->id) + " is pressed (AR " + std::to_string(pick->aspect_ratio) +
                    ") but did not contract along its axis (size ratio " + std::to_string(size_ratio) +
                    ", a removal needs 1/sqrt(2) or less): its hexes grew across it";
      } else {
        const RemovalResult x = remove_sheet(h, sheets, pick->id, model);
        op.refusal = x.refusal;
        op.reason = x.reason;
        if (x.refusal == Refusal::None) op.sheet_min_scaled_jacobian_after = min_scaled_jacobian(h, x.changed_hexes);
      }
    } else {
      op.kind = "split";
      op.parts = parts;
      op.parts_from_size_ratio = layers_for_size_ratio(size_ratio) >= 2;
      const SplitResult x = split_sheet(h, sheets, pick->id, op.parts, model);
      op.refusal = x.refusal;
      op.reason = x.reason;
      op.aspect_ratio_after = x.aspect_ratio_after;
      if (x.refusal == Refusal::None) op.sheet_min_scaled_jacobian_after = min_scaled_jacobian(h, x.changed_hexes);
    }
    op.min_scaled_jacobian_after = min_scaled_jacobian(h);
    if (op.refusal != Refusal::None)
      refused.insert(signature(sheets, *pick));
    else
      ++applied;
    r.operations.push_back(std::move(op));
  }
  if (work) split_stretched_sheets(h, model, o, r);
  const SheetSet final_sheets = whisker_sheets(h);
  for (const Sheet& sh : final_sheets.sheets) {
    if (!out_of_bounds(sh.aspect_ratio, o)) continue;
    SheetLeft left{sh.id, sh.aspect_ratio, sh.hexes.size(), ""};
    for (auto it = r.operations.rbegin(); it != r.operations.rend(); ++it)
      if (it->refusal != Refusal::None && refused.count(signature(final_sheets, sh)) &&
          std::fabs(it->aspect_ratio_before - sh.aspect_ratio) < 1e-12 && it->hexes == sh.hexes.size()) {
        left.why = it->reason;
        break;
      }
    if (left.why.empty())
      left.why = too_big.count(signature(final_sheets, sh))
                     ? "a split would take the mesh past " + std::to_string(o.max_hexes) +
                                   " hexes (--max-growth: splits that make the sheets across them thinner cascade)"
                 : applied >= o.max_operations ? "the operation budget was spent"
                                               : "no operation was tried on it";
    r.left.push_back(std::move(left));
  }
  return r;
}

}  // namespace pam::hex
