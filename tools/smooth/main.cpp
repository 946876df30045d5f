// smooth: better node positions, same connectivity (paper §4.2). Boundary
// nodes move on their model entities and are projected back onto the design
// geometry; vertices never move; no valid element is ever inverted.

#include <optional>
#include <string>
#include <vector>

#include "common/model_loading.h"
#include "common/number_text.h"
#include "common/tool.h"
#include "core/file_bytes.h"
#include "core/output_set.h"
#include "io/mesh_io.h"
#include "lineage/lineage.h"
#include "lineage/lineage_file.h"
#include "quality/requirement.h"
#include "smooth/smooth.h"
#include "smooth/smooth_report.h"
#include "smooth/smooth_run.h"
#include "vt/mesh_model.h"

int main(int argc, char** argv) {
  CLI::App app{"smooth: move the nodes of a mesh to better positions, keeping its connectivity (paper §4.2).\n"
               "  smooth -i MESH --model MODEL [--vt VT.json] -o OUT [--method laplace|smart|optimize|regularized]\n"
               "         [--untangler regularized|beta] [--untangling-epsilon E] [--iterations N] [--only-below EXPR]\n"
               "         [--changed-from REF] [--figures FIGURES] [--layers K] [--keep EXPR]... [--lineage FILE] [--json REPORT]\n"
               "Boundary nodes slide on the model entity they are classified on and are projected onto its\n"
               "geometry; model vertices never move; a move that would invert an element is refused.\n"
               "Exit 1 when inverted elements remain (the mesh is written so it can be inspected)."};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o);
  std::string vt_path, method_name = "optimize", changed_from, lineage_path, untangler = "regularized";
  std::vector<std::string> keep_exprs, only_below_exprs;
  int iterations = 10, layers = 0;
  int threads = 1;
  double relaxation = 0.5, untangling_epsilon = 0.01;
  bool timing = false;
  app.add_option("--vt", vt_path, "mesh model (.vt.json) over the design model; default: the design model itself");
  app.add_option("--method", method_name,
                 "laplace (global Laplacian), smart (a move is kept only if the worst element around the node "
                 "improves), optimize (local mean-ratio optimisation), regularized (the regularized untangler's "
                 "objective over every node)")
      ->capture_default_str()
      ->check(CLI::IsMember({"laplace", "smart", "optimize", "regularized"}));
  app.add_option("--untangler", untangler,
                 "where elements are inverted, first: regularized (simultaneous untangling and smoothing, "
                 "Escobar et al.) or beta (Knupp's untangle beta, tangled patches only)")
      ->capture_default_str()
      ->check(CLI::IsMember({"regularized", "beta"}));
  app.add_option("--untangling-epsilon", untangling_epsilon,
                 "regularized untangler and method: Escobar et al.'s eps, as a fraction of the cubed (squared in "
                 "2D) mean edge length around each node")
      ->capture_default_str()
      ->check(pam::cli::positive_number());
  app.add_option("--iterations", iterations, "sweeps over the nodes (each stops early when nothing moves)")
      ->capture_default_str()
      ->check(pam::cli::non_negative_number());
  app.add_option("--relaxation", relaxation, "laplace/smart: fraction of the way to the neighbours' centroid")
      ->capture_default_str()
      ->check(pam::cli::number_in(0.0, 1.0));
  app.add_option("--only-below", only_below_exprs,
                 "smooth only the elements this holds for, e.g. \"mean_ratio<0.3\" (tets) or \"shape<0.3\" "
                 "(any type; names as `quality --list-metrics`), plus inverted ones; repeatable: where any holds")
      ->allow_extra_args(false);
  std::string figures_path;
  app.add_option("--figures", figures_path,
                 "the input's figures file (reassign --figures, quality --figures-out): --only-below takes the "
                 "elements' figures from it instead of measuring them");
  app.add_option("--changed-from", changed_from,
                 "smooth only the elements that are not elements of REF, a mesh with the same node numbering "
                 "(refine's input: refine keeps the old node ids and appends new ones), or whose nodes moved; "
                 "with --only-below, the union of both regions");
  app.add_option("--layers", layers,
                 "with --only-below or --changed-from: rings of neighbouring elements added to the region")
      ->capture_default_str()
      ->check(pam::cli::non_negative_number());
  app.add_option("--keep", keep_exprs,
                 "refuse every move (untangling aside) that makes an element around the moved node break EXPR, "
                 "or, where some already break it, makes the worst of them worse; repeatable; syntax of "
                 "`quality --require`, e.g. \"radius_edge<=2.5\"")
      ->allow_extra_args(false);
  app.add_option("--lineage", lineage_path,
                 "write which nodes moved (pam.lineage/1: every node and element keeps its id): JSON, or VTK "
                 "arrays on the output mesh when FILE ends in .vtk");
  app.add_flag("--timing", timing, "add the run time to the report (off: reports are byte-identical)");
  pam::cli::add_threads_flag(app, threads, "--method optimize and regularized, and untangling");

  return pam::cli::run("smooth", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("smooth", o);
    if (pam::cli::missing_output(log, o, "no output mesh; give -o OUT")) return pam::cli::kUsage;
    if (o.model.empty()) {
      log.error("no model; give --model MODEL, the design model's geometry mesh (run 'smooth --help' for usage)");
      return pam::cli::kUsage;
    }
    if (relaxation <= 0) {
      log.error("--relaxation must be in (0, 1], got " + pam::cli::number_text(relaxation));
      return pam::cli::kUsage;
    }
    std::vector<pam::Requirement> region;
    for (const std::string& e : only_below_exprs) {
      region.push_back(pam::parse_requirement(e));
      if (region.back().subject != pam::RequirementSubject::Metric) {
        log.error("--only-below needs a metric, e.g. \"mean_ratio<0.3\"; '" + e + "' is a count");
        return pam::cli::kUsage;
      }
    }
    std::vector<pam::Requirement> keep;
    for (const std::string& e : keep_exprs) keep.push_back(pam::parse_requirement(e));
    pam::format_for_path(o.output, o.format);  // fail before any work
    if (pam::lineage::lineage_path_is_vtk(lineage_path)) pam::format_for_path(lineage_path);

    // The model loads on a second thread while the mesh is read and while
    // the run finds what needs the mesh only (smooth/smooth_run.h).
    pam::cli::ModelLoading loading(o.model, pam::cli::ModelLoading::What::MeshModel, vt_path);
    std::vector<std::string> warnings;
    pam::ReadOptions ropt;
    ropt.threads = threads;  // the read's checks; the same mesh for any count
    ropt.format = o.input_format;
    pam::Mesh input = pam::read_mesh(o.input(), ropt, &warnings);
    for (const std::string& w : warnings) log.warn(w);
    // The run smooths `input` in place; the lineage compares with what it was.
    std::optional<pam::Mesh> original;
    if (!lineage_path.empty()) original = input;

    pam::smooth::SmoothRunOptions run_options;
    pam::smooth::SmoothOptions& sopt = run_options.smoothing;
    sopt.method = *pam::smooth::smooth_method_from_name(method_name);
    sopt.iterations = iterations;
    sopt.untangler = *pam::smooth::untangler_from_name(untangler);
    sopt.untangling_epsilon = untangling_epsilon;
    sopt.relaxation = relaxation;
    sopt.layers = layers;
    sopt.measure_time = timing;
    sopt.threads = threads;
    sopt.keep = keep;
    run_options.only_below = region;
    run_options.changed_from = changed_from;
    run_options.input_figures = figures_path;
    pam::smooth::SmoothRun run(
        input, [&]() -> const pam::MeshModel& { return *loading.get(log).mesh_model; }, run_options);
    for (const std::string& w : run.reference_warnings()) log.warn(w);
    const pam::smooth::NodeEntities& entities = run.entities();
    if (entities.pinned_boundary)
      log.warn(std::to_string(entities.pinned_boundary) +
               " boundary or interface nodes have no boundary element to classify them; they are kept fixed");
    if (entities.pinned_conflicts)
      log.warn(std::to_string(entities.pinned_conflicts) + " nodes lie on two entities at once; they are kept fixed");
    if (entities.matched_derived)
      log.verbose(std::to_string(entities.matched_derived) +
                  " nodes of derived model edges were matched to the nearest edge of the model");
    run.constrain();
    log.progress("smoothing " + o.input() + " (" + method_name + ")");
    const pam::smooth::SmoothReport r = run.smooth(input);

    const bool tangled = r.after.inverted > 0;
    const int exit_code = tangled ? pam::cli::kCheckFailed : pam::cli::kDone;
    std::string json_text;
    if (!o.json.empty()) {
      const pam::smooth::SmoothReportInputs in{.input = o.input(),
                                               .output = o.output,
                                               .model = o.model,
                                               .vt = vt_path,
                                               .iterations = iterations,
                                               .only_below = only_below_exprs,
                                               .changed_from = changed_from,
                                               .layers = layers,
                                               .keep = keep_exprs,
                                               .exit_code = exit_code};
      json_text = pam::smooth::smooth_report(r, entities, input.node_count(), in).dump(2) + "\n";
    }

    pam::WriteOptions wopt;
    wopt.format = o.format;
    pam::OutputSet outputs;  // all or nothing
    pam::write_mesh(input, o.output, wopt, outputs);
    if (original) {
      pam::lineage::write_lineage(outputs, lineage_path, pam::lineage::same_connectivity("smooth", *original, input),
                                  input, pam::cli::lineage_write_options(o));
    }
    if (!o.json.empty()) outputs.add(o.json, json_text);
    outputs.commit();

    using pam::cli::number_text;
    log.info(o.input() + ": " + std::to_string(r.nodes_moved) + " of " + std::to_string(input.node_count()) +
             " nodes moved (" + method_name + ", " + std::to_string(r.sweeps) + " sweeps)");
    log.info("  mean ratio: worst " + number_text(r.before.worst_mean_ratio) + " -> " +
             number_text(r.after.worst_mean_ratio) + ", mean " + number_text(r.before.mean_mean_ratio) + " -> " +
             number_text(r.after.mean_mean_ratio));
    log.info("  inverted: " + std::to_string(r.before.inverted) + " -> " + std::to_string(r.after.inverted));
    if (tangled) log.warn(pam::smooth::inverted_summary(r));
    return exit_code;
  });
}
