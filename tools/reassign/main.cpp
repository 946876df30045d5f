// reassign: copy an old mesh onto a changed model, same connectivity, nodes
// placed entity by entity (paper §4.1; ARCHITECTURE §3).

#include <filesystem>
#include <utility>
#include <string>

#include "common/model_loading.h"
#include "common/number_text.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "core/output_set.h"
#include "io/mesh_io.h"
#include "lineage/lineage.h"
#include "lineage/lineage_file.h"
#include "model/design_model.h"
#include "quality/element_figures.h"
#include "quality/kept_figures.h"
#include "quality/mesh_quality.h"
#include "quality/metric_selection.h"
#include "reassign/background_file.h"
#include "reassign/design_id_map.h"
#include "reassign/reassign.h"
#include "reassign/reassign_report.h"
#include "vt/entity_map.h"
#include "vt/mesh_model.h"
#include "vt/virtual_topology.h"

namespace {

using pam::cli::number_text;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"reassign: place an old mesh on a changed model (same connectivity, new node positions).\n"
               "  reassign -i OLD_MESH --from OLD_MODEL --to NEW_MODEL [--map MAP.json] [--vt NEW.vt.json]\n"
               "           -o NEW_MESH [--interior background|harmonic|keep] [--faces uv|background] [--reach F] [--local-hex] [--background FILE]\n"
               "           [--lineage FILE.json|FILE.vtk] [--json REPORT|-] [--figures FIGURES [--figure-metrics a,b,c]]\n"
               "           [--old-figures FIGURES] [--old-mesh-out OLD.meshb]\n"
               "Exit 0: done; 1: the copy has inverted elements (it is still written, for smooth to untangle);\n"
               "3: bad input (a map naming missing entities, an entity without geometry, a mesh on entities\n"
               "the model lacks)."};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o, {.output = true, .model = false});
  std::string from, to, map_path, vt_path, from_vt_path, interior_name = "background", faces_name = "uv", background_path, lineage_path;
  double radius_edge_bound = 2.5;
  double reach = 0;
  app.add_option("--from", from, "old design model (geometry mesh the old mesh was made on)")->required();
  app.add_option("--to", to, "new design model (geometry mesh of the changed parameters)")->required();
  app.add_option("--map", map_path, "entity map old -> new design ids (vtcopy's .map.json); default: same ids");
  app.add_option("--vt", vt_path, "mesh model (virtual topology) on the new design model, .vt.json");
  app.add_option("--from-vt", from_vt_path,
                 "mesh model on the old design model (default: --vt taken back through --map)");
  app.add_option("--interior", interior_name, "interior nodes: background (tet background mesh, §4.1.1), harmonic "
                                              "(Laplace extension of the boundary displacement), keep (old positions)")
      ->check(CLI::IsMember({"background", "harmonic", "keep"}));
  app.add_option("--faces", faces_name, "face nodes: uv (same normalised (u, v) where the old mesh and both models "
                                        "carry them; a face that leaves its old plane mapped in its (u, v) where both "
                                        "models do; background elsewhere), background (§4.1.1 for every face)")
      ->check(CLI::IsMember({"uv", "background"}));
  app.add_option("--background", background_path,
                 "volume background mesh file (JSON): read when it exists, else built and written, so it is built "
                 "once for many variants");
  app.add_option("--reach", reach,
                 "how far a moved node's displacement spreads into its faces and volume, in multiples of its "
                 "length (strain about 1/F); nodes beyond keep their place. 0: the whole entity, as the paper")
      ->check(CLI::NonNegativeNumber);
  bool local_hex = false;
  app.add_flag("--local-hex", local_hex,
               "a hex mesh: also make the copy that keeps every node on its entity (edge and face nodes projected "
               "from their old point, interior nodes kept), and keep it where it inverts nothing and its least "
               "scaled Jacobian is better than the usual copy's");
  app.add_option("--lineage", lineage_path,
                 "write where each node came from (pam.lineage/1, with each node's displacement and placement method): JSON, or VTK arrays on the copy when FILE ends in .vtk");
  app.add_option("--radius-edge-bound", radius_edge_bound, "report the tets above this radius-edge ratio")
      ->check(pam::cli::positive_number());
  std::string figures_path;
  std::vector<std::string> figure_metric_names;
  app.add_option("--figures", figures_path,
                 "write the copy's per-element figures (quality's figures file), which a later quality "
                 "--reuse-figures takes for the elements left alone since");
  app.add_option("--figure-metrics", figure_metric_names,
                 "metrics measured and kept in --figures besides the report's, comma separated (a later gate's "
                 "--metrics)")
      ->delimiter(',');
  std::string old_figures_path;
  app.add_option("--old-figures", old_figures_path,
                 "the old mesh's figures file: read when it exists, else measured (every metric that needs no "
                 "size) and written, so the old mesh is measured once for many variants; the copy's elements "
                 "that are the old mesh's, unmoved, take their figures from it");
  std::string old_mesh_out;
  app.add_option("--old-mesh-out", old_mesh_out,
                 "also write the old mesh as it was read (its extension picks the format): a .meshb that the "
                 "later stages needing the old mesh read instead of parsing its text again");
  int threads = 1;
  pam::cli::add_threads_flag(app, threads, "placing face nodes");

  return pam::cli::run("reassign", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("reassign", o);
    if (pam::cli::missing_output(log, o, "no output mesh; give -o NEW_MESH")) return pam::cli::kUsage;
    pam::format_for_path(o.output, o.format);  // fail before any work
    if (!old_mesh_out.empty()) pam::format_for_path(old_mesh_out);
    if (!lineage_path.empty() && ends_with(lineage_path, ".vtk")) pam::format_for_path(lineage_path);

    // The two design models load on threads of their own while the old
    // mesh is read: none needs another. An error in the mesh is still the
    // one reported first, then the old model's (the models wait in their
    // futures).
    log.progress("reading the mesh and the models");
    pam::cli::ModelLoading loading_old(from, pam::cli::ModelLoading::What::DesignModel);
    pam::cli::ModelLoading loading_new(to, pam::cli::ModelLoading::What::DesignModel);
    std::vector<std::string> warnings;
    pam::ReadOptions ropt;
    ropt.threads = threads;  // the read's checks; the same mesh for any count
    ropt.format = o.input_format;
    const pam::Mesh old_mesh = pam::read_mesh(o.input(), ropt, &warnings);
    for (const std::string& w : warnings) log.warn(w);

    pam::ReassignOptions options;
    options.interior = *pam::interior_method_from_name(interior_name);
    options.faces = *pam::face_method_from_name(faces_name);
    options.mesh_path = o.input();
    options.map_path = map_path;
    options.threads = threads;
    options.reach = reach;
    options.local_hex = local_hex;
    const bool reuse_background = !background_path.empty() && std::filesystem::exists(background_path) &&
                                  options.interior == pam::InteriorMethod::Background;
    // The volume background needs the old mesh only: built while the
    // models finish loading and the boundary is placed.
    std::optional<pam::BackgroundAhead> ahead;
    if (!reuse_background) ahead = pam::start_background_ahead(old_mesh, options);
    if (ahead) options.ahead = &*ahead;

    const pam::DesignModel& old_design = *loading_old.wait().design;
    const pam::DesignModel& new_design = *loading_new.wait().design;
    pam::cli::log_notes(log, loading_old.wait().notes);
    pam::cli::log_notes(log, loading_new.wait().notes);

    pam::DesignIdMap map;
    pam::VirtualTopology new_vt, old_vt;
    if (!map_path.empty()) {
      const pam::EntityMap file = pam::read_entity_map(map_path);
      map = pam::DesignIdMap::from_entity_map(file, map_path);
      new_vt = file.mesh_model;  // the mesh model vtcopy rebased; --vt overrides it
    }
    pam::check_design_id_map(map, old_design, new_design);
    if (!vt_path.empty()) new_vt = pam::read_virtual_topology(vt_path);
    if (!from_vt_path.empty())
      old_vt = pam::read_virtual_topology(from_vt_path);
    else
      old_vt = pam::virtual_topology_on_old(new_vt, map);
    const pam::MeshModel old_model(old_design, old_vt, !from_vt_path.empty() ? from_vt_path : !vt_path.empty() ? vt_path : map_path);
    const pam::MeshModel new_model(new_design, new_vt, vt_path.empty() ? map_path : vt_path);

    std::optional<pam::VolumeBackground> stored;
    if (reuse_background) {
      stored = pam::parse_background(pam::read_file_bytes(background_path), background_path, old_mesh);
      options.background = &*stored;
    }

    log.progress("placing nodes");
    pam::ReassignReport report;
    pam::Mesh copy;
    try {
      copy = pam::reassign_mesh(old_mesh, old_model, new_model, map, options, &report);
    } catch (const pam::Error& e) {
      // The background file is the one input reassign_mesh cannot name.
      if (reuse_background && e.path().empty() && e.what() == std::string("background mesh does not fit: ") + e.why())
        throw pam::Error(e.kind(), "background mesh does not fit", background_path, 0, e.why());
      throw;
    }
    log.progress("measuring the copy");
    pam::QualityOptions reported = pam::reported_metrics();
    reported.threads = threads;
    // The report names only its own metrics (reassign_report), and its
    // tets are measured by the full kernel either way, so the figures
    // file's extra metrics change nothing there.
    if (!figures_path.empty())
      for (pam::Metric m : pam::metrics_from_names(figure_metric_names)) pam::add_unique(reported.metrics, m);
    // The old mesh's figures, from --old-figures's file or measured for it:
    // the copy's elements that kept their nodes' places take theirs.
    pam::OutputSet outputs;  // all or nothing
    std::optional<pam::KeptFigures> old_figures;
    if (!old_figures_path.empty()) {
      log.progress("the old mesh's figures");
      old_figures.emplace(old_figures_path, old_mesh, o.input(), threads, outputs);
    }
    const pam::MeshQuality quality =
        pam::mesh_quality(copy, reported, o.output, old_figures ? &old_figures->figures() : nullptr);
    const std::size_t inverted = report.validation.inverted.count;
    const int exit_code = inverted ? pam::cli::kCheckFailed : pam::cli::kDone;

    // Everything is computed before anything is written.
    std::string json_text;
    if (!o.json.empty()) {
      pam::ReassignReportInputs in;
      in.input = o.input();
      in.output = o.output;
      in.from = from;
      in.to = to;
      in.map = map_path;
      in.vt = vt_path;
      in.background = background_path;
      in.background_reused = reuse_background;
      in.interior = options.interior;
      in.reach = options.reach;
      in.exit_code = exit_code;
      in.radius_edge_bound = radius_edge_bound;
      json_text = pam::reassign_report(report, copy, quality, in).dump(2) + "\n";
    }
    pam::WriteOptions wopt;
    wopt.format = o.format;
    wopt.vtk_binary = o.vtk_binary;
    pam::write_mesh(copy, o.output, wopt, outputs);
    if (!background_path.empty() && report.built_background)
      outputs.add(background_path, pam::background_json(*report.built_background, old_mesh));
    if (!lineage_path.empty()) {
      pam::WriteOptions lopt;
      lopt.vtk_binary = o.vtk_binary;
      const pam::lineage::ToolData extra = pam::lineage_tool_data(report);
      pam::lineage::write_lineage(outputs, lineage_path, pam::lineage::same_connectivity("reassign", old_mesh, copy),
                                  copy, lopt, &extra);
    }
    if (!o.json.empty()) outputs.add(o.json, json_text);
    if (!figures_path.empty()) pam::write_figures(outputs.open(figures_path), copy, quality);
    if (!old_mesh_out.empty()) pam::write_mesh(old_mesh, old_mesh_out, pam::WriteOptions{}, outputs);
    outputs.commit();

    log.info(o.output + ": " + std::to_string(copy.node_count()) + " nodes placed (" +
             std::to_string(report.nodes_by_dim[0]) + " on vertices, " + std::to_string(report.nodes_by_dim[1]) +
             " on edges, " + std::to_string(report.nodes_by_dim[2]) + " on faces, " +
             std::to_string(report.nodes_by_dim[3]) + " inside), interior by " + interior_name);
    log.info("  displacement: max " + number_text(report.max_displacement) + ", mean " +
             number_text(report.mean_displacement));
    if (quality.of(pam::ElementType::Tetrahedron).count)
      log.info("  tets with radius-edge > " + number_text(radius_edge_bound) + ": " +
               std::to_string(pam::tets_above_radius_edge(quality, radius_edge_bound)) + " of " +
               std::to_string(quality.of(pam::ElementType::Tetrahedron).count));
    log.info("  inverted " + std::to_string(inverted) + ", degenerate " +
             std::to_string(report.validation.degenerate.count));
    if (inverted) log.warn("the copy has inverted elements; smooth may untangle them (exit 1)");
    return exit_code;
  });
}
