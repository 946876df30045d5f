// refine: flips, Delaunay refinement and sliver removal of a simplicial mesh
// after its model changed (paper §5.1.1; ARCHITECTURE §3, §4).

#include <optional>
#include <string>
#include <vector>

#include "common/model_loading.h"
#include "common/number_text.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "core/output_set.h"
#include "engines.h"
#include "packing_run.h"
#include "io/medit_sol.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"
#include "model/design_model.h"
#include "refine/refine_report.h"
#include "refine/refine_tets.h"
#include "size/size_field.h"
#include "vt/mesh_model.h"
#include "vt/virtual_topology.h"

namespace {

// The per-node sizes of --size-field (a .sol) or --size-array (point data).
void read_size_map(const pam::Mesh& mesh, const std::string& input, const std::string& sol_path,
                   const std::string& array, pam::refine::RefineOptions& ro) {
  if (!sol_path.empty()) {
    ro.size_map.sizes = pam::read_medit_sol_scalars(
        sol_path, {.expected_count = static_cast<std::int64_t>(mesh.node_count()), .positive = true});
    ro.size_map.source = sol_path;
  } else if (!array.empty()) {
    ro.size_map.sizes = pam::sizing::size_map_from_point_data(mesh, array, input);
    ro.size_map.source = "point data " + array;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"refine: repair the bad tetrahedra of a mesh locally (paper §5.1.1): flips toward Delaunay,\n"
               "circumcentre insertion while a tet's radius-edge ratio exceeds B (boundary edges and faces\n"
               "split instead when encroached, new boundary nodes projected onto the model), sliver removal.\n"
               "  refine -i MESH [--model MODEL [--vt VT.json]] -o OUT [--radius-edge B] [--min-dihedral D]\n"
               "         [--size H | --size-field SIZES.sol | --size-array NAME] [--size-gradation G]\n"
               "         [--size-field-out OUT.sol] [--no-swap] [--no-insert] [--no-sliver] [--max-insertions N]\n"
               "         [--min-edge-fraction F] [--progress-window N]\n"
               "         [--lineage FILE] [--json REPORT|-] [--engine pam|tetgen]\n"
               "  refine --packing -i MESH [--model MODEL [--vt VT.json]] -o OUT\n"
               "         (--size H | --size-field SIZES.sol | --size-array NAME | --size-from ORIGINAL)\n"
               "         [--beta BETA] [--overlap A] [--radius-edge B] [--min-dihedral D] [--lineage FILE] [--json REPORT|-]\n"
               "Triangle meshes (2D, or surfaces: each face in its own geometry) go to the triangle engine.\n"
               "--packing: sphere-packing maintenance (§5.1.2): the gaps of the packing filled by insertions, then\n"
               "the overlapping nodes removed by coarsen's contraction, in one pass (docs/packing.md).\n"
               "Exit 0: target met; 1: not met (output written and valid); 3: bad input."};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o, {.output = true, .model = true, .many_inputs = false, .input_required = true});
  pam::refine::RefineOptions ro;
  std::string vt_path, lineage_path;
  bool no_swap = false, no_insert = false, no_sliver = false;
  app.add_option("--vt", vt_path, "mesh model (virtual topology) over --model, a .vt.json");
  app.add_option("--radius-edge", ro.radius_edge, "B: refine while a tet's circumradius / shortest edge > B")
      ->check(pam::cli::positive_number())
      ->capture_default_str();
  app.add_option("--min-dihedral", ro.min_dihedral,
                 "D in degrees: remove tets with a dihedral angle < D by flips and node perturbation (0: off)")
      ->check(pam::cli::number_in(0.0, 60.0))
      ->capture_default_str();
  auto* size_opt = app.add_option("--size", ro.size, "H: also split simplices with an edge longer than 1.5 H")
                        ->check(pam::cli::positive_number());
  std::string size_field_path, size_array;
  auto* field_opt = app.add_option("--size-field", size_field_path,
                                   "a size per node, as MMG takes it: a MEDIT .sol (SolAtVertices, one scalar); "
                                   "an edge is split past 1.5 x the mean of its nodes' sizes")
                        ->excludes(size_opt);
  app.add_option("--size-array", size_array,
                 "the same from the input mesh's point data array NAME (one component; VTK input)")
      ->excludes(size_opt)
      ->excludes(field_opt);
  app.add_option("--size-gradation", ro.size_map.gradation,
                 "G > 1: first lower the map's sizes so that they grow by at most (G - 1) x the edge length "
                 "from node to node (MMG's -hgrad; a map that grows faster has no good elements to meet it)")
      ->check(pam::cli::number_above(1.0));
  std::string size_field_out;
  app.add_option("--size-field-out", size_field_out,
                 "write the size map at every output node (new nodes interpolated) as a MEDIT .sol");
  app.add_flag("--no-swap", no_swap, "skip the Delaunay flips (step 1)");
  app.add_flag("--no-insert", no_insert, "no point insertion (flips and sliver removal only)");
  app.add_flag("--no-sliver", no_sliver, "skip sliver removal (step 4)");
  app.add_option("--max-insertions", ro.max_insertions,
                 "insertion budget (default: 10 x the bad tets after step 1 + 1000)");
  app.add_option("--min-edge-fraction", ro.min_edge_fraction,
                 "F: no insertion makes an edge shorter than F x the input's local edge length there (or F x a "
                 "smaller model edge's length or face's extent, or F x the size asked for); 0: off")
      ->check(pam::cli::number_in(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--progress-window", ro.progress_window,
                 "W: stop inserting when the last W insertions took fewer than W/2 tets off those over the "
                 "bound (not with a size; 0: never)")
      ->check(pam::cli::non_negative_number())
      ->capture_default_str();
  bool keep_going = false;
  app.add_flag("--keep-going", keep_going,
               "do not give up where insertion stopped without progress and left more tets over the bound than "
               "it started from (by default refine stops there, exit 1, stop.reason 'gave up')");
  std::string engine = "pam";
  app.add_option("--engine", engine, "pam, or tetgen: TetGen 1.5's -r -q on the same tet mesh, for comparison")
      ->check(CLI::IsMember({"pam", "tetgen"}))
      ->capture_default_str();
  bool packing = false;
  pam::refine::PackingFlags pf;
  app.add_flag("--packing", packing,
               "sphere-packing maintenance instead of refinement: fill the gaps of the packing B(p, gns(p)/2), "
               "then remove the nodes whose balls overlap (docs/packing.md)");
  auto* beta_opt = app.add_option("--beta", pf.options.bounds.beta,
                                  "--packing: a gap is a point whose ball of radius BETA x gns / 2 meets no node's ball")
                       ->check(pam::cli::positive_number())
                       ->capture_default_str();
  auto* overlap_opt =
      app.add_option("--overlap", pf.options.bounds.overlap,
                     "--packing: two neighbours overlap when closer than A x the sum of their radii (coarsen's "
                     "short edge)")
          ->check(pam::cli::number_in(0.0, 1.0))
          ->capture_default_str();
  auto* size_from_opt =
      app.add_option("--size-from", pf.size_from,
                     "--packing: the spacing is the mesh the input was copied from, its mean edge length at each "
                     "node (the same node ids, as coarsen --size-from)")
          ->excludes(size_opt)
          ->excludes(field_opt);
  pam::cli::add_threads_flag(app, ro.threads, "measuring the input's tets");
  app.add_option("--lineage", lineage_path, "write where each node and element came from (pam.lineage/1: JSON, or VTK arrays on the output "
                 "mesh when FILE ends in .vtk)");

  return pam::cli::run("refine", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("refine", o);
    ro.swap = !no_swap;
    ro.insert = !no_insert;
    ro.sliver = !no_sliver;
    ro.give_up = !keep_going;
    ro.report_quality = !o.json.empty();
    if (pam::cli::missing_output(log, o, "no output mesh; give -o OUT")) return pam::cli::kUsage;
    if (!vt_path.empty() && o.model.empty()) {
      log.error("--vt needs --model (the design model it is built on)");
      return pam::cli::kUsage;
    }
    if (ro.size_map.gradation > 0 && size_field_path.empty() && size_array.empty()) {
      log.error("--size-gradation needs a size map (--size-field or --size-array)");
      return pam::cli::kUsage;
    }
    if (!size_field_out.empty() && size_field_path.empty() && size_array.empty() && !packing) {
      log.error("--size-field-out needs a size map (--size-field or --size-array)");
      return pam::cli::kUsage;
    }
    if (!packing && (beta_opt->count() > 0 || overlap_opt->count() > 0 || size_from_opt->count() > 0)) {
      log.error("--beta, --overlap and --size-from need --packing");
      return pam::cli::kUsage;
    }
    if (packing && (no_swap || no_insert)) {
      log.error("--no-swap and --no-insert do not apply to --packing (its insertions and flips are its method)");
      return pam::cli::kUsage;
    }
    if (packing && engine != "pam") {
      log.error("--packing runs pam's own engines, not --engine " + engine);
      return pam::cli::kUsage;
    }
    if (packing && ro.size <= 0 && size_field_path.empty() && size_array.empty() && pf.size_from.empty()) {
      log.error("--packing needs a spacing: --size, --size-field, --size-array or --size-from");
      return pam::cli::kUsage;
    }
    if (packing && !size_array.empty() && !pf.size_from.empty()) {
      log.error("--size-array and --size-from do not go together");
      return pam::cli::kUsage;
    }
    pam::format_for_path(o.output, o.format);  // fail before any work

    // The design model (and its mesh model) loads on a second thread while
    // the mesh is read and, on the tet engine, while refine builds the
    // mesh's adjacency and quality, which need no model (refine_tets asks
    // for it when insertion begins).
    std::optional<pam::cli::ModelLoading> loading;
    if (!o.model.empty()) loading.emplace(o.model, pam::cli::ModelLoading::What::MeshModel, vt_path);
    // wait() first: an error in the mesh model stops refine before the
    // design model's notes are logged, as it always has (smooth logs them).
    const auto model_when_needed = [&]() -> const pam::MeshModel* {
      if (!loading) return nullptr;
      loading->wait();
      return loading->get(log).mesh_model.get();
    };

    std::vector<std::string> warnings;
    pam::ReadOptions ropt;
    ropt.threads = ro.threads;  // the read's checks; the same mesh for any count
    ropt.format = o.input_format;
    const pam::Mesh mesh = pam::read_mesh(o.input(), ropt, &warnings);
    for (const std::string& w : warnings) log.warn(w);
    read_size_map(mesh, o.input(), size_field_path, size_array, ro);

    if (packing) {
      pf.options.spacing.size = ro.size;
      pf.options.spacing.size_map = ro.size_map;
      pf.options.radius_edge = ro.radius_edge;
      pf.options.min_dihedral = ro.sliver ? ro.min_dihedral : 0.0;
      pf.options.max_insertions = ro.max_insertions;
      pf.options.threads = ro.threads;
      pf.spacing_source = ro.size > 0                ? "size " + pam::cli::number_text(ro.size)
                          : !ro.size_map.empty()     ? ro.size_map.source
                                                     : "size-from " + pf.size_from;
      const pam::refine::EngineRun run{o, log, mesh, model_when_needed(), lineage_path, size_field_out};
      return pam::refine::run_packing(run, pf);
    }
    // Dispatch on what the mesh holds: tetrahedra go to the tet engine,
    // triangle-only meshes to the triangle engine.
    const bool tets = !mesh.block(pam::ElementType::Tetrahedron).empty();
    if (engine == "tetgen" || !tets) {
      const pam::refine::EngineRun run{o, log, mesh, model_when_needed(), lineage_path, size_field_out};
      if (engine == "tetgen") return pam::refine::run_tetgen_engine(run, ro);
      if (!mesh.block(pam::ElementType::Triangle).empty()) return pam::refine::run_triangle_engine(run, ro);
      pam::throw_bad_input("cannot refine", o.input(), 0, "no tetrahedra or triangles to refine");
    }
    log.progress("refining " + o.input());
    const pam::refine::RefineResult result = pam::cli::naming_input(
        "cannot refine", o.input(), [&] { return pam::refine::refine_tets(mesh, model_when_needed, ro); });
    // A model refine had no use for is still read to the end: a bad one is
    // bad input whatever the mesh needed.
    model_when_needed();
    const pam::refine::RefineStats& s = result.stats;
    const int exit_code = s.target_met ? pam::cli::kDone : pam::cli::kCheckFailed;

    pam::WriteOptions wopt;
    wopt.format = o.format;
    pam::OutputSet outputs;  // all or nothing
    pam::write_mesh(result.mesh, o.output, wopt, outputs);
    if (!size_field_out.empty())
      outputs.add(size_field_out, pam::medit_sol_scalars_text(result.mesh.dimension, result.node_size));
    if (!lineage_path.empty())
      pam::lineage::write_lineage(outputs, lineage_path,
                                  pam::lineage::with_insertions("refine", mesh, result.mesh, result.insertions,
                                                                result.element_source),
                                  result.mesh, pam::cli::lineage_write_options(o));
    if (!o.json.empty()) {
      pam::refine::RefineReportInput ri{o.input(), o.output, o.model, exit_code, &mesh, &result, &ro};
      outputs.add(o.json, pam::refine::refine_report(ri).dump(2) + "\n");
    }
    outputs.commit();
    using pam::cli::number_text;
    log.info(o.input() + ": " + std::to_string(s.bad_before) + " tets over radius-edge " + number_text(ro.radius_edge) +
             ", " + std::to_string(s.insertions()) + " insertions (" + std::to_string(s.insertions_interior) +
             " interior, " + std::to_string(s.insertions_face) + " boundary face, " +
             std::to_string(s.insertions_edge) + " boundary edge), " + std::to_string(s.bad_after) + " over after; " +
             std::to_string(s.kept) + " of " + std::to_string(mesh.block(pam::ElementType::Tetrahedron).size()) +
             " tets kept");
    if (!s.target_met) {
      // What is left, bound by bound, with the worst value, and why insertion stopped.
      std::string left;
      const auto add = [&left](const std::string& part) { left += (left.empty() ? "" : ", ") + part; };
      if (s.bad_after > 0)
        add(std::to_string(s.bad_after) + " tets over radius-edge " + number_text(ro.radius_edge) + " (worst " +
            number_text(s.worst_radius_edge_after) + ")");
      if (s.oversized_after > 0)
        add(std::to_string(s.oversized_after) + " with an edge over 1.5 x its size (worst " +
            number_text(1.5 * s.worst_size_ratio_after) + " x)");
      if (s.slivers_after > 0)
        add(std::to_string(s.slivers_after) + " tets with a dihedral below " + number_text(ro.min_dihedral) +
            " deg (worst " + number_text(s.worst_min_dihedral_after) + ")");
      std::string why = pam::refine::refine_stop_name(s.stop);
      if (s.stop == pam::refine::RefineStop::GaveUp)
        why += " (the early stop left more tets over the bound than the " + std::to_string(s.bad_before) +
               " it began with: the copy is too far from its model to refine; sliver removal and the floor repair "
               "not run, --keep-going runs them)";
      log.warn("target not met: " + left + "; insertion stopped: " + why);
    }
    return exit_code;
  });
}
