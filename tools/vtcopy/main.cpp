// vtcopy: carry a mesh model (virtual topology) over to a changed design
// model and check that what was suppressed may stay suppressed (paper §3).
//
//   vtcopy --from OLD_MODEL [--vt OLD.vt.json] --to NEW_MODEL -o NEW.vt.json --map MAP.json
//          [--json REPORT] [--mesh-size H]
//   vtcopy --suggest --from MODEL --mesh-size H -o START.vt.json [--json REPORT]

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/model_loading.h"
#include "common/number_text.h"
#include "common/report_envelope.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "model/design_model.h"
#include "vt/entity_map.h"
#include "vt/entity_match.h"
#include "vt/feature_check.h"
#include "vt/mesh_model.h"
#include "vt/virtual_topology.h"
#include "vt/vt_rebase.h"
#include "vt/vt_suggest.h"

namespace {

using namespace pam;
using Json = nlohmann::ordered_json;

constexpr const char* kDimPlural[4] = {"vertices", "edges", "faces", "volumes"};

// A size or bound as vtcopy has always printed it (a C++ stream's
// default: 6 significant digits).
std::string number(double x) { return cli::number_text(x, 6); }

Json counts_json(const DesignModel& m) {
  Json j;
  for (int dim = 0; dim <= 3; ++dim) j[kDimPlural[dim]] = m.ids(dim).size();
  return j;
}

std::string names(const std::vector<EntityKey>& keys) {
  std::string s;
  for (std::size_t i = 0; i < keys.size() && i < 12; ++i) s += (i ? ", " : "") + entity_name(keys[i]);
  if (keys.size() > 12) s += " and " + std::to_string(keys.size() - 12) + " more";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vtcopy: copy a mesh model (.vt.json) onto a changed design model, write the entity map, and check "
               "that every suppressed feature is still smaller than the mesh size (exit 1 when one grew or the "
               "connectivity changed). With --suggest: write a starting .vt.json that suppresses the faces "
               "narrower and the edges shorter than the mesh size.",
               "vtcopy"};
  cli::CommonOptions common;
  cli::add_common_flags(app, common, {.output = true, .model = false, .many_inputs = false});
  app.get_option("--input")->required(false)->description("old design model (same as --from)");
  app.get_option("--output")->description("the new (or, with --suggest, the starting) .vt.json");
  std::string from, vt_path, to, map_path;
  double mesh_size = 0;
  bool suggest = false;
  app.add_option("--from", from, "old design model: a geometry mesh (.msh, .mesh, .meshb, .vtk)");
  app.add_option("--vt", vt_path, "the old mesh model's .vt.json (default: the mesh model is the design model)");
  app.add_option("--to", to, "new design model: a geometry mesh");
  app.add_option("--map", map_path, "write the entity map (.map.json, schema pam.map/1)");
  app.add_option("--mesh-size", mesh_size, "mesh size H the suppressed features are checked against "
                                           "(default: mesh_size of the .vt.json)")
      ->check(pam::cli::positive_number());
  app.add_flag("--suggest", suggest, "suggest a starting .vt.json for --from at --mesh-size");

