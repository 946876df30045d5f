#include "hex/sheet_auto.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "hex/hex_validity.h"
#include "hex/sheet_aspect_ratio.h"
#include "hex/sheet_split.h"
#include "hex/whisker_sheets.h"

namespace pam::hex {
namespace {

bool out_of_bounds(double ar, const AutoOptions& o) { return ar > o.max_ar || ar < o.min_ar; }

// What identifies a sheet across operations that do not touch it: its
// axis edges by their end nodes (node ids are stable while editing).
std::vector<std::uint64_t> signature(const SheetSet& s, const Sheet& sh) {
  std::vector<std::uint64_t> k;
  for (Index e : sh.axis_edges) k.push_back(edge_key(s.edges.ends[e][0], s.edges.ends[e][1]));
  return k;
}

// The largest AR along its axis over the hexes of s.
double most_pressed_hex(const HexMesh& h, const Sheet& s) {
  double m = 0;
  for (const SheetHex& x : s.hexes) m = std::max(m, hex_aspect_ratio(h, x.hex, x.direction));
  return m;
}

// The pressed-hexes removals (sheet_auto.h).
void remove_pressed_sheets(HexMesh& h, const MeshModel* model, const AutoOptions& o, AutoResult& r) {
  // A sheet tried and not kept stays so for the call: held by its axis
  // edges' ends, followed through later merges (node ids are stable), so a
  // removal elsewhere that renames its edges does not bring it back.
  std::vector<std::array<Index, 2>> rejected_edges;
  const auto was_rejected = [&](const SheetSet& sheets, const Sheet& sh) {
    std::set<std::uint64_t> mine;
    for (Index e : sh.axis_edges) mine.insert(edge_key(sheets.edges.ends[e][0], sheets.edges.ends[e][1]));
    for (const auto& x : rejected_edges)
      if (mine.count(edge_key(h.representative(x[0]), h.representative(x[1])))) return true;
    return false;
  };
  {
    // Only where the sheet rule has work: a mesh whose sheets all lie within
    // the bounds (an unchanged model's) is left as it is.
    const SheetSet sheets = whisker_sheets(h);
    if (std::none_of(sheets.sheets.begin(), sheets.sheets.end(),
                     [&](const Sheet& sh) { return out_of_bounds(sh.aspect_ratio, o); }))
      return;
  }
  while (r.removal_trials < o.max_removal_trials) {
    const SheetSet sheets = whisker_sheets(h);
    std::vector<std::pair<double, int>> candidates;  // (most pressed hex, id)
    for (const Sheet& sh : sheets.sheets) {
      if (sh.self_intersecting || out_of_bounds(sh.aspect_ratio, o)) continue;
      const double m = most_pressed_hex(h, sh);
      if (m > o.max_ar && !was_rejected(sheets, sh)) candidates.emplace_back(m, sh.id);
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
    const std::size_t out_before = hexes_out_of_bounds(h, o.min_ar, o.max_ar);
    const double sj_before = min_scaled_jacobian(h);
    bool kept = false;
    for (const auto& [pressed, id] : candidates) {
      if (r.removal_trials >= o.max_removal_trials) break;
      ++r.removal_trials;
      const Sheet& sh = sheets.sheets[id];
      SheetOperation op;
      op.kind = "remove";
      op.pressed_hexes = true;
      op.most_pressed = pressed;
      op.sheet = id;
      op.hexes = sh.hexes.size();
      op.aspect_ratio_before = sh.aspect_ratio;
      op.min_scaled_jacobian_before = sj_before;
      op.sheet_min_scaled_jacobian_before = sheet_min_scaled_jacobian(h, sh);
      op.out_of_bounds_before = out_before;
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
        if (fewer && sj_after >= sj_before) {
          op.min_scaled_jacobian_after = sj_after;
          op.sheet_min_scaled_jacobian_after = min_scaled_jacobian(trial, x.changed_hexes);
        } else {
          op.refusal = Refusal::NoGain;
          op.reason = "removing sheet " + std::to_string(id) + " and smoothing leaves " +
                      std::to_string(op.out_of_bounds_after) + " of " + std::to_string(trial.hexes.size()) +
                      " hexes out of bounds (" + std::to_string(out_before) + " of " +
                      std::to_string(h.hexes.size()) + " before) and a min scaled Jacobian of " +
                      std::to_string(sj_after) + " (" + std::to_string(sj_before) + " before)";
        }
      }
      if (op.refusal == Refusal::None) {
        h = std::move(trial);
        kept = true;
        r.operations.push_back(std::move(op));
        break;
      }
      for (Index e : sh.axis_edges) rejected_edges.push_back(sheets.edges.ends[e]);
      r.operations.push_back(std::move(op));
    }
    if (!kept) break;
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
  int k = std::max(2, static_cast<int>(std::lround(1.0 / ar)));
  while (k > 2 && k * ar > o.max_ar) --k;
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
  remove_pressed_sheets(h, model, o, r);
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
      if (!pick || badness > worst) {
        pick = &sh;
        worst = badness;
      }
    }
    if (!pick) break;
    if (pick->aspect_ratio < o.min_ar && o.max_hexes > 0 &&
        h.hexes.size() + pick->hexes.size() * static_cast<std::size_t>(split_parts(pick->aspect_ratio, o) - 1) >
            o.max_hexes) {
      // Left as it is (reported with the sheets out of bounds); smaller ones may still fit.
      too_big.insert(signature(sheets, *pick));
      refused.insert(signature(sheets, *pick));
      continue;
    }
    SheetOperation op;
    op.sheet = pick->id;
    op.hexes = pick->hexes.size();
    op.aspect_ratio_before = pick->aspect_ratio;
    op.min_scaled_jacobian_before = min_scaled_jacobian(h);
    op.sheet_min_scaled_jacobian_before = sheet_min_scaled_jacobian(h, *pick);
    if (pick->aspect_ratio > o.max_ar) {
      op.kind = "remove";
      const RemovalResult x = remove_sheet(h, sheets, pick->id, model);
      op.refusal = x.refusal;
      op.reason = x.reason;
      if (x.refusal == Refusal::None) op.sheet_min_scaled_jacobian_after = min_scaled_jacobian(h, x.changed_hexes);
    } else {
      op.kind = "split";
      op.parts = split_parts(pick->aspect_ratio, o);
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
