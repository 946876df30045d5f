#include "packing_run.h"

#include "common/number_text.h"
#include "core/output_set.h"
#include "io/medit_sol.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"
#include "packing/packing_report.h"

namespace pam::refine {

int run_packing(const EngineRun& run, PackingFlags& flags) {
  using cli::number_text;
  const std::string& input = run.options.input();
  std::optional<Mesh> original;
  if (!flags.size_from.empty()) {
    ReadOptions ro;
    original.emplace(read_mesh(flags.size_from, ro, nullptr));
    flags.options.spacing.size_from = &*original;
  }
  run.log.progress("packing " + input);
  const packing::PackingResult r =
      cli::naming_input("cannot pack", input, [&] { return packing::pack(run.mesh, run.model, flags.options); });
  const packing::PackingStats& s = r.stats;
  const int exit_code = s.target_met ? cli::kDone : cli::kCheckFailed;
  OutputSet outputs;  // all or nothing
  WriteOptions w;
  w.format = run.options.format;
  write_mesh(r.mesh, run.options.output, w, outputs);
  if (!run.size_field_out.empty())
    outputs.add(run.size_field_out, medit_sol_scalars_text(r.mesh.dimension, r.spacing));
  if (!run.lineage_path.empty())
    lineage::write_lineage(outputs, run.lineage_path, r.lineage, r.mesh, cli::lineage_write_options(run.options));
  if (!run.options.json.empty()) {
    packing::PackingReportInput ri{input, run.options.output, run.options.model, flags.spacing_source,
                                   exit_code, &run.mesh, &r, &flags.options};
    outputs.add(run.options.json, packing::packing_report(ri).dump(2) + "\n");
  }
  outputs.commit();
  const char* what = s.tets ? " tets" : " triangles";
  run.log.info(input + ": packing (beta " + number_text(flags.options.bounds.beta) + "): " +
               std::to_string(s.before.gaps) + " gaps and " + std::to_string(s.before.overlaps) + " overlaps before, " +
               std::to_string(s.after.gaps) + " and " + std::to_string(s.after.overlaps) + " after; " +
               std::to_string(s.insertions()) + " insertions, " + std::to_string(s.removals()) + " removals; " +
               std::to_string(s.quality_after.over_radius_edge) + what + " over radius-edge " +
               number_text(flags.options.radius_edge) + "; " + std::to_string(s.kept) + " of " +
               std::to_string(s.quality_before.elements) + what + " kept");
  if (!s.target_met) {
    std::string left;
    const auto add = [&left](const std::string& part) { left += (left.empty() ? "" : ", ") + part; };
    if (s.after.gaps > 0) add(std::to_string(s.after.gaps) + " gaps (beta reached " + number_text(s.after.beta_reached) + ")");
    if (s.after.overlaps > 0) add(std::to_string(s.after.overlaps) + " overlaps");
    if (s.quality_after.over_radius_edge > 0)
      add(std::to_string(s.quality_after.over_radius_edge) + what + " over radius-edge " +
          number_text(flags.options.radius_edge) + " (worst " + number_text(s.quality_after.worst_radius_edge) + ")");
    if (s.quality_after.boundary_over_radius_edge > 0)
      add(std::to_string(s.quality_after.boundary_over_radius_edge) + " boundary triangles over radius-edge " +
          number_text(flags.options.radius_edge));
    if (s.quality_after.under_min_dihedral > 0)
      add(std::to_string(s.quality_after.under_min_dihedral) + " tets with a dihedral below " +
          number_text(flags.options.min_dihedral) + " deg");
    run.log.warn("target not met: " + left);
  }
  return exit_code;
}

}  // namespace pam::refine
