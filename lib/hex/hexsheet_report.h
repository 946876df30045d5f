#pragma once
// hexsheet's JSON report (pam.report/1, schemas/hexsheet-report.schema.json):
// the mesh before and after, every sheet of the output with its size, AR
// and touched entities, the operations in order (applied or refused, with
// AR and the mesh's min scaled Jacobian before and after each), the sheets
// left out of bounds and why, and the smoothing after; the mesh's volumes
// as sweeps (or why not) and the re-sweeps made or refused (§5.2.1).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/sheet_auto.h"
#include "hex/sweep_auto.h"
#include "hex/sweep_detection.h"
#include "hex/whisker_sheets.h"

namespace pam::hex {

// Figures of one state of the mesh.
struct HexMeshFigures {
  std::size_t nodes = 0, hexes = 0, sheets = 0;
  double min_scaled_jacobian = 0;
  double max_edge_ratio = 0;
  double min_aspect_ratio = 0, max_aspect_ratio = 0;  // over the sheets
};
HexMeshFigures hex_mesh_figures(const HexMesh& h, const SheetSet& sheets);

// The last smoothing's region and inverted hexes; nodes moved summed over
// the rounds.
struct SmoothingFigures {
  std::size_t hexes_selected = 0, nodes_moved = 0, inverted_after = 0;
};

struct HexsheetReportInput {
  std::string mode;  // "list", "edit" or "auto"
  std::string input, output, model;
  std::string status;
  int exit_code = 0;
  std::optional<AutoOptions> bounds;  // --auto's
  HexMeshFigures before, after;
  std::size_t hexes_kept = 0;  // output hexes that are input hexes, nodes and all
  const SheetSet* sheets = nullptr;  // of the output
  const std::vector<SheetOperation>* operations = nullptr;
  const std::vector<SheetLeft>* left = nullptr;
  std::optional<SmoothingFigures> smoothing;
  int rounds = 0;  // of edits and smoothing (--auto); 1 for --remove/--split, 0 for --list
  const std::vector<SweepPart>* parts = nullptr;       // the input's volumes as sweeps, or why not
  const std::vector<PartResweep>* resweeps = nullptr;  // --resweep's, or --auto's
};

// One volume as a sweep (or why it is not one), as the report gives it.
nlohmann::ordered_json sweep_part_json(const SweepPart& p);

nlohmann::ordered_json hexsheet_report(const HexsheetReportInput& in);

// The per-hex sheet ids of `m` (to_mesh of the mesh `sheets` are of) as
// cell data, one array per local direction of the hex (hexsheet:sheet_a,
// _b, _c; -1 on the quads and edges), to look at the sheets in ParaView.
void add_sheet_arrays(Mesh& m, const SheetSet& sheets);

// One line of --list's table: id, hexes, AR, the first six faces touched.
std::string sheet_line(const Sheet& s);

// One sheet as the report and the listing give it.
nlohmann::ordered_json sheet_json(const Sheet& s);

}  // namespace pam::hex