  return cli::run("vtcopy", app, argc, argv, common, [&]() -> int {
    cli::Log log("vtcopy", common);
    if (from.empty() && !common.inputs.empty()) from = common.input();
    auto usage = [&](const std::string& why) {
      log.error(why);
      log.error("run 'vtcopy --help' for usage");
      return cli::kUsage;
    };
    if (from.empty()) return usage("--from OLD_MODEL is required");
    if (common.output.empty()) return usage("-o NEW.vt.json is required");

    if (suggest) {
      if (mesh_size <= 0) return usage("--suggest needs --mesh-size H");
      std::vector<std::string> notes;
      DesignModel model = DesignModel::load(from, &notes);
      cli::log_notes(log, notes, from + ": ");
      Suggestion s = suggest_virtual_topology(model, mesh_size);
      for (const auto& sf : s.vt.suppressed)
        log.info("suppress " + entity_name({sf.dim, sf.id}) + " (" + sf.why + ": " + number(sf.size) + " < " +
                 number(mesh_size) + ")");
      for (int e : s.short_edges_left)
        log.warn("edge " + std::to_string(e) + " is shorter than the mesh size (" + number(model.edge_length(e)) +
                 ") but meets three or more faces: no composite can take it in");
      // The suggestion must itself be a valid mesh model.
      MeshModel check(model, s.vt, common.output);
      if (!common.json.empty()) {
        Json r = cli::report_envelope({.tool = "vtcopy",
                                       .mode = "suggest",
                                       .input = from,
                                       .output = common.output,
                                       .status = "done",
                                       .exit_code = cli::kDone});
        r["mesh_size"] = mesh_size;
        r["counts"] = counts_json(model);
        Json mmc;
        for (int dim = 0; dim <= 3; ++dim) mmc[kDimPlural[dim]] = check.ids(dim).size();
        r["mesh_model_counts"] = mmc;
        r["suppressed"] = Json::array();
        for (const auto& sf : s.vt.suppressed)
          r["suppressed"].push_back({{"dim", sf.dim}, {"id", sf.id}, {"why", sf.why}, {"size", sf.size}});
        r["short_edges_left"] = s.short_edges_left;
        write_file_atomically(common.output, virtual_topology_json(s.vt));
        write_file_atomically(common.json, r.dump(2) + "\n");
      } else {
        write_file_atomically(common.output, virtual_topology_json(s.vt));
      }
      return cli::kDone;
    }

    if (to.empty()) return usage("--to NEW_MODEL is required");
    if (map_path.empty()) return usage("--map MAP.json is required");
    // The new model loads while the old one does; an error in the old one
    // is still the one reported first.
    cli::ModelLoading loading_old(from, cli::ModelLoading::What::DesignModel);
    cli::ModelLoading loading_new(to, cli::ModelLoading::What::DesignModel);
    const DesignModel& old_model = *loading_old.get(log, from + ": ").design;
    const DesignModel& new_model = *loading_new.get(log, to + ": ").design;
    VirtualTopology old_vt;
    if (!vt_path.empty()) old_vt = read_virtual_topology(vt_path);
    MeshModel old_mm(old_model, old_vt, vt_path);
    double h = mesh_size > 0 ? mesh_size : old_vt.has_mesh_size() ? old_vt.mesh_size : 0.0;
    if (!old_vt.suppressed.empty() && h <= 0)
      return usage("the .vt.json suppresses features but gives no mesh_size: pass --mesh-size H");

    EntityMapContent content;
    content.old_model = from;
    content.new_model = to;
    content.old_vt = vt_path;
    content.mesh_size = h;
    content.correspondence = match_entities(old_model, new_model);
    const EntityCorrespondence& c = content.correspondence;
    std::string status = "done";
    int exit_code = cli::kDone;
    if (c.complete) {
      VirtualTopology new_vt = rebase_virtual_topology(old_mm, c);
      // The copy must be a mesh model of the new design with the same entities.
      MeshModel new_mm(new_model, new_vt, common.output);
      for (int dim = 0; dim <= 3; ++dim)
        if (new_mm.ids(dim) != old_mm.ids(dim))
          throw_internal("the copied mesh model has other " + std::string(kDimPlural[dim]) + " than the old one");
      content.mesh_model = new_vt;
      content.feature_checks = check_suppressed_features(old_vt, old_model, new_model, c, h);
      std::map<std::string, int> how;
      for (const auto& m : c.matches) ++how[match_how_name(m.how)];
      std::string summary;
      for (auto& [k, n] : how) summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " by " + k;
      log.info("matched " + std::to_string(c.matches.size()) + " entities (" + summary + ")");
      for (const FeatureCheck& fc : content.feature_checks) {
        if (fc.passed) continue;
        status = "suppressed feature grew";
        exit_code = cli::kCheckFailed;
        log.error("suppressed " + entity_name(fc.old_entity) +
                  (fc.new_id != fc.old_entity.id ? " (new id " + std::to_string(fc.new_id) + ")" : "") + " is " +
                  number(fc.new_size) + " in the new model, not below the mesh size " + number(fc.mesh_size) +
                  " (it was " + number(fc.old_size) + "): re-edit the mesh model and remesh");
      }
    } else {
      status = "connectivity changed";
      exit_code = cli::kCheckFailed;
      log.error("the new design model's connectivity differs from the old one; the mesh cannot be copied, remesh");
      if (!c.new_entities.empty()) log.error("new in '" + to + "': " + names(c.new_entities));
      if (!c.missing_entities.empty()) log.error("missing from '" + to + "': " + names(c.missing_entities));
      for (std::size_t i = 0; i < c.differences.size() && i < 8; ++i) log.error(c.differences[i]);
    }

    Json report;
    if (!common.json.empty()) {
      report = cli::report_envelope({.tool = "vtcopy",
                                     .mode = "copy",
                                     .input = from,
                                     .output = c.complete ? Json(common.output) : Json(nullptr),
                                     .status = status,
                                     .exit_code = exit_code});
      report["new_model"] = to;
      report["vt"] = vt_path.empty() ? Json(nullptr) : Json(vt_path);
      report["map"] = map_path;
      report["mesh_size"] = h > 0 ? Json(h) : Json(nullptr);
      report["counts"] = {{"old", counts_json(old_model)}, {"new", counts_json(new_model)}};
      report["matched_by"] = c.by_ids ? "ids" : c.complete ? "graph" : "nearest";
      std::map<std::string, int> how;
      for (const auto& m : c.matches) ++how[match_how_name(m.how)];
      report["matched"] = Json::object();
      for (auto& [k, n] : how) report["matched"][k] = n;
      report["checks"] = entity_map_checks_json(content);
    }
    // Connectivity changed: there is no mesh model to write, but the map
    // (with what differs) and the report are written for the user to look at.
    if (content.mesh_model) write_file_atomically(common.output, virtual_topology_json(*content.mesh_model));
    write_file_atomically(map_path, entity_map_json(content));
    if (!common.json.empty()) write_file_atomically(common.json, report.dump(2) + "\n");
    return exit_code;
  });
}
