#include "engines.h"

#include "common/number_text.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "core/output_set.h"
#include "io/medit_sol.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"
#include "refine/refine_triangles.h"
#include "refine/tetgen_engine.h"
#include "refine/tri_report.h"

namespace pam::refine {

namespace {

using cli::number_text;

void write_output(const EngineRun& run, const Mesh& mesh, OutputSet& outputs) {
  WriteOptions w;
  w.format = run.options.format;
  write_mesh(mesh, run.options.output, w, outputs);
}

}  // namespace

int run_triangle_engine(const EngineRun& run, const RefineOptions& ro) {
  const RefineTriangleOptions to = triangle_refine_options(ro);
  const std::string& input = run.options.input();
  run.log.progress("refining the triangles of " + input);
  const TriangleRefineResult r =
      cli::naming_input("cannot refine", input, [&] { return refine_triangles(run.mesh, run.model, to); });
  const TriangleRefineStats& s = r.stats;
  const int exit_code = s.target_met ? cli::kDone : cli::kCheckFailed;
  OutputSet outputs;  // all or nothing
  write_output(run, r.mesh, outputs);
  if (!run.size_field_out.empty())
    outputs.add(run.size_field_out, medit_sol_scalars_text(r.mesh.dimension, r.node_size));
  if (!run.lineage_path.empty()) {
    lineage::write_lineage(outputs, run.lineage_path,
                           lineage::with_insertions("refine", run.mesh, r.mesh, r.insertions, r.element_source), r.mesh,
                           cli::lineage_write_options(run.options));
  }
  if (!run.options.json.empty()) {
    TriangleReportInput ri{input, run.options.output, run.options.model, exit_code, &run.mesh, &r, &to};
    outputs.add(run.options.json, triangle_refine_report(ri).dump(2) + "\n");
  }
  outputs.commit();
  run.log.info(input + ": " + (s.planar ? "planar" : "surface") + " triangles: " + std::to_string(s.bad_input) +
               " over radius-edge " + number_text(to.radius_edge) + " (" + std::to_string(s.bad_before) +
               " after flips), " +
               std::to_string(s.insertions()) + " insertions (" + std::to_string(s.insertions_interior) +
               " interior, " + std::to_string(s.insertions_edge) + " boundary edge), " +
               std::to_string(s.bad_after) + " over after; " + std::to_string(s.kept) + " of " +
               std::to_string(s.triangles_before) + " triangles kept");
  if (!s.target_met)
    run.log.warn("target not met: " + std::to_string(s.bad_after) + " triangles over radius-edge " +
                 number_text(to.radius_edge) +
                 (to.size > 0 || !to.size_map.empty()
                      ? ", " + std::to_string(s.oversized_after) + " with a side over 1.5 x its size"
                      : std::string()));
  return exit_code;
}

int run_tetgen_engine(const EngineRun& run, const RefineOptions& ro) {
  const std::string& input = run.options.input();
  if (!run.lineage_path.empty()) run.log.warn("--lineage is not written by --engine tetgen (TetGen gives no lineage)");
  if (!run.size_field_out.empty())
    run.log.warn("--size-field-out is not written by --engine tetgen (its new nodes have no lineage to size them by)");
  if (run.model) run.log.warn("--engine tetgen ignores --model: its boundary points stay on the discrete boundary");
  if (!run.mesh.point_data.empty())
    run.log.warn("--engine tetgen: the point data arrays are 0 at TetGen's new nodes (it gives no lineage to "
                 "interpolate by; the pam engine interpolates them)");
  const TetgenOptions tg = tetgen_options(ro, run.mesh);
  if (!ro.insert || !ro.swap) run.log.warn("--engine tetgen ignores --no-insert and --no-swap");
  run.log.progress("running tetgen -" + std::string("r") + " on " + input);
  const TetgenResult r = cli::naming_input("cannot refine", input, [&] { return refine_with_tetgen(run.mesh, tg); });
  const TetgenStats& s = r.stats;
  const int exit_code = s.target_met ? cli::kDone : cli::kCheckFailed;
  OutputSet outputs;  // all or nothing
  write_output(run, r.mesh, outputs);
  if (!run.options.json.empty())
    outputs.add(run.options.json, tetgen_report(input, run.options.output, exit_code, run.mesh, r, tg).dump(2) + "\n");
  outputs.commit();
  run.log.info(input + ": tetgen -" + s.switches + ": " + std::to_string(s.bad_before) + " tets over radius-edge " +
               number_text(tg.radius_edge) + ", " + std::to_string(s.inserted) + " points inserted, " +
               std::to_string(s.bad_after) + " over after; " + std::to_string(s.kept) + " of " +
               std::to_string(s.tets_before) + " tets kept");
  if (!s.target_met)
    run.log.warn("target not met: " + std::to_string(s.bad_after) + " tets over radius-edge " +
                 number_text(tg.radius_edge) +
                 (s.inverted_after ? ", " + std::to_string(s.inverted_after) + " inverted" : std::string()) +
                 (tg.min_dihedral > 0 && s.min_dihedral_after < tg.min_dihedral
                      ? ", smallest dihedral " + number_text(s.min_dihedral_after) + " deg, below " +
                            number_text(tg.min_dihedral)
                      : std::string()));
  return exit_code;
}

}  // namespace pam::refine
