// transfer: carry point and cell fields from an old mesh onto the new one,
// through the lineage between them (the pipeline's OUT/lineage.json) or,
// with --probe, by locating the new mesh's nodes in the old mesh
// (lib/transfer, docs/transfer.md).
//
//   transfer -i OLD.vtk|OLD.mesh [--sol OLD.sol] (--lineage LINEAGE.json | --probe) --to NEW_MESH
//            -o OUT.vtk|OUT.sol [--fields a,b] [--cells inherit|conservative] [--merged keep|average]
//            [--json REPORT]

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "common/report_envelope.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/output_set.h"
#include "io/medit_sol_fields.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"
#include "transfer/transfer.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
// CPU seconds of the process (all threads) since `t`: on a loaded machine
// the wall time of a phase says more about the others' work than its own.
double cpu_since(std::clock_t t) { return static_cast<double>(std::clock() - t) / CLOCKS_PER_SEC; }

nlohmann::ordered_json integrals_json(const pam::transfer::FieldTransfer& f) {
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  std::vector<pam::Ref> refs;
  for (const auto& [ref, v] : f.before) refs.push_back(ref);
  for (const auto& [ref, v] : f.after)
    if (!f.before.count(ref)) refs.push_back(ref);
  std::sort(refs.begin(), refs.end());
  for (pam::Ref ref : refs) {
    nlohmann::ordered_json r;
    r["ref"] = ref;
    const auto b = f.before.find(ref), a = f.after.find(ref);
    r["before"] = b == f.before.end() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(b->second);
    r["after"] = a == f.after.end() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(a->second);
    regions.push_back(r);
  }
  return regions;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"transfer: carry point and cell fields from an old mesh onto a new one, through the lineage\n"
               "between them (pam.lineage/1, the pipeline's OUT/lineage.json) or by point location (--probe).\n"
               "  transfer -i OLD.vtk|OLD.mesh [--sol OLD.sol] (--lineage LINEAGE.json | --probe) --to NEW_MESH\n"
               "           -o OUT.vtk|OUT.sol [--fields a,b] [--cells inherit|conservative] [--merged keep|average]\n"
               "           [--json REPORT]\n"
               "Point fields: a node kept or moved keeps its value, an inserted node the lineage's mix of old\n"
               "values. Cell fields: a kept element keeps its value, any other inherits that of the old element\n"
               "holding its centroid, or (--cells conservative) a remap within its cavity. Exit 3 when the\n"
               "lineage is not the one between these meshes, or a field has the wrong length; nothing is\n"
               "written then.",
               "transfer"};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o, {.output = true, .model = false});
  app.get_option("--input")->description("the old mesh with its fields (VTK point and cell data), or a mesh with --sol");
  std::string sol, lineage_path, to, cells = "inherit", merged = "keep";
  std::vector<std::string> field_names;
  bool probe = false, timing = false;
  int threads = 1;
  app.add_option("--sol", sol, "point fields of the old mesh in a MEDIT .sol (scalars, vectors, symmetric tensors), named sol:1, sol:2, ...");
  auto* lin = app.add_option("--lineage", lineage_path, "the lineage from the old mesh to the new one (pam.lineage/1 JSON)");
  auto* prb = app.add_flag("--probe", probe, "no lineage: locate each new node in the old mesh (the baseline)");
  lin->excludes(prb);
  app.add_option("--to", to, "the new mesh")->required();
  app.add_option("--fields", field_names, "the fields to carry (point or cell arrays, by name), comma separated; default all")
      ->delimiter(',');
  app.add_option("--cells", cells, "cell values of the elements the lineage did not keep: inherit (the old element holding "
                                   "the centroid) or conservative (tets or hexes: within each repaired cavity, by the "
                                   "volumes new and old cells share, the cavity's integral kept; needs --lineage)")
      ->check(CLI::IsMember({"inherit", "conservative"}))
      ->capture_default_str();
  app.add_option("--merged", merged, "a node old nodes were merged into: keep its own value, or average it with theirs")
      ->check(CLI::IsMember({"keep", "average"}))
      ->capture_default_str();
  app.add_flag("--timing", timing, "add the seconds spent reading the meshes and fields, reading the lineage, transferring and writing to the report");
  pam::cli::add_threads_flag(app, threads, "locating points (--probe, inherited cells)");

  return pam::cli::run("transfer", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("transfer", o);
    if (pam::cli::missing_output(log, o, "no output; give -o OUT.vtk or OUT.sol")) return pam::cli::kUsage;
    if (lineage_path.empty() && !probe) {
      log.error("give --lineage LINEAGE.json, or --probe to locate the new nodes in the old mesh");
      return pam::cli::kUsage;
    }
    if (probe && cells == "conservative") {
      log.error("--cells conservative remaps within the lineage's cavities: give --lineage, not --probe");
      return pam::cli::kUsage;
    }
    const bool sol_out = o.output.ends_with(".sol");
    if (!sol_out && !o.output.ends_with(".vtk")) {
      log.error("the output is a .vtk (the new mesh with the fields) or a .sol (point fields): " + o.output);
      return pam::cli::kUsage;
    }
    const Clock::time_point t_read = Clock::now();
    const std::clock_t cpu_read = std::clock();
    const pam::Mesh old_mesh = pam::read_mesh(o.input());
    const pam::Mesh new_mesh = pam::read_mesh(to);
    std::vector<pam::DataArray> point_arrays = old_mesh.point_data, cell_arrays = old_mesh.cell_data;
    if (!sol.empty()) {
      pam::SolFields s = pam::read_medit_sol_fields(sol, static_cast<std::int64_t>(old_mesh.node_count()));
      for (pam::DataArray& a : s.fields) point_arrays.push_back(std::move(a));
    }
    const double read_seconds = seconds_since(t_read), read_cpu = cpu_since(cpu_read);
    const Clock::time_point t_lineage = Clock::now();
    const std::clock_t cpu_lineage = std::clock();
    std::optional<pam::lineage::Lineage> lineage;
    if (!probe) lineage = pam::lineage::read_lineage(lineage_path);
    const double lineage_seconds = seconds_since(t_lineage), lineage_cpu = cpu_since(cpu_lineage);

    // The fields asked for, point arrays first, in the order named.
    std::vector<pam::DataArray> points, cells_in;
    if (field_names.empty()) {
      points = point_arrays;
      if (!sol_out) cells_in = cell_arrays;
    } else {
      for (const std::string& name : field_names) {
        auto named = [&](const pam::DataArray& a) { return a.name == name; };
        if (auto p = std::find_if(point_arrays.begin(), point_arrays.end(), named); p != point_arrays.end()) {
          points.push_back(*p);
        } else if (auto c = std::find_if(cell_arrays.begin(), cell_arrays.end(), named); c != cell_arrays.end()) {
          if (sol_out) {
            log.error("'" + pam::printable(name) + "' is a cell field; a .sol output holds point fields (write a .vtk)");
            return pam::cli::kUsage;
          }
          cells_in.push_back(*c);
        } else {
          std::string have;
          for (const auto& a : point_arrays) have += (have.empty() ? "" : ", ") + pam::printable(a.name);
          for (const auto& a : cell_arrays) have += (have.empty() ? "" : ", ") + pam::printable(a.name);
          pam::throw_bad_input("no field '" + pam::printable(name) + "'", sol.empty() ? o.input() : sol, 0,
                               "it has: " + (have.empty() ? std::string("none") : have));
        }
      }
    }
    if (points.empty() && cells_in.empty())
      pam::throw_bad_input("nothing to transfer", o.input(), 0, sol_out ? "no point fields" : "no point or cell fields");

    pam::transfer::TransferOptions topt;
    topt.merged = merged == "average" ? pam::transfer::MergedNodes::Average : pam::transfer::MergedNodes::Keep;
    topt.threads = threads;
    topt.cells = cells == "conservative" ? pam::transfer::CellRule::Conservative : pam::transfer::CellRule::Inherit;
    const Clock::time_point t_transfer = Clock::now();
    const std::clock_t cpu_transfer = std::clock();
    const pam::transfer::TransferResult r = pam::cli::naming_input(
        probe ? "cannot transfer" : "the lineage does not describe these meshes", probe ? to : lineage_path,
        [&] { return pam::transfer::transfer_fields(old_mesh, new_mesh, lineage ? &*lineage : nullptr, points, cells_in, topt); });
    const double transfer_seconds = seconds_since(t_transfer), transfer_cpu = cpu_since(cpu_transfer);

    const Clock::time_point t_write = Clock::now();
    const std::clock_t cpu_write = std::clock();
    pam::OutputSet outputs;  // all or nothing
    if (sol_out) {
      std::vector<pam::DataArray> fields;
      for (const auto& f : r.fields) fields.push_back(f.field);
      const std::string text = pam::cli::naming_input("cannot write solution", o.output, [&] {
        return pam::medit_sol_fields_text(new_mesh.dimension, static_cast<std::int64_t>(new_mesh.node_count()), fields);
      });
      outputs.add(o.output, text);
    } else {
      pam::Mesh out = new_mesh;
      for (const auto& f : r.fields) (f.on_cells ? out.set_cell_data(f.field) : out.set_point_data(f.field));
      pam::WriteOptions wopt;
      wopt.vtk_binary = o.vtk_binary;
      pam::write_mesh(out, o.output, wopt, outputs);
    }
    const double write_seconds = seconds_since(t_write), write_cpu = cpu_since(cpu_write);
    if (!o.json.empty()) {
      nlohmann::ordered_json j = pam::cli::report_envelope(
          {.tool = "transfer", .input = o.input(), .output = o.output, .status = "done", .exit_code = 0});
      j["to"] = to;
      j["sol"] = sol.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(sol);
      j["method"] = probe ? "probe" : "lineage";
      j["lineage"] = probe ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(lineage_path);
      j["merged"] = merged;
      j["cells"] = cells;
      j["nodes"] = {{"total", new_mesh.node_count()},
                    {"copied", r.lineage.copied},
                    {"interpolated", r.lineage.interpolated},
                    {"averaged", r.lineage.averaged},
                    {"old_nodes_merged", r.lineage.merged_nodes},
                    {"probed_inside", r.probe.inside},
                    {"probed_extrapolated", r.probe.extrapolated}};
      j["elements"] = {{"total", new_mesh.element_count()}, {"kept", r.cells_kept}, {"inherited", r.cells_inherited},
                       {"remapped", r.cells_remapped}};
      j["cavities"] = cells == "conservative"
                          ? nlohmann::ordered_json{{"count", r.cavities},
                                                   {"cell_type", pam::element_type_name(r.remapped_type)},
                                                   {"without_old_cells", r.cavities_without_old_cells},
                                                   {"old_cells_without_cavity", r.old_cells_without_cavity}}
                          : nlohmann::ordered_json(nullptr);
      nlohmann::ordered_json fields = nlohmann::ordered_json::array();
      for (const auto& f : r.fields)
        fields.push_back({{"name", f.field.name},
                          {"location", f.on_cells ? "cell" : "point"},
                          {"components", f.field.components},
                          {"regions", integrals_json(f)},
                          {"remap", f.on_cells && cells == "conservative"
                                        ? nlohmann::ordered_json{{"largest_correction", f.remap.largest_correction},
                                                                 {"largest_cavity_error", f.remap.largest_error}}
                                        : nlohmann::ordered_json(nullptr)}});
      j["fields"] = fields;
      if (timing) {
        j["seconds"] = {{"read", read_seconds}, {"read_lineage", lineage_seconds}, {"transfer", transfer_seconds}, {"write", write_seconds}};
        j["cpu_seconds"] = {{"read", read_cpu}, {"read_lineage", lineage_cpu}, {"transfer", transfer_cpu}, {"write", write_cpu}};
      }
      outputs.add(o.json, j.dump(2) + "\n");
    }
    outputs.commit();
    log.info(o.output + ": " + std::to_string(r.fields.size()) + " fields on " + std::to_string(new_mesh.node_count()) +
             " nodes, " + std::to_string(new_mesh.element_count()) + " elements" +
             (probe ? " (probed: " + std::to_string(r.probe.extrapolated) + " nodes outside the old mesh)"
                    : " (" + std::to_string(r.lineage.copied) + " copied, " + std::to_string(r.lineage.interpolated) +
                          " interpolated)"));
    return pam::cli::kDone;
  });
}
