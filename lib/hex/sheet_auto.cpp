#include "hex/sheet_auto.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "hex/hex_validity.h"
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
  std::set<std::vector<std::uint64_t>> refused;
  int applied = 0;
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
      left.why = applied >= o.max_operations ? "the operation budget was spent" : "no operation was tried on it";
    r.left.push_back(std::move(left));
  }
  return r;
}

}  // namespace pam::hex
