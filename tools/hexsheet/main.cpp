// hexsheet: whisker sheets of a hex mesh listed, removed, split (paper
// §5.2.2; ARCHITECTURE §3, §4).

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/model_loading.h"
#include "common/number_text.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/output_set.h"
#include "hex/hex_lineage.h"
#include "hex/hex_mesh.h"
#include "hex/hexsheet_report.h"
#include "hex/narrowed_sweeps.h"
#include "hex/sheet_auto.h"
#include "hex/sheet_requests.h"
#include "hex/sheet_rounds.h"
#include "hex/sweep_auto.h"
#include "hex/sweep_detection.h"
#include "hex/whisker_sheets.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"
#include "smooth/smooth_run.h"

int main(int argc, char** argv) {
  CLI::App app{"hexsheet: the whisker sheets of a hexahedral mesh, listed, removed or split (paper §5.2.2).\n"
               "  hexsheet -i MESH [--model MODEL [--vt VT.json]] -o OUT [--list] [--remove ID]... [--split ID[:K]]...\n"
               "           [--old-mesh OLD] [--unsmoothed COPY] [--auto [--no-resweep] [--no-size-ratio] [--max-ar A] [--min-ar a] [--removal-trials T] [--split-trials S] [--max-growth G] [--max-rounds N]] [--no-smooth] [--smooth-layers L] [--lineage FILE] [--json REPORT|-]\n"
               "A sheet is the layer of hexes dual to a class of topologically parallel edges; its aspect ratio is\n"
               "the paper's equation (3), averaged over its hexes (1 for cubes; large: pressed across its axis;\n"
               "small: stretched along it). Ids are the input's sheets, numbered by their first edge.\n"
               "--remove collapses a layer (refused, with the reason, when the result would not be valid);\n"
               "--split cuts each hex of a layer into K (2 by default) across its axis. Removals run first.\n"
               "--auto, where some sheet is out of [a, A], first tries removing sheets within [a, A] on average\n"
               "but with hexes pressed past A (the cone's layers where it narrows; kept when, smoothed, fewer hexes\n"
               "are out of [a, A] and the min scaled Jacobian is not lower; at most T tries), then removes sheets\n"
               "above A and splits sheets below a (to at most G times the input's hexes) until all are within\n"
               "[a, A] or no valid operation is left (then, with S > 0, tries splitting sheets within [a, A] with\n"
               "hexes stretched below a), then smooths; it runs again (up to N rounds) while the\n"
               "smoothing left sheets out of bounds. After any edit the changed hexes (and L rings) are smoothed.\n"
               "With --old-mesh the size ratio of the change decides (now, or in --unsmoothed, over the old mesh,\n"
               "along a sheet's axis): a sheet or hex counts as pressed for a removal only where it contracted to\n"
               "1/sqrt(2) or less, and a split's K is the ratio's nearest integer in log where that is 2 or more.\n"
               "The output is compacted (nodes renumbered densely); --lineage says where each went. A .vtk\n"
               "output carries the cell arrays hexsheet:sheet_a/_b/_c, each hex's three sheet ids.\n"
               "--resweep re-meshes a sweepable part (the hexes of one volume ref, paper §5.2.1): its inner layers go\n"
               "and its source face mesh is swept again to its target with LAYERS layers (default: its length over\n"
               "its layer thickness in --old-mesh, the mesh it was copied from, scaled as its source face's edges\n"
               "were; else over its source face's edge length), conforming to the rest, which is left as it was\n"
               "(no smoothing); refused, with the reason,\n"
               "when the part is not a sweep. --auto first re-sweeps each part whose layers, as a whole, are out of\n"
               "[a, A] (the mean AR along its sweep; not with --no-resweep), then edits the sheets of the rest.\n"
               "With --old-mesh, a part whose length along its sweep still holds its layers at the old thickness\n"
               "(its cross-section changed, not its length) is left to the sheet edits first: sheets across its\n"
               "sweep that contracted to 1/sqrt(2) or less are removed (each tried, smoothed, kept when better)\n"
               "while it is out of bounds; where they cannot mend it, it is re-swept after all.\n"
               "Exit 0: done; 1: an operation refused, or sheets left out of bounds (output written, valid);\n"
               "3: bad input (a mesh with tets, a sheet id the mesh does not have)."};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o);
  std::string vt_path, lineage_path;
  bool list = false, automatic = false, no_smooth = false, no_resweep = false, no_size_ratio = false;
  std::vector<int> removes;
  std::vector<std::string> splits, resweeps_asked;
  std::string old_mesh_path, unsmoothed_path;
  pam::hex::AutoOptions bounds;
  int smooth_layers = 1, max_rounds = 4;
  double max_growth = 4;
  app.add_option("--vt", vt_path, "mesh model (virtual topology) over --model, a .vt.json");
  app.add_flag("--list", list, "list every sheet (size, AR, touched entities) on stderr and in the report");
  app.add_option("--remove", removes, "remove sheet ID (an input sheet id); repeatable")->allow_extra_args(false);
  app.add_option("--split", splits, "split sheet ID into K layers (default 2); repeatable")->allow_extra_args(false);
  app.add_option("--resweep", resweeps_asked, "re-sweep the part of volume VOLUME (a hex ref) with LAYERS layers; repeatable")
      ->allow_extra_args(false);
  app.add_option("--old-mesh", old_mesh_path,
                 "the mesh the input was copied from (same nodes and hexes): the old layer thickness for --resweep "
                 "and --auto's re-sweeps");
  app.add_option("--unsmoothed", unsmoothed_path,
                 "the input before its smoothing (same nodes and hexes): a re-swept part's source and target faces "
                 "start from it, so the rest is the copy's");
  app.add_flag("--auto", automatic, "remove sheets above --max-ar, split sheets below --min-ar");
  app.add_option("--max-ar", bounds.max_ar, "A: with --auto, a sheet above it is pressed and removed")
      ->check(pam::cli::number_above(1.0))
      ->capture_default_str();
  app.add_option("--min-ar", bounds.min_ar, "a: with --auto, a sheet below it is stretched and split")
      ->check(pam::cli::number_in(1e-6, 1.0))
      ->capture_default_str();
  app.add_option("--removal-trials", bounds.max_removal_trials,
                 "with --auto: removals tried (each smoothed, kept when better) of sheets whose mean AR is within "
                 "bounds but with hexes pressed past A; 0: none")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  app.add_option("--split-trials", bounds.max_split_trials,
                 "with --auto: splits tried (each smoothed, kept when fewer hexes are out of bounds) of sheets whose "
                 "mean AR is within bounds but with hexes stretched below a (that grew, with --old-mesh); 0: none")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  app.add_option("--max-growth", max_growth,
                 "with --auto: no split that takes the mesh past this many times its input's hexes")
      ->check(pam::cli::number_above(1.0))
      ->capture_default_str();
  app.add_option("--max-rounds", max_rounds,
                 "with --auto: rounds of edits, each followed by the smoothing, while sheets are out of bounds")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_flag("--no-resweep", no_resweep, "with --auto: no re-sweeps, the sheet edits alone");
  app.add_flag("--no-size-ratio", no_size_ratio,
               "with --auto: the sheet edits decided by the AR alone, not by the size ratio against --old-mesh");
  app.add_flag("--no-smooth", no_smooth, "no smoothing of the changed hexes after the edits");
  app.add_option("--smooth-layers", smooth_layers, "rings of hexes around the changed ones that the smoothing may move")
      ->check(pam::cli::non_negative_number())
      ->capture_default_str();
  app.add_option("--lineage", lineage_path, "write where each node and element came from (pam.lineage/1: JSON, or VTK "
                 "arrays on the output mesh when FILE ends in .vtk)");

  return pam::cli::run("hexsheet", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("hexsheet", o);
    if (pam::cli::missing_output(log, o, "no output mesh; give -o OUT")) return pam::cli::kUsage;
    std::vector<pam::hex::SheetRequest> requests;
    for (int id : removes) requests.push_back({id, 0});
    for (const std::string& s : splits) {
      pam::hex::SheetRequest r;
      if (!pam::hex::parse_id_count(s, r.sheet, r.parts, 2, 2, 64)) {
        log.error("--split takes ID or ID:K with K from 2 to 64, got '" + pam::printable(s) + "'");
        return pam::cli::kUsage;
      }
      requests.push_back(r);
    }
    std::vector<std::array<int, 2>> resweep_requests;  // volume, layers (0: from the thickness)
    for (const std::string& s : resweeps_asked) {
      int volume = 0, layers = 0;
      if (!pam::hex::parse_id_count(s, volume, layers, 0, 0, 10000) || (layers == 0 && s.find(':') != std::string::npos)) {
        log.error("--resweep takes VOLUME or VOLUME:LAYERS with LAYERS from 1 to 10000, got '" + pam::printable(s) + "'");
        return pam::cli::kUsage;
      }
      resweep_requests.push_back({volume, layers});
    }
    const bool edits = !requests.empty() || automatic || !resweep_requests.empty();
    if (!list && !edits) {
      log.error("nothing to do; give --list, --remove, --split, --resweep or --auto (run 'hexsheet --help' for usage)");
      return pam::cli::kUsage;
    }
    if (automatic && (!requests.empty() || !resweep_requests.empty())) {
      log.error("--auto chooses the sheets and parts itself; drop --remove, --split and --resweep");
      return pam::cli::kUsage;
    }
    if (!resweep_requests.empty() && !requests.empty()) {
      log.error("--resweep leaves the rest of the mesh as it was; give --remove and --split in another run");
      return pam::cli::kUsage;
    }
    if (edits && o.model.empty()) {
      log.error("the edits place nodes on the model; give --model MODEL (run 'hexsheet --help' for usage)");
      return pam::cli::kUsage;
    }
    if (!vt_path.empty() && o.model.empty()) {
      log.error("--vt needs --model (the design model it is built on)");
      return pam::cli::kUsage;
    }
    if (bounds.min_ar >= bounds.max_ar) {
      log.error("--min-ar must be below --max-ar");
      return pam::cli::kUsage;
    }
    pam::format_for_path(o.output, o.format);  // fail before any work
    if (pam::lineage::lineage_path_is_vtk(lineage_path)) pam::format_for_path(lineage_path);

    std::optional<pam::cli::ModelLoading> loading;
    if (!o.model.empty()) loading.emplace(o.model, pam::cli::ModelLoading::What::MeshModel, vt_path);
    std::vector<std::string> warnings;
    pam::ReadOptions ropt;
    ropt.format = o.input_format;
    const pam::Mesh input = pam::read_mesh(o.input(), ropt, &warnings);
    for (const std::string& w : warnings) log.warn(w);
    pam::hex::HexMesh h = pam::hex::hex_mesh_from(input, o.input());
    std::optional<pam::Mesh> old_mesh;
    if (!old_mesh_path.empty()) {
      old_mesh = pam::read_mesh(old_mesh_path, pam::ReadOptions{}, &warnings);
      if (old_mesh->node_count() != input.node_count() ||
          pam::hex::hex_mesh_from(*old_mesh, old_mesh_path).hexes != h.hexes)
        pam::throw_bad_input("cannot take the old layer thickness from", old_mesh_path, 0,
                             "its nodes or hexahedra are not the input's (" + std::to_string(old_mesh->node_count()) +
                                 " nodes against " + std::to_string(input.node_count()) +
                                 "); give the mesh the input was copied from");
    }
    std::optional<pam::Mesh> unsmoothed;
    if (!unsmoothed_path.empty()) {
      unsmoothed = pam::read_mesh(unsmoothed_path, pam::ReadOptions{}, &warnings);
      if (unsmoothed->node_count() != input.node_count() ||
          pam::hex::hex_mesh_from(*unsmoothed, unsmoothed_path).hexes != h.hexes)
        pam::throw_bad_input("cannot take the unsmoothed positions from", unsmoothed_path, 0,
                             "its nodes or hexahedra are not the input's; give the input as it was before smoothing");
    }
    const std::vector<double>* unsmoothed_points = unsmoothed ? &unsmoothed->coords : nullptr;
    // The old layer thickness of a part: its columns' length in the old
    // mesh over its layers, scaled as its source face's edges changed since
    // (layers of the old shape).
    const pam::hex::LayerThickness old_thickness = [&](const pam::hex::SweepPart& p) {
      if (!old_mesh || p.layers <= 0) return 0.0;
      const double old_edge = pam::hex::source_edge_length(p, old_mesh->coords);
      if (!(old_edge > 0)) return 0.0;
      return pam::hex::columns_length(p, old_mesh->coords) / p.layers * p.source_edge_length / old_edge;
    };
    const pam::hex::OldLength old_length = [&](const pam::hex::SweepPart& p) {
      return old_mesh ? pam::hex::columns_length(p, old_mesh->coords) : 0.0;
    };
    std::vector<pam::hex::SweepPart> parts;
    const std::vector<pam::Ref> volumes = pam::hex::hex_volumes(h);
    for (pam::Ref v : volumes) parts.push_back(pam::hex::find_sweep(h, v));
    for (const auto& [volume, layers] : resweep_requests)
      if (!std::binary_search(volumes.begin(), volumes.end(), volume)) {
        std::string known;
        for (pam::Ref v : volumes) known += (known.empty() ? "" : ", ") + std::to_string(v);
        pam::throw_bad_input("cannot re-sweep volume " + std::to_string(volume) + " of", o.input(), 0,
                             "no hexahedron has that ref (the mesh's volumes: " + known + ")");
      }
    const pam::hex::SheetSet input_sheets = pam::hex::whisker_sheets(h);
    const int missing = pam::hex::first_missing_sheet(input_sheets, requests);
    if (missing >= 0 || (!requests.empty() && input_sheets.sheets.empty()))
      pam::throw_bad_input("cannot edit sheet " + std::to_string(missing) + " of", o.input(), 0,
                           "the mesh has " + std::to_string(input_sheets.sheets.size()) + " sheets, ids 0 to " +
                               std::to_string(static_cast<int>(input_sheets.sheets.size()) - 1));
    const pam::MeshModel* model = loading ? loading->get(log).mesh_model.get() : nullptr;
    const pam::hex::HexMeshFigures before = pam::hex::hex_mesh_figures(h, input_sheets);

    std::vector<pam::Index> old_to_new;
    pam::Mesh output;
    std::optional<pam::hex::SmoothingFigures> smoothing;
    // Smooths the hexes of `m` flagged in `changed_hexes`, plus
    // --smooth-layers rings, and puts the positions back into m.
    const auto smooth_mesh = [&](pam::hex::HexMesh& m, const std::vector<std::uint8_t>& changed_hexes, int sweeps) {
      std::vector<pam::Index> to_new;
      pam::Mesh out = pam::hex::to_mesh(m, &to_new);
      pam::smooth::SmoothRunOptions so;
      so.smoothing.layers = smooth_layers;
      so.smoothing.iterations = sweeps;
      so.changed_cells.assign(out.element_count(), 0);
      const std::size_t offset = out.cell_offset(pam::ElementType::Hexahedron);
      for (std::size_t e = 0; e < changed_hexes.size(); ++e) so.changed_cells[offset + e] = changed_hexes[e];
      pam::smooth::SmoothRun run(out, [&]() -> const pam::MeshModel& { return *model; }, so);
      run.constrain();
      const pam::smooth::SmoothReport r = run.smooth(out);
      for (std::size_t n = 0; n < m.node_count(); ++n)
        if (to_new[n] != pam::kNoIndex) {
          const double* p = out.point(to_new[n]);
          m.points[n] = {p[0], p[1], p[2]};
        }
      return r;
    };
    const auto smooth_changed = [&]() {
      log.progress("smoothing the changed hexes");
      // The hexes the edits changed so far, against the input.
      const pam::smooth::SmoothReport r = smooth_mesh(h, pam::hex::changed_hexes(h, input.coords), pam::smooth::SmoothOptions{}.iterations);
      pam::hex::SmoothingFigures f{r.elements_selected, r.nodes_moved, r.after.inverted};
      if (smoothing) f.nodes_moved += smoothing->nodes_moved;
      smoothing = f;
    };
    std::vector<pam::hex::SheetOperation> operations;
    std::vector<pam::hex::SheetLeft> left;
    int rounds = 0;
    std::vector<pam::hex::PartResweep> resweeps;
    for (const auto& [volume, layers] : resweep_requests) {
      log.progress("re-sweeping volume " + std::to_string(volume) + " of " + o.input());
      resweeps.push_back(pam::hex::resweep_volume(h, volume, layers, old_thickness, model, unsmoothed_points));
    }
    if (!requests.empty()) {
      log.progress("editing the sheets of " + o.input());
      operations = pam::hex::apply_requests(h, input_sheets, requests, model);
      rounds = 1;
      if (pam::hex::any_applied(operations) && !no_smooth) smooth_changed();
    } else if (automatic) {
      // The size ratio decides the removals across a narrowed part's sweep,
      // so a part is left to them as narrowed only with it.
      const bool size_ratio = old_mesh && !no_size_ratio;
      if (size_ratio) bounds.size_ratio_meshes = {&old_mesh->coords, unsmoothed ? &unsmoothed->coords : nullptr};
      if (!no_smooth)
        bounds.smooth = [&](pam::hex::HexMesh& m, const std::vector<std::uint8_t>& changed) {
          smooth_mesh(m, changed, pam::smooth::SmoothOptions{}.iterations);
        };
      pam::hex::ResweepsAndRoundsOptions sweeps;
      sweeps.resweep = !no_resweep;
      sweeps.thickness = old_thickness;
      if (size_ratio) sweeps.old_length = old_length;
      sweeps.unsmoothed = unsmoothed_points;
      sweeps.max_growth = max_growth;
      sweeps.max_rounds = max_rounds;
      pam::hex::ResweepsAndRoundsCallbacks callbacks;
      if (!no_smooth) callbacks.smooth_changed = smooth_changed;
      callbacks.round_started = [&](int round) {
        log.progress("adapting the sheets of " + o.input() + ", round " + std::to_string(round));
      };
      callbacks.resweeps_started = [&]() { log.progress("looking for parts of " + o.input() + " to re-sweep"); };
      callbacks.second_start = [&]() {
        log.progress("the sheet edits could not mend every narrowed part; re-sweeping them");
        smoothing.reset();
      };
      pam::hex::ResweepsAndRounds a = pam::hex::auto_resweeps_and_rounds(h, model, bounds, sweeps, callbacks);
      resweeps = std::move(a.resweeps);
      operations = std::move(a.rounds.operations);
      left = std::move(a.rounds.left);
      rounds = a.rounds.rounds;
    }
    output = pam::hex::to_mesh(h, &old_to_new);
    const pam::hex::SheetSet sheets = pam::hex::whisker_sheets(h);
    const pam::hex::HexMeshFigures after = pam::hex::hex_mesh_figures(h, sheets);
    const std::size_t refused = static_cast<std::size_t>(std::count_if(
        operations.begin(), operations.end(),
        [](const pam::hex::SheetOperation& x) { return x.refusal != pam::hex::Refusal::None; }));
    const std::size_t resweeps_refused = static_cast<std::size_t>(std::count_if(
        resweeps.begin(), resweeps.end(), [](const pam::hex::PartResweep& x) { return x.tried && !x.result.applied; }));
    const bool failed = automatic ? !left.empty() : refused + resweeps_refused > 0;
    const int exit_code = failed ? pam::cli::kCheckFailed : pam::cli::kDone;
    const std::string status = automatic ? (failed ? "sheets left out of bounds" : "every sheet within bounds")
                               : edits   ? (failed ? "an operation was refused" : "done")
                                         : "listed";
    std::size_t kept = 0;
    for (pam::Index s : h.hex_source) kept += s != pam::kNoIndex;

    pam::hex::add_sheet_arrays(output, sheets);
    pam::WriteOptions wopt;
    wopt.format = o.format;
    wopt.vtk_binary = o.vtk_binary;
    pam::OutputSet outputs;  // all or nothing
    pam::write_mesh(output, o.output, wopt, outputs);
    if (!lineage_path.empty()) {
      pam::lineage::write_lineage(outputs, lineage_path, pam::hex::sheet_lineage(input, h, old_to_new, model), output,
                                  pam::cli::lineage_write_options(o));
    }
    if (!o.json.empty()) {
      pam::hex::HexsheetReportInput ri;
      ri.mode = automatic ? "auto" : edits ? "edit" : "list";
      ri.input = o.input();
      ri.output = o.output;
      ri.model = o.model;
      ri.status = status;
      ri.exit_code = exit_code;
      if (automatic) ri.bounds = bounds;
      ri.before = before;
      ri.after = after;
      ri.hexes_kept = kept;
      ri.sheets = &sheets;
      ri.operations = &operations;
      ri.left = &left;
      ri.smoothing = smoothing;
      ri.rounds = rounds;
      ri.parts = &parts;
      ri.resweeps = &resweeps;
      outputs.add(o.json, pam::hex::hexsheet_report(ri).dump(2) + "\n");
    }
    outputs.commit();

    using pam::cli::number_text;
    if (list) {
      log.info(o.input() + ": " + std::to_string(sheets.sheets.size()) + " sheets (id, hexes, AR, faces touched)");
      std::vector<const pam::hex::Sheet*> shown;
      for (const pam::hex::Sheet& s : sheets.sheets) shown.push_back(&s);
      if (shown.size() > 20) {  // the 20 furthest from AR 1
        std::stable_sort(shown.begin(), shown.end(), [](const pam::hex::Sheet* a, const pam::hex::Sheet* b) {
          return std::fabs(std::log(a->aspect_ratio)) > std::fabs(std::log(b->aspect_ratio));
        });
        shown.resize(20);
      }
      for (const pam::hex::Sheet* s : shown) log.info(pam::hex::sheet_line(*s));
      if (sheets.sheets.size() > shown.size())
        log.info("  ... " + std::to_string(sheets.sheets.size() - shown.size()) +
                 " more, nearer AR 1 (the report lists all)");
    }
    for (const pam::hex::SheetOperation& x : operations)
      if (x.refusal != pam::hex::Refusal::None) log.warn(x.kind + " sheet " + std::to_string(x.sheet) + " refused: " + x.reason);
    for (const pam::hex::PartResweep& x : resweeps) {
      if (x.result.applied)
        log.info("volume " + std::to_string(x.result.volume) + " re-swept: " + std::to_string(x.result.layers_before) +
                 " -> " + std::to_string(x.result.layers_after) + " layers, min scaled Jacobian " +
                 number_text(x.result.min_scaled_jacobian_before) + " -> " + number_text(x.result.min_scaled_jacobian_after));
      else if (x.tried)
        log.warn("re-sweep of volume " + std::to_string(x.result.volume) + " refused: " + x.result.reason);
    }
    if (edits)
      log.info(o.input() + ": " + std::to_string(operations.size() - refused) + " sheet operations applied, " +
               std::to_string(refused) + " refused; " + std::to_string(before.hexes) + " -> " +
               std::to_string(after.hexes) + " hexes, min scaled Jacobian " + number_text(before.min_scaled_jacobian) +
               " -> " + number_text(after.min_scaled_jacobian) + ", sheet AR " + number_text(after.min_aspect_ratio) +
               " to " + number_text(after.max_aspect_ratio));
    for (const pam::hex::SheetLeft& l : left)
      log.warn("sheet " + std::to_string(l.sheet) + " (AR " + number_text(l.aspect_ratio) + ", " +
               std::to_string(l.hexes) + " hexes) left out of bounds: " + l.why);
    return exit_code;
  });
}
