#include "hex/sheet_requests.h"

#include <algorithm>
#include <stdexcept>

#include "hex/hex_validity.h"
#include "hex/sheet_removal.h"
#include "hex/sheet_split.h"

namespace pam::hex {

bool parse_id_count(const std::string& text, int& id, int& count, int default_count, int min_count, int max_count) {
  const std::size_t colon = text.find(':');
  try {
    std::size_t used = 0;
    id = std::stoi(text.substr(0, colon), &used);
    if (used != (colon == std::string::npos ? text.size() : colon)) return false;
    count = default_count;
    if (colon != std::string::npos) {
      count = std::stoi(text.substr(colon + 1), &used);
      if (used != text.size() - colon - 1) return false;
    }
  } catch (const std::exception&) {
    return false;
  }
  return count >= min_count && count <= max_count;
}

int first_missing_sheet(const SheetSet& input_sheets, const std::vector<SheetRequest>& requests) {
  for (const SheetRequest& r : requests)
    if (r.sheet < 0 || r.sheet >= static_cast<int>(input_sheets.sheets.size())) return r.sheet;
  return -1;
}

std::vector<SheetOperation> apply_requests(HexMesh& h, const SheetSet& input_sheets,
                                           const std::vector<SheetRequest>& requests, const MeshModel* model) {
  std::vector<SheetRequest> order;
  for (const SheetRequest& r : requests)
    if (r.parts == 0) order.push_back(r);
  for (const SheetRequest& r : requests)
    if (r.parts != 0) order.push_back(r);
  std::vector<std::array<Index, 2>> held;  // one input axis edge per request
  for (const SheetRequest& r : order) held.push_back(input_sheets.edges.ends[input_sheets.sheets[r.sheet].axis_edges[0]]);

  std::vector<SheetOperation> ops;
  std::vector<int> done;  // input ids already removed or split
  for (std::size_t i = 0; i < order.size(); ++i) {
    const SheetRequest& r = order[i];
    const SheetSet sheets = whisker_sheets(h);
    SheetOperation op;
    op.kind = r.parts == 0 ? "remove" : "split";
    op.sheet = r.sheet;
    op.parts = r.parts;
    op.hexes = input_sheets.sheets[r.sheet].hexes.size();
    op.aspect_ratio_before = input_sheets.sheets[r.sheet].aspect_ratio;
    op.min_scaled_jacobian_before = op.min_scaled_jacobian_after = min_scaled_jacobian(h);
    const Index edge = sheets.edges.find(h.representative(held[i][0]), h.representative(held[i][1]));
    int current = -1;
    if (edge != kNoIndex && std::find(done.begin(), done.end(), r.sheet) == done.end())
      for (const Sheet& s : sheets.sheets)
        if (std::binary_search(s.axis_edges.begin(), s.axis_edges.end(), edge)) current = s.id;
    if (current < 0) {
      op.refusal = Refusal::NoSuchSheet;
      op.reason = "sheet " + std::to_string(r.sheet) + " was already removed or split by an earlier operation";
      ops.push_back(op);
      continue;
    }
    op.hexes = sheets.sheets[current].hexes.size();
    op.aspect_ratio_before = sheets.sheets[current].aspect_ratio;
    op.sheet_min_scaled_jacobian_before = sheet_min_scaled_jacobian(h, sheets.sheets[current]);
    if (r.parts == 0) {
      const RemovalResult x = remove_sheet(h, sheets, current, model);
      op.refusal = x.refusal;
      op.reason = x.reason;
      if (x.refusal == Refusal::None) op.sheet_min_scaled_jacobian_after = min_scaled_jacobian(h, x.changed_hexes);
    } else {
      const SplitResult x = split_sheet(h, sheets, current, r.parts, model);
      op.refusal = x.refusal;
      op.reason = x.reason;
      op.aspect_ratio_after = x.aspect_ratio_after;
      if (x.refusal == Refusal::None) op.sheet_min_scaled_jacobian_after = min_scaled_jacobian(h, x.changed_hexes);
    }
    if (op.refusal != Refusal::None && current != r.sheet)
      op.reason += " (the input's sheet " + std::to_string(r.sheet) + " is sheet " + std::to_string(current) +
                   " of the mesh the earlier operations left)";
    if (op.refusal == Refusal::None) done.push_back(r.sheet);
    op.min_scaled_jacobian_after = min_scaled_jacobian(h);
    ops.push_back(op);
  }
  return ops;
}

}  // namespace pam::hex
