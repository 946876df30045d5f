// quality: measure a mesh, gate on requirements, write a report, the mesh with
// per-element metric arrays and an SVG histogram (ARCHITECTURE §3, §4).

#include <filesystem>
#include <future>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include "common/number_text.h"
#include "common/tool.h"
#include "core/file_bytes.h"
#include "core/output_set.h"
#include "io/mesh_io.h"
#include "quality/element_figures.h"
#include "quality/mesh_quality.h"
#include "quality/metric_catalog.h"
#include "quality/metric_selection.h"
#include "quality/quality_gate.h"
#include "quality/quality_plot.h"
#include "quality/quality_report.h"
#include "quality/requirement.h"

namespace {

using pam::cli::number_text;

void print_summary(const pam::cli::Log& log, const pam::MeasuredMesh& m) {
  const pam::MeshQuality& q = *m.quality;
  std::string counts = std::to_string(m.mesh->node_count()) + " nodes";
  for (pam::ElementType t : pam::kAllElementTypes)
    if (q.of(t).count) counts += ", " + std::to_string(q.of(t).count) + " " + pam::element_type_plural(t);
  log.info(m.path + ": " + counts);
  for (const pam::MetricDefinition& d : pam::metric_definitions()) {
    if (!d.main) continue;
    const std::vector<double>* v = q.of(d.type).find(d.metric);
    if (!v || v->empty()) continue;
    const pam::Stats s = pam::stats(*v);
    log.info(std::string("  ") + pam::element_type_plural(d.type) + " " + pam::metric_name(d.metric) + ": min " +
             number_text(s.min) + ", median " + number_text(s.median) + ", max " + number_text(s.max));
  }
  log.info("  inverted " + std::to_string(q.inverted) + ", degenerate " + std::to_string(q.degenerate));
  for (const pam::RequirementResult& r : m.requirements) {
    if (r.passed)
      log.info("  requirement " + r.requirement.expr + ": passed");
    else
      log.info("  requirement " + r.requirement.expr + ": FAILED (" + std::to_string(r.failing) + " of " +
               std::to_string(r.evaluated) + " elements, worst " + number_text(r.worst) + ")");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quality: measure the elements of a mesh, gate on requirements, report.\n"
               "  quality -i MESH [-i MESH2] [-o MESH_WITH_METRICS] [--json FILE|-] [--plot FILE.svg]\n"
               "          [--metrics a,b,c] [--require EXPR]... [--by-ref] [--size H] [--list-metrics]\n"
               "          [--figures-out FIGURES] [--reuse-figures FIGURES [--figures-of MESH]]"};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o, {.output = true, .model = false, .many_inputs = true, .input_required = false});
  std::string plot;
  std::vector<std::string> metric_names;
  std::vector<std::string> requirement_texts;
  bool by_ref = false;
  bool list_metrics = false;
  double size = 0;
  app.add_option("--plot", plot, "write an SVG histogram of the chosen metrics (before/after with two inputs)");
  app.add_option("--metrics", metric_names, "metrics to compute, comma separated (default: all that apply)")
      ->delimiter(',');
  app.add_option("--require", requirement_texts,
                 "quality gate, e.g. \"radius_edge<=2.5\", \"min_dihedral>=10\", \"inverted==0\"; an element-type "
                 "qualifier (edge, tri, quad, tet, hex) narrows it: \"hex:scaled_jacobian>=0.2\" (repeatable; "
                 "exit 1 when one fails)");
  app.add_flag("--by-ref", by_ref, "add per-ref summaries to the report");
  app.add_option("--size", size, "target edge length H for size_max/size_min (edge length / H)")
      ->check(pam::cli::positive_number());
  std::string figures_out, reuse_figures, figures_of;
  app.add_option("--figures-out", figures_out,
                 "write every element's figures (not the sizing metrics') to FIGURES, for a later --reuse-figures");
  app.add_option("--reuse-figures", reuse_figures,
                 "take the figures of the elements unchanged since the mesh FIGURES was measured on (--figures-of) "
                 "from FIGURES instead of measuring them; the same numbers, fewer measured");
  app.add_option("--figures-of", figures_of,
                 "the mesh --reuse-figures's file was measured on (default: the input itself)");
  app.add_flag("--list-metrics", list_metrics, "print every metric with its formula, range and ideal value, and exit");
  int threads = 1;
  pam::cli::add_threads_flag(app, threads, "measuring the elements");

