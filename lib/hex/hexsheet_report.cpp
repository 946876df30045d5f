#include "hex/hexsheet_report.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "hex/hex_validity.h"
#include "model/design_model.h"
#include "quality/hex_quad_metrics.h"

namespace pam::hex {
namespace {

using Json = nlohmann::ordered_json;

Json figures_json(const HexMeshFigures& f) {
  Json j;
  j["nodes"] = f.nodes;
  j["hexahedra"] = f.hexes;
  j["sheets"] = f.sheets;
  j["min_scaled_jacobian"] = f.min_scaled_jacobian;
  j["max_edge_ratio"] = f.max_edge_ratio;
  j["min_sheet_aspect_ratio"] = f.min_aspect_ratio;
  j["max_sheet_aspect_ratio"] = f.max_aspect_ratio;
  return j;
}

}  // namespace

HexMeshFigures hex_mesh_figures(const HexMesh& h, const SheetSet& sheets) {
  HexMeshFigures f;
  f.nodes = static_cast<std::size_t>(std::count(h.alive.begin(), h.alive.end(), 1));
  f.hexes = h.hexes.size();
  f.sheets = sheets.sheets.size();
  f.min_scaled_jacobian = min_scaled_jacobian(h);
  for (const auto& hex : h.hexes) {
    const double* p[8];
    for (int i = 0; i < 8; ++i) p[i] = h.points[hex[i]].data();
    f.max_edge_ratio = std::max(f.max_edge_ratio, hex_metrics(p).edge_ratio);
  }
  f.min_aspect_ratio = std::numeric_limits<double>::infinity();
  for (const Sheet& s : sheets.sheets) {
    f.min_aspect_ratio = std::min(f.min_aspect_ratio, s.aspect_ratio);
    f.max_aspect_ratio = std::max(f.max_aspect_ratio, s.aspect_ratio);
  }
  if (sheets.sheets.empty()) f.min_aspect_ratio = 0;
  return f;
}

Json sheet_json(const Sheet& s) {
  Json j;
  j["id"] = s.id;
  j["hexahedra"] = s.hexes.size();
  j["axis_edges"] = s.axis_edges.size();
  j["aspect_ratio"] = s.aspect_ratio;
  j["self_intersecting"] = s.self_intersecting;
  Json entities = Json::array();
  for (const NodeEntity& e : s.entities)
    entities.push_back(entity_name(EntityKey{e.dim, e.id}));
  j["entities"] = entities;
  return j;
}

void add_sheet_arrays(Mesh& m, const SheetSet& sheets) {
  const std::size_t offset = m.cell_offset(ElementType::Hexahedron);
  for (int d = 0; d < 3; ++d) {
    DataArray a;
    a.name = std::string("hexsheet:sheet_") + static_cast<char>('a' + d);
    a.integer = true;
    a.values.assign(m.element_count(), -1.0);
    for (std::size_t e = 0; e < sheets.sheet_of_hex.size(); ++e) a.values[offset + e] = sheets.sheet_of_hex[e][d];
    m.set_cell_data(std::move(a));
  }
}

std::string sheet_line(const Sheet& s) {
  char ar[32];
  std::snprintf(ar, sizeof ar, "%.4g", s.aspect_ratio);
  std::string line = "  " + std::to_string(s.id) + "\t" + std::to_string(s.hexes.size()) + "\t" + ar + "\t";
  int shown = 0;
  for (const NodeEntity& e : s.entities)
    if (e.dim == 2 && shown++ < 6) line += "face " + std::to_string(e.id) + " ";
  return line;
}

Json sweep_part_json(const SweepPart& p) {
  Json j;
  j["volume"] = p.volume;
  j["sweep"] = p.sweep;
  j["hexahedra"] = p.hexes.size();
  if (!p.sweep) {
    j["reason"] = p.reason;
    return j;
  }
  j["layers"] = p.layers;
  j["columns"] = p.columns.size();
  j["source_faces"] = p.source_faces;
  j["target_faces"] = p.target_faces;
  j["linking_faces"] = p.linking_faces;
  j["source_neighbours"] = p.source_neighbours;
  j["target_neighbours"] = p.target_neighbours;
  j["linking_neighbours"] = p.linking_neighbours;
  j["length"] = p.length;
  j["layer_thickness"] = p.layer_thickness();
  j["source_edge_length"] = p.source_edge_length;
  j["distribution"] = p.distribution;
  return j;
}

Json hexsheet_report(const HexsheetReportInput& in) {
  Json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "hexsheet";
  j["mode"] = in.mode;
  j["input"] = in.input;
  j["output"] = in.output;
  j["status"] = in.status;
  j["exit_code"] = in.exit_code;
  j["model"] = in.model;
  if (in.bounds) j["bounds"] = {{"max_aspect_ratio", in.bounds->max_ar}, {"min_aspect_ratio", in.bounds->min_ar}};
  j["before"] = figures_json(in.before);
  j["after"] = figures_json(in.after);
  j["hexahedra_kept"] = in.hexes_kept;
  j["rounds"] = in.rounds;
  Json ops = Json::array();
  if (in.operations)
    for (const SheetOperation& o : *in.operations) {
      Json x;
      x["operation"] = o.kind;
      x["sheet"] = o.sheet;
      if (o.kind == "split") x["parts"] = o.parts;
      x["hexahedra"] = o.hexes;
      x["applied"] = o.refusal == Refusal::None;
      if (o.refusal != Refusal::None) {
        x["refusal"] = refusal_name(o.refusal);
        x["reason"] = o.reason;
      }
      if (in.mode == "auto")
        x["criterion"] = o.narrowed_part != 0 ? "narrowed_sweep"
                         : o.pressed_hexes    ? "pressed_hexes"
                         : o.stretched_hexes  ? "stretched_hexes"
                                              : "sheet_aspect_ratio";
      if (o.narrowed_part != 0) {
        x["part"] = o.narrowed_part;
        x["part_layer_aspect_ratio"] = o.most_pressed;
        x["hexahedra_out_of_bounds_before"] = o.out_of_bounds_before;
        if (o.refusal == Refusal::None || o.refusal == Refusal::NoGain)
          x["hexahedra_out_of_bounds_after"] = o.out_of_bounds_after;
      }
      if (o.pressed_hexes) {
        x["most_pressed_hex_aspect_ratio"] = o.most_pressed;
        x["hexahedra_out_of_bounds_before"] = o.out_of_bounds_before;
        if (o.refusal == Refusal::None || o.refusal == Refusal::NoGain)
          x["hexahedra_out_of_bounds_after"] = o.out_of_bounds_after;
      }
      if (o.stretched_hexes) {
        x["most_stretched_hex_aspect_ratio"] = o.most_pressed;
        x["hexahedra_out_of_bounds_before"] = o.out_of_bounds_before;
        if (o.refusal == Refusal::None || o.refusal == Refusal::NoGain)
          x["hexahedra_out_of_bounds_after"] = o.out_of_bounds_after;
      }
      x["aspect_ratio_before"] = o.aspect_ratio_before;
      if (o.size_ratio > 0) x["size_ratio"] = o.size_ratio;
      if (o.kind == "split" && in.mode == "auto") x["parts_from"] = o.parts_from_size_ratio ? "size_ratio" : "aspect_ratio";
      if (o.kind == "split" && o.refusal == Refusal::None) x["aspect_ratio_after"] = o.aspect_ratio_after;
      x["min_scaled_jacobian_before"] = o.min_scaled_jacobian_before;
      x["min_scaled_jacobian_after"] = o.min_scaled_jacobian_after;
      x["sheet_min_scaled_jacobian_before"] = o.sheet_min_scaled_jacobian_before;
      if (o.refusal == Refusal::None) x["changed_min_scaled_jacobian_after"] = o.sheet_min_scaled_jacobian_after;
      ops.push_back(x);
    }
  j["operations"] = ops;
  Json left = Json::array();
  if (in.left)
    for (const SheetLeft& l : *in.left)
      left.push_back({{"sheet", l.sheet}, {"aspect_ratio", l.aspect_ratio}, {"hexahedra", l.hexes}, {"why", l.why}});
  j["out_of_bounds"] = left;
  if (in.smoothing)
    j["smoothing"] = {{"hexahedra_selected", in.smoothing->hexes_selected},
                      {"nodes_moved", in.smoothing->nodes_moved},
                      {"inverted_after", in.smoothing->inverted_after}};
  else
    j["smoothing"] = nullptr;
  Json sheets = Json::array();
  if (in.sheets)
    for (const Sheet& s : in.sheets->sheets) sheets.push_back(sheet_json(s));
  j["sheets"] = sheets;
  Json parts = Json::array();
  if (in.parts)
    for (const SweepPart& p : *in.parts) parts.push_back(sweep_part_json(p));
  j["parts"] = parts;
  Json resweeps = Json::array();
  if (in.resweeps)
    for (const PartResweep& p : *in.resweeps) {
      const ResweepResult& r = p.result;
      Json x;
      x["volume"] = r.volume;
      x["criterion"] = p.criterion;
      x["sweep"] = p.part.sweep;
      x["tried"] = p.tried;
      x["applied"] = r.applied;
      if (!r.applied) x["reason"] = r.reason;
      if (p.part.sweep) {
        x["layer_aspect_ratio"] = p.layer_aspect_ratio;
        x["length"] = r.length;
        x["layer_thickness"] = p.layer_thickness;
        x["layers_before"] = r.layers_before;
        x["layers_after"] = r.layers_after;
        if (p.old_length > 0) x["old_length"] = p.old_length;
        x["narrowed"] = p.narrowed;
        if (!p.sheet_edits_first.empty()) x["sheet_edits_first"] = p.sheet_edits_first;
      }
      if (r.applied) {
        x["hexahedra_removed"] = r.hexes_removed;
        x["hexahedra_added"] = r.hexes_added;
        x["nodes_removed"] = r.nodes_removed;
        x["nodes_added"] = r.nodes_added;
        x["min_scaled_jacobian_before"] = r.min_scaled_jacobian_before;
        x["min_scaled_jacobian_after"] = r.min_scaled_jacobian_after;
      }
      resweeps.push_back(x);
    }
  j["resweeps"] = resweeps;
  return j;
}

}  // namespace pam::hex
