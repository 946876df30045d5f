// coarsen: edge contraction where the model shrank (paper §5.1.3;
// ARCHITECTURE §3, §4).

#include <optional>
#include <string>
#include <vector>

#include "coarsen/coarsen.h"
#include "coarsen/coarsen_lineage.h"
#include "coarsen/coarsen_report.h"
#include "coarsen/density_check.h"
#include "coarsen/density_targets.h"
#include "common/model_loading.h"
#include "common/number_text.h"
#include "common/size_from.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "core/output_set.h"
#include "io/medit_sol.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"
#include "size/size_field.h"

int main(int argc, char** argv) {
  CLI::App app{"coarsen: contract the edges that are short against their target size (paper §5.1.3),\n"
               "where a copied mesh is denser than it should be because the model shrank.\n"
               "  coarsen -i MESH [--model MODEL [--vt VT.json]] -o OUT\n"
               "          [--size H | --size-field SIZES.sol | --size-array NAME | --size-from ORIGINAL_MESH [--size-lineage L]]\n"
               "          [--min-length F] [--radius-edge B] [--min-dihedral D] [--no-swap] [--no-smooth]\n"
               "          [--no-quality-pass] [--no-relocate]\n"
               "          [--lineage FILE] [--json REPORT|-]\n"
               "  coarsen --check -i MESH [size flags | --targets TARGETS] [--min-length F] [--min-fraction P] [--json REPORT|-]\n"
               "  coarsen --targets-out TARGETS -i ORIGINAL_MESH\n"
               "An edge is short below F x its target; a collapse is applied only when the classification\n"
               "rules and the link condition allow it, it makes no long edge, its new elements are valid,\n"
               "and a cavity within B and D stays within them (one past them gets no worse than itself or\n"
               "the input's worst). Tets, planar and surface triangles. The output's nodes are renumbered\n"
               "densely; --lineage says where each went. Exit 0: no short edge left; 1: some left (output\n"
               "written and valid); 3: bad input. --check only counts the short edges (the pipeline's\n"
               "density gate): exit 0 none, 1 the mesh is over-dense; nothing but the report is written.\n"
               "--targets-out measures what --check --size-from ORIGINAL_MESH takes from the original, once for\n"
               "a design study's runs, which --check --targets reads in its place (the same counts)."};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o, {.output = true, .model = true, .many_inputs = false, .input_required = true});
  pam::coarsen::CoarsenOptions co;
  std::string vt_path, lineage_path, size_field_path, size_array, size_from_path, size_lineage_path;
  bool no_swap = false, no_smooth = false, no_quality_pass = false, no_relocate = false, check = false;
  app.add_option("--vt", vt_path, "mesh model (virtual topology) over --model, a .vt.json");
  auto* size_opt = app.add_option("--size", co.size, "H: one target edge length")->check(pam::cli::positive_number());
  auto* field_opt = app.add_option("--size-field", size_field_path,
                                   "a target size per node (MEDIT .sol, SolAtVertices, one scalar); an edge's "
                                   "target is the mean of its nodes' sizes")
                        ->excludes(size_opt);
  auto* array_opt = app.add_option("--size-array", size_array, "the same from the input's point data array NAME")
                        ->excludes(size_opt)
                        ->excludes(field_opt);
  auto* size_from_opt = app.add_option("--size-from", size_from_path,
                 "the mesh the input was copied from (same node ids): its mean edge length at each node is the "
                 "target, and an edge it had is measured against the shorter of that and its own length there "
                 "(so an edge that did not shrink is never short)")
      ->excludes(size_opt)
      ->excludes(field_opt)
      ->excludes(array_opt);
  std::string targets_path, targets_out_path;
  app.add_option("--targets", targets_path,
                 "with --check: the density targets of the mesh the input was copied from (--targets-out), "
                 "read in place of --size-from's mesh; the input must have that mesh's elements")
      ->excludes(size_opt)
      ->excludes(field_opt)
      ->excludes(array_opt)
      ->excludes(size_from_opt);
  app.add_option("--targets-out", targets_out_path,
                 "write the input's density targets (its edges, each one's target from the size at its ends "
                 "and its length, as --size-from takes them) to FILE for --check --targets, and do nothing else");
  app.add_option("--size-lineage", size_lineage_path,
                 "with --size-from: the lineage (pam.lineage/1) from that mesh to the input, when the input's "
                 "nodes are not its by id (a second change after a first: the first run's OUT/lineage.json)");
  app.add_option("--min-length", co.min_length, "F: an edge is short below F x its target (Omega_h's default)")
      ->check(pam::cli::number_in(1e-9, 1.0))
      ->capture_default_str();
  app.add_option("--radius-edge", co.radius_edge,
                 "B: a cavity within it stays within it; one past it gets no worse than itself or the input's worst")
      ->check(pam::cli::positive_number())
      ->capture_default_str();
  app.add_option("--min-dihedral", co.min_dihedral,
                 "D in degrees: the same for the smallest dihedral angle of tets")
      ->check(pam::cli::number_in(0.0, 60.0))
      ->capture_default_str();
  app.add_flag("--no-swap", no_swap, "no face swaps of the touched cavities after the collapses");
  app.add_flag("--no-smooth", no_smooth, "no smoothing of the touched nodes after the collapses");
  app.add_flag("--no-quality-pass", no_quality_pass,
               "tets: no collapses of the edges below their target of the tets past the bounds after the short edges");
  app.add_flag("--no-relocate", no_relocate,
               "tets: no collapses onto the edge's midpoint where a collapse onto either end fails on its new elements");
  app.add_flag("--check", check, "count the short edges only (exit 1: over-dense), any element type; no -o");
  double min_fraction = 0;
  app.add_option("--min-fraction", min_fraction,
                 "with --check: over-dense when more than this share of the edges are short (0: any)")
      ->check(pam::cli::number_in(0.0, 1.0))
      ->capture_default_str();
  double max_length = pam::coarsen::kDefaultMaxLength;
  app.add_option("--max-length", max_length,
                 "with --check: an edge is long over F x its target (reported: under_dense; the exit code "
                 "says over-dense only)")
      ->check(pam::cli::number_in(1.0, 1e9))
      ->capture_default_str();
  app.add_option("--lineage", lineage_path, "write where each node and element came from (pam.lineage/1: JSON, or VTK "
                 "arrays on the output mesh when FILE ends in .vtk)");
  pam::cli::add_threads_flag(app, co.threads, "tets: building the complex and listing the short edges");

  return pam::cli::run("coarsen", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("coarsen", o);
    co.swap = !no_swap;
    co.quality_pass = !no_quality_pass;
    co.relocate = !no_relocate;
    co.smooth = !no_smooth;
    if (!targets_out_path.empty()) {
      if (check || !o.output.empty() || !o.json.empty() || !targets_path.empty() || co.size > 0 ||
          !size_field_path.empty() || !size_array.empty() || !size_from_path.empty() || !size_lineage_path.empty() ||
          !o.model.empty() || min_fraction > 0 || app.count("--max-length") > 0) {
        log.error("--targets-out takes -i ORIGINAL_MESH alone (run 'coarsen --help' for usage)");
        return pam::cli::kUsage;
      }
      const pam::Mesh original = pam::read_mesh(o.input(), pam::ReadOptions{.format = o.input_format}, nullptr);
      pam::OutputSet outputs;
      pam::cli::naming_input("cannot measure the density targets of", o.input(),
                             [&] { pam::coarsen::write_density_targets(outputs.open(targets_out_path), original); });
      outputs.commit();
      log.info(o.input() + ": density targets written to " + targets_out_path);
      return pam::cli::kDone;
    }
    if (!check && min_fraction > 0) {
      log.error("--min-fraction is --check's (run 'coarsen --help' for usage)");
      return pam::cli::kUsage;
    }
    if (!check && app.count("--max-length") > 0) {
      log.error("--max-length is --check's (run 'coarsen --help' for usage)");
      return pam::cli::kUsage;
    }
    if (check && !o.output.empty()) {
      log.error("--check writes no mesh; drop -o (run 'coarsen --help' for usage)");
      return pam::cli::kUsage;
    }
    if (!check && pam::cli::missing_output(log, o, "no output mesh; give -o OUT")) return pam::cli::kUsage;
    if (!vt_path.empty() && o.model.empty()) {
      log.error("--vt needs --model (the design model it is built on)");
      return pam::cli::kUsage;
    }
    if (!targets_path.empty() && (!check || !size_lineage_path.empty())) {
      log.error("--targets is --check's, without --size-lineage (run 'coarsen --help' for usage)");
      return pam::cli::kUsage;
    }
    if (co.size <= 0 && size_field_path.empty() && size_array.empty() && size_from_path.empty() && targets_path.empty()) {
      log.error("no target size: give --size, --size-field, --size-array, --size-from or --targets (run 'coarsen --help' for usage)");
      return pam::cli::kUsage;
    }
    if (!check) pam::format_for_path(o.output, o.format);  // fail before any work

    std::optional<pam::cli::ModelLoading> loading;
    if (!o.model.empty()) loading.emplace(o.model, pam::cli::ModelLoading::What::MeshModel, vt_path);

    std::vector<std::string> warnings;
    pam::ReadOptions ropt;
    ropt.format = o.input_format;
    ropt.threads = co.threads;  // the read's checks; the same mesh for any count
    // The targets first: a file that is not one fails before the mesh is read.
    std::optional<pam::coarsen::StoredDensityTargets> targets;
    if (!targets_path.empty()) targets.emplace(targets_path);
    const pam::Mesh mesh = pam::read_mesh(o.input(), ropt, &warnings);
    for (const std::string& w : warnings) log.warn(w);
    if (!size_field_path.empty()) {
      co.size_map.sizes = pam::read_medit_sol_scalars(
          size_field_path, {.expected_count = static_cast<std::int64_t>(mesh.node_count()), .positive = true});
      co.size_map.source = size_field_path;
    } else if (!size_array.empty()) {
      co.size_map.sizes = pam::sizing::size_map_from_point_data(mesh, size_array, o.input());
      co.size_map.source = "point data " + size_array;
    }
    if (!size_lineage_path.empty() && size_from_path.empty()) {
      log.error("--size-lineage needs --size-from (the mesh the lineage starts from)");
      return pam::cli::kUsage;
    }
    const pam::cli::SizeFrom size_from =
        pam::cli::read_size_from(size_from_path, size_lineage_path, mesh.node_count(), o.input(), co.threads);
    co.size_from = size_from.mesh();
    co.size_lineage = size_from.through();
    const pam::MeshModel* model = loading ? loading->get(log).mesh_model.get() : nullptr;
    if (check) {
      const pam::coarsen::DensityCheck d = pam::cli::naming_input("cannot check the density of", o.input(), [&] {
        return targets ? targets->check(mesh, "'" + o.input() + "'", co.min_length, min_fraction, max_length)
                       : pam::coarsen::check_density(mesh, co, min_fraction, max_length);
      });
      const int rc = d.over_dense() ? pam::cli::kCheckFailed : pam::cli::kDone;
      if (!o.json.empty())
        pam::write_file_atomically(o.json, pam::coarsen::density_report(o.input(), size_from_path, rc, co, d, size_lineage_path, targets_path).dump(2) + "\n");
      log.info(o.input() + ": " + std::to_string(d.short_edges) + " of " + std::to_string(d.edges) +
               " edges shorter than " + pam::cli::number_text(co.min_length) + " x their target" +
               (d.over_dense() ? ": over-dense" : "") + ", " + std::to_string(d.long_edges) + " longer than " +
               pam::cli::number_text(max_length) + (d.under_dense() ? ": under-dense" : ""));
      return rc;
    }

    log.progress("coarsening " + o.input());
    if (o.progress)
      co.on_pass = [&log](const pam::coarsen::CoarsenPass& p) {
        log.progress(std::string(p.quality_pass ? "quality pass " : "pass ") + std::to_string(p.pass) + ": " +
                     std::to_string(p.collapses) + " of " + std::to_string(p.candidates) + " edges collapsed, " +
                     std::to_string(p.elements) + " elements");
      };
    const pam::coarsen::CoarsenResult result =
        pam::cli::naming_input("cannot coarsen", o.input(), [&] { return pam::coarsen::coarsen(mesh, model, co); });
    const pam::coarsen::CoarsenStats& s = result.stats;
    const int exit_code = s.target_met ? pam::cli::kDone : pam::cli::kCheckFailed;

    pam::WriteOptions wopt;
    wopt.format = o.format;
    pam::OutputSet outputs;  // all or nothing
    pam::write_mesh(result.mesh, o.output, wopt, outputs);
    if (!lineage_path.empty())
      pam::lineage::write_lineage(outputs, lineage_path, pam::coarsen::coarsen_lineage(mesh, result), result.mesh,
                                  pam::cli::lineage_write_options(o));
    if (!o.json.empty()) {
      const pam::coarsen::CoarsenReportInput ri{o.input(), o.output,     o.model, size_from_path,
                                                exit_code, &result,      &co,     size_lineage_path};
      outputs.add(o.json, pam::coarsen::coarsen_report(ri).dump(2) + "\n");
    }
    outputs.commit();
    const char* kind = s.tets ? " tets" : " triangles";
    log.info(o.input() + ": " + std::to_string(s.short_before) + " short edges, " + std::to_string(s.collapses()) +
             " collapses (" + std::to_string(s.collapses_by_dim[1]) + " on edges, " +
             std::to_string(s.collapses_by_dim[2]) + " on faces, " + std::to_string(s.collapses_by_dim[3]) +
             " inside), " + std::to_string(s.quality_before.elements) + " -> " +
             std::to_string(s.quality_after.elements) + kind + ", " + std::to_string(s.short_after) +
             " short edges left");
    if (!s.target_met)
      log.warn("target not met: " + std::to_string(s.short_after) + " edges still shorter than " +
               pam::cli::number_text(co.min_length) + " x their target (see the report's 'rejected')");
    return exit_code;
  });
}
