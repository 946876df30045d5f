// smooth: better node positions, same connectivity (paper §4.2). Boundary
// nodes move on their model entities and are projected back onto the design
// geometry; vertices never move; no valid element is ever inverted.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "common/tool.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "io/mesh_io.h"
#include "mesh/classification.h"
#include "mesh/working_order.h"
#include "model/design_model.h"
#include "model/mesh_model.h"
#include "quality/mesh_quality.h"
#include "quality/requirement.h"
#include "smooth/changed_elements.h"
#include "smooth/model_constraints.h"
#include "smooth/node_entities.h"
#include "smooth/smooth.h"
#include "vt/virtual_topology.h"

namespace {

using nlohmann::ordered_json;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The elements --only-below names, as one flag per mesh element in
// cell-data order, measured with the quality library so that the metric
// names and definitions are those of `quality --list-metrics`.
std::vector<std::uint8_t> cells_matching(const pam::Mesh& mesh, const pam::Requirement& r) {
  pam::QualityOptions q;
  q.metrics = {r.metric};
  const pam::MeshQuality quality = pam::mesh_quality(mesh, q);
  std::vector<std::uint8_t> cells(mesh.element_count(), 0);
  for (pam::ElementType t : pam::kAllElementTypes) {
    const std::vector<double>* values = quality.of(t).find(r.metric);
    if (!values) continue;
    const std::size_t offset = mesh.cell_offset(t);
    for (std::size_t e = 0; e < values->size(); ++e) cells[offset + e] = pam::compare((*values)[e], r.op, r.bound);
  }
  return cells;
}

ordered_json summary_json(const pam::smooth::QualitySummary& s) {
  ordered_json j;
  j["elements"] = s.elements;
  j["inverted"] = s.inverted;
  j["worst_mean_ratio"] = s.worst_mean_ratio;
  j["mean_mean_ratio"] = s.mean_mean_ratio;
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"smooth: move the nodes of a mesh to better positions, keeping its connectivity (paper §4.2).\n"
               "  smooth -i MESH --model MODEL [--vt VT.json] -o OUT [--method laplace|smart|optimize]\n"
               "         [--iterations N] [--only-below EXPR] [--changed-from REF] [--layers K]\n"
               "         [--keep EXPR]... [--json REPORT]\n"
               "Boundary nodes slide on the model entity they are classified on and are projected onto its\n"
               "geometry; model vertices never move; a move that would invert an element is refused.\n"
               "Exit 1 when inverted elements remain (the mesh is written so it can be inspected)."};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o);
  std::string vt_path, method_name = "optimize", only_below, changed_from;
  std::vector<std::string> keep_exprs;
  int iterations = 10, layers = 0;
  int threads = 1;
  double relaxation = 0.5;
  bool timing = false;
  app.add_option("--vt", vt_path, "mesh model (.vt.json) over the design model; default: the design model itself");
  app.add_option("--method", method_name,
                 "laplace (global Laplacian), smart (a move is kept only if the worst element around the node "
                 "improves), optimize (local mean-ratio optimisation)")
      ->capture_default_str()
      ->check(CLI::IsMember({"laplace", "smart", "optimize"}));
  app.add_option("--iterations", iterations, "sweeps over the nodes (each stops early when nothing moves)")
      ->capture_default_str()
      ->check(pam::cli::non_negative_number());
  app.add_option("--relaxation", relaxation, "laplace/smart: fraction of the way to the neighbours' centroid")
      ->capture_default_str()
      ->check(pam::cli::number_in(0.0, 1.0));
  app.add_option("--only-below", only_below,
                 "smooth only the elements this holds for, e.g. \"mean_ratio<0.3\" (tets) or \"shape<0.3\" "
                 "(any type; names as `quality --list-metrics`), plus inverted ones");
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
  app.add_flag("--timing", timing, "add the run time to the report (off: reports are byte-identical)");
  pam::cli::add_threads_flag(app, threads, "--method optimize");

  return pam::cli::run("smooth", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("smooth", o);
    if (o.output.empty()) {
      log.error("no output mesh; give -o OUT (run 'smooth --help' for usage)");
      return pam::cli::kUsage;
    }
    if (o.model.empty()) {
      log.error("no model; give --model MODEL, the design model's geometry mesh (run 'smooth --help' for usage)");
      return pam::cli::kUsage;
    }
    if (relaxation <= 0) {
      log.error("--relaxation must be in (0, 1], got " + fmt(relaxation));
      return pam::cli::kUsage;
    }
    std::optional<pam::Requirement> region;
    if (!only_below.empty()) {
      region = pam::parse_requirement(only_below);
      if (region->subject != pam::RequirementSubject::Metric) {
        log.error("--only-below needs a metric, e.g. \"mean_ratio<0.3\"; '" + only_below + "' is a count");
        return pam::cli::kUsage;
      }
    }
    std::vector<pam::Requirement> keep;
    for (const std::string& e : keep_exprs) keep.push_back(pam::parse_requirement(e));
    pam::format_for_path(o.output, o.format);  // fail before any work

    // The design model loads on a second thread while the mesh is read and
    // renumbered: neither needs the other. An error in the mesh is still
    // the one reported first (the model's waits in its future).
    std::vector<std::string> notes;
    std::future<pam::DesignModel> loading =
        std::async(std::launch::async, [&] { return pam::DesignModel::load(o.model, &notes); });
    std::vector<std::string> warnings;
    pam::ReadOptions ropt;
    ropt.format = o.input_format;
    pam::Mesh input = pam::read_mesh(o.input(), ropt, &warnings);
    for (const std::string& w : warnings) log.warn(w);
    // The smoothing runs on a copy in a numbering of its own, for memory
    // locality (mesh/working_order.h); the output keeps the input's.
    const pam::WorkingOrder order(input);
    // The boundary nodes and the changed elements need only the meshes:
    // found while the model loads, the changed elements (a read of the
    // reference and a serial pass) beside the classification and the
    // boundary flags. An error here is reported after the model's and the
    // mesh model's, in the order the inputs are named.
    std::vector<std::uint8_t> changed;
    std::vector<std::string> reference_warnings;
    std::exception_ptr reference_error;
    std::future<void> comparing;
    if (!changed_from.empty())
      comparing = std::async(std::launch::async, [&] {
        try {
          const pam::Mesh reference = pam::read_mesh(changed_from, pam::ReadOptions{}, &reference_warnings);
          changed = order.cells_to_working(pam::smooth::changed_cells(input, reference));
        } catch (...) {
          reference_error = std::current_exception();
        }
      });
    pam::Mesh mesh = order.renumbered(input);
    const pam::Classification classification = pam::node_classification(mesh);
    const std::vector<std::uint8_t> on_boundary = pam::smooth::boundary_nodes(mesh, threads);
    if (comparing.valid()) comparing.get();
    const pam::DesignModel design = loading.get();
    for (const std::string& n : notes) log.verbose(n);
    const pam::MeshModel model = vt_path.empty()
                                     ? pam::MeshModel(design)
                                     : pam::MeshModel(design, pam::read_virtual_topology(vt_path), vt_path);
    if (reference_error) std::rethrow_exception(reference_error);
    for (const std::string& w : reference_warnings) log.warn(w);

    const pam::smooth::NodeEntities entities = pam::smooth::node_entities(mesh, classification, model, on_boundary);
    if (entities.pinned_boundary)
      log.warn(std::to_string(entities.pinned_boundary) +
               " boundary or interface nodes have no boundary element to classify them; they are kept fixed");
    if (entities.pinned_conflicts)
      log.warn(std::to_string(entities.pinned_conflicts) + " nodes lie on two entities at once; they are kept fixed");
    if (entities.matched_derived)
      log.verbose(std::to_string(entities.matched_derived) +
                  " nodes of derived model edges were matched to the nearest edge of the model");
    const pam::smooth::ModelConstraints constraints(model, entities.entities, mesh.dimension == 2, &mesh);

    pam::smooth::SmoothOptions sopt;
    sopt.method = *pam::smooth::smooth_method_from_name(method_name);
    sopt.iterations = iterations;
    sopt.relaxation = relaxation;
    sopt.layers = layers;
    sopt.measure_time = timing;
    sopt.threads = threads;
    if (region) sopt.poor_cells = cells_matching(mesh, *region);
    if (!changed_from.empty()) sopt.changed_cells = std::move(changed);
    sopt.keep = keep;
    log.progress("smoothing " + o.input() + " (" + method_name + ")");
    const pam::smooth::SmoothReport r = pam::smooth::smooth_mesh(mesh, constraints, sopt);

    const bool tangled = r.after.inverted > 0;
    const int exit_code = tangled ? pam::cli::kCheckFailed : pam::cli::kDone;
    std::string json_text;
    if (!o.json.empty()) {
      ordered_json j;
      j["schema"] = "pam.report/1";
      j["tool"] = "smooth";
      j["input"] = o.input();
      j["output"] = o.output;
      j["model"] = o.model;
      j["vt"] = vt_path.empty() ? ordered_json(nullptr) : ordered_json(vt_path);
      j["status"] = tangled ? "inverted elements remain" : "done";
      j["exit_code"] = exit_code;
      j["method"] = method_name;
      j["iterations"] = iterations;
      j["only_below"] = only_below.empty() ? ordered_json(nullptr) : ordered_json(only_below);
      j["changed_from"] = changed_from.empty() ? ordered_json(nullptr) : ordered_json(changed_from);
      j["layers"] = layers;
      j["keep"] = keep_exprs;
      j["sweeps"] = r.sweeps;
      j["untangling_sweeps"] = r.untangling_sweeps;
      ordered_json nodes;
      nodes["total"] = mesh.node_count();
      nodes["moved"] = r.nodes_moved;
      nodes["movable"] = r.nodes_movable;
      for (int m = 0; m < 4; ++m)
        nodes[pam::smooth::node_motion_name(static_cast<pam::smooth::NodeMotion>(m))] = r.nodes_by_motion[m];
      nodes["pinned_boundary"] = entities.pinned_boundary;
      nodes["pinned_conflicts"] = entities.pinned_conflicts;
      j["nodes"] = nodes;
      j["elements_selected"] = r.elements_selected;
      j["changed_elements"] = changed_from.empty() ? ordered_json(nullptr) : ordered_json(r.changed_elements);
      j["moves_refused_by_keep"] = r.moves_refused_by_keep;
      j["before"] = summary_json(r.before);
      j["after"] = summary_json(r.after);
      if (r.seconds) j["seconds"] = *r.seconds;
      json_text = j.dump(2) + "\n";
    }

    pam::WriteOptions wopt;
    wopt.format = o.format;
    order.copy_positions_back(mesh, &input);
    pam::write_mesh(input, o.output, wopt);
    if (!o.json.empty()) pam::write_file_atomically(o.json, json_text);

    log.info(o.input() + ": " + std::to_string(r.nodes_moved) + " of " + std::to_string(mesh.node_count()) +
             " nodes moved (" + method_name + ", " + std::to_string(r.sweeps) + " sweeps)");
    log.info("  mean ratio: worst " + fmt(r.before.worst_mean_ratio) + " -> " + fmt(r.after.worst_mean_ratio) +
             ", mean " + fmt(r.before.mean_mean_ratio) + " -> " + fmt(r.after.mean_mean_ratio));
    log.info("  inverted: " + std::to_string(r.before.inverted) + " -> " + std::to_string(r.after.inverted));
    if (tangled) log.warn(std::to_string(r.after.inverted) + " inverted elements remain");
    return exit_code;
  });
}