  return pam::cli::run("quality", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("quality", o);
    if (list_metrics) {
      std::cout << pam::metric_catalog_text();
      return pam::cli::kDone;
    }
    if (o.inputs.empty()) {
      log.error("no input mesh; give -i MESH (run 'quality --help' for usage)");
      return pam::cli::kUsage;
    }
    if (o.inputs.size() > 2) {
      log.error("at most two inputs (before and after); got " + std::to_string(o.inputs.size()));
      return pam::cli::kUsage;
    }
    if (!o.output.empty() && o.inputs.size() > 1) {
      log.error("-o writes one mesh: give a single -i with -o");
      return pam::cli::kUsage;
    }
    if (!o.output.empty()) pam::format_for_path(o.output, o.format);  // fail before any work
    if ((!reuse_figures.empty() || !figures_out.empty()) && o.inputs.size() > 1) {
      log.error("--reuse-figures and --figures-out are for a single -i");
      return pam::cli::kUsage;
    }
    if (!figures_of.empty() && reuse_figures.empty()) {
      log.error("--figures-of names the mesh of --reuse-figures's file: give --reuse-figures too");
      return pam::cli::kUsage;
    }

    std::vector<pam::Requirement> requirements;
    for (const std::string& text : requirement_texts) requirements.push_back(pam::parse_requirement(text));
    pam::QualityOptions qopt;
    qopt.metrics = pam::metrics_from_names(metric_names);
    qopt.required = pam::gated_metrics(requirements);
    qopt.size = size;
    qopt.threads = threads;

    pam::WriteOptions wopt;
    wopt.format = o.format;
    wopt.vtk_binary = o.vtk_binary;
    std::vector<pam::Mesh> meshes;
    std::vector<pam::MeshQuality> qualities;
    meshes.reserve(o.inputs.size());
    qualities.reserve(o.inputs.size());
    // A format without cell data (MEDIT) gets the mesh as read, so it is
    // written on a second thread while the elements are measured, into a
    // temporary file committed only at the end (writing the ASCII text is a
    // large part of the final gate: docs/pipeline.md). Declared after
    // `meshes`, which the writer reads: on an error the writer is waited
    // for, then the temporary file removed. Every output goes into
    // `outputs`, renamed into place together at the end (all or nothing).
    pam::OutputSet outputs;
    std::future<void> early_writing;
    for (const std::string& path : o.inputs) {
      std::vector<std::string> warnings;
      pam::ReadOptions ropt;
      ropt.threads = threads;  // the read's checks; the same mesh for any count
      ropt.format = o.input_format;
      meshes.push_back(pam::read_mesh(path, ropt, &warnings));
      for (const std::string& w : warnings) log.warn(w);
      if (!o.output.empty() && o.output != "-" && threads > 1) {
        const pam::MeshFormat format = pam::format_for_path(o.output, o.format);
        if (!pam::stores_cell_data(format)) {
          early_writing = std::async(std::launch::async, [&mesh = meshes.back(), format, &wopt, &file = outputs.open(o.output)] {
            pam::write_mesh_to(mesh, format, wopt, file);
          });
        }
      }
      log.progress("measuring " + path);
      if (reuse_figures.empty()) {
        qualities.push_back(pam::mesh_quality(meshes.back(), qopt, path));
        continue;
      }
      // The earlier figures, and the mesh they were measured on (the input
      // itself unless --figures-of names another), which must be the one
      // they were measured on.
      const pam::StoredFigures stored(reuse_figures);
      std::optional<pam::Mesh> other;
      std::error_code same_error;
      // The same file under another name (the pipeline's repaired mesh is
      // a hard link) is not read twice.
      if (!figures_of.empty() && figures_of != path && !std::filesystem::equivalent(figures_of, path, same_error)) {
        std::vector<std::string> other_warnings;
        pam::ReadOptions oopt;
        oopt.format = o.input_format;
        // Only compared with, element by element, so an element listed
        // twice is not looked for (io/mesh_io.h).
        oopt.check_repeated_elements = false;
        other = pam::read_mesh(figures_of, oopt, &other_warnings);
      }
      const pam::EarlierFigures earlier =
          stored.figures_of(other ? *other : meshes.back(), other ? figures_of : path);
      qualities.push_back(pam::mesh_quality(meshes.back(), qopt, path, &earlier));
    }

    std::vector<pam::MeasuredMesh> measured;
    bool passed = true;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      measured.push_back(pam::gate_mesh(o.inputs[k], meshes[k], qualities[k], requirements));
      for (const pam::RequirementResult& r : measured.back().requirements)
        if (pam::measures_nothing(r))
          log.warn("requirement '" + r.requirement.expr + "' measures no element of " + o.inputs[k]);
      passed = passed && pam::gates_passed(measured.back());
    }
    const int exit_code = passed ? pam::cli::kDone : pam::cli::kCheckFailed;

    // Everything is computed before anything is committed, so a failure
    // leaves no fresh-looking output behind.
    std::string json_text;
    if (!o.json.empty()) {
      pam::QualityReportOptions ropt;
      ropt.output = o.output;
      ropt.exit_code = exit_code;
      ropt.by_ref = by_ref;
      ropt.threads = threads;
      ropt.figures_from = reuse_figures;
      json_text = pam::quality_report(measured, ropt).dump(2) + "\n";
    }
    std::string svg_text;
    if (!plot.empty()) svg_text = pam::quality_plot_svg(measured, qopt.metrics);
    if (early_writing.valid()) {
      early_writing.get();
    } else if (!o.output.empty()) {
      pam::Mesh with_metrics = meshes.front();
      pam::add_quality_arrays(with_metrics, qualities.front());
      pam::write_mesh(with_metrics, o.output, wopt, outputs);
    }
    if (!o.json.empty()) outputs.add(o.json, json_text);
    if (!plot.empty()) outputs.add(plot, svg_text);
    if (!figures_out.empty()) pam::write_figures(outputs.open(figures_out), meshes.front(), qualities.front());
    outputs.commit();

    // Its lines are all info, hidden by -q; its medians are selections over
    // a copy of each metric, measurable at large sizes (docs/pipeline.md),
    // not worth making then.
    if (!o.quiet)
      for (const pam::MeasuredMesh& m : measured) print_summary(log, m);
    return exit_code;
  });
}
