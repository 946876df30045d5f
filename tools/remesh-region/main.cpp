// remesh-region: where refinement cannot finish, the failing region of a tet
// mesh cut out and meshed again by TetGen, conforming to the rest (paper
// §5.2.1; ARCHITECTURE §3, §4; docs/remesh.md).

#include <optional>
#include <string>
#include <vector>

#include "common/model_loading.h"
#include "common/number_text.h"
#include "common/size_from.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/output_set.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"
#include "remesh/remesh_region.h"
#include "remesh/remesh_report.h"

int main(int argc, char** argv) {
  CLI::App app{"remesh-region: cut out the tets that are inverted or fail the bounds, with K rings of tets around\n"
               "them and grown until each part of the region is bounded by a closed manifold surface, and fill\n"
               "each part again with TetGen's constrained Delaunay refinement of that surface (-pYq: every\n"
               "boundary triangle kept, so the result conforms to the kept mesh and keeps every ref). A region\n"
               "TetGen cannot fill grows by a ring and is tried again. With --model (the new design model), the\n"
               "region also takes the tets on boundary triangles over B, and the model's faces inside it are\n"
               "meshed again on the model first (new nodes projected onto it, the border with the kept mesh\n"
               "fixed), so TetGen fills a surface that meets the bound. Where no region can be filled (the mesh's\n"
               "boundary crosses itself, or every filling failed), the whole mesh is filled inside the model's own\n"
               "surface (its face triangles) as a last resort; --whole-from-model does only that.\n"
               "  remesh-region -i MESH -o OUT [--model MODEL [--vt VT.json] [--whole-from-model | --no-model-fallback]\n"
               "                [--size-from ORIGINAL [--size-lineage L]]]\n"
               "                [--radius-edge B] [--min-dihedral D] [--layers K] [--max-attempts N] [--whole-above F]\n"
               "                [--surface-radius-edge S] [--lineage FILE] [--json REPORT|-]\n"
               "The nodes inside the region are dropped and the rest numbered densely; the new surface nodes and\n"
               "TetGen's are appended; --lineage says where each went. Exit 0: no tet fails the bounds after\n"
               "(with --model: and no triangle is over B); 1: some do,\n"
               "or no attempt could fill the region (output written: the mesh as far as it got); 3: bad input."};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o, {.output = true, .model = true, .many_inputs = false, .input_required = true});
  pam::remesh::RemeshOptions ro;
  std::string lineage_path, vt_path;
  app.add_option("--vt", vt_path, "mesh model (virtual topology) over --model, a .vt.json");
  app.add_option("--radius-edge", ro.radius_edge, "B: a tet fails over it (circumradius / shortest edge); TetGen's -q bound")
      ->check(pam::cli::positive_number())
      ->capture_default_str();
  app.add_option("--min-dihedral", ro.min_dihedral,
                 "D in degrees: a tet fails under it; TetGen's dihedral bound (0: none)")
      ->check(pam::cli::number_in(0.0, 60.0))
      ->capture_default_str();
  app.add_option("--layers", ro.layers, "K: rings of tets around the failing ones cut out with them")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--max-attempts", ro.max_attempts, "fillings tried, each with one more ring than the last")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--whole-above", ro.whole_above,
                 "a share of the tets: a region that takes in more is widened to the whole mesh (1: never)")
      ->check(pam::cli::number_in(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--surface-radius-edge", ro.surface_radius_edge,
                 "with --model: the radius-edge bound the region's model-face triangles are refined to (at most B: a tet "
                 "on a triangle near B is over B)")
      ->check(pam::cli::positive_number())
      ->capture_default_str();
  bool no_fallback = false;
  app.add_flag("--whole-from-model", ro.whole_from_model,
               "with --model: fill the whole mesh inside the model's own surface (its face triangles, edges and "
               "vertices), without looking for a region; every element is new");
  app.add_flag("--no-model-fallback", no_fallback,
               "with --model: where no region can be filled, leave the mesh as it is instead of filling it whole "
               "inside the model's own surface");
  std::string size_from_path, size_lineage_path;
  app.add_option("--size-from", size_from_path,
                 "with --model: the original mesh whose local edge length the mesh filled inside the model's own "
                 "surface takes (the model's surface is coarsened to it first); without it that surface is taken "
                 "as it is");
  app.add_option("--size-lineage", size_lineage_path,
                 "with --size-from: the lineage (pam.lineage/1) from that mesh to the input, whose nodes are not "
                 "its by id (the pipeline's stages so far, composed)");
  app.add_option("--lineage", lineage_path, "write where each node and element came from (pam.lineage/1: JSON, or VTK "
                 "arrays on the output mesh when FILE ends in .vtk)");

  return pam::cli::run("remesh-region", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("remesh-region", o);
    if (pam::cli::missing_output(log, o, "no output mesh; give -o OUT")) return pam::cli::kUsage;
    if (!vt_path.empty() && o.model.empty()) {
      log.error("--vt needs --model (the design model it is built on)");
      return pam::cli::kUsage;
    }
    if ((ro.whole_from_model || no_fallback) && o.model.empty()) {
      log.error(std::string(ro.whole_from_model ? "--whole-from-model" : "--no-model-fallback") +
                " needs --model (the model whose surface fills the mesh)");
      return pam::cli::kUsage;
    }
    if (ro.whole_from_model && no_fallback) {
      log.error("--whole-from-model and --no-model-fallback ask for opposite things; give one");
      return pam::cli::kUsage;
    }
    ro.model_surface_fallback = !no_fallback;
    if (!size_from_path.empty() && o.model.empty()) {
      log.error("--size-from needs --model (it sizes the mesh filled inside the model's surface)");
      return pam::cli::kUsage;
    }
    if (!size_lineage_path.empty() && size_from_path.empty()) {
      log.error("--size-lineage needs --size-from (the mesh the lineage starts from)");
      return pam::cli::kUsage;
    }
    pam::format_for_path(o.output, o.format);  // fail before any work
    std::optional<pam::cli::ModelLoading> loading;
    if (!o.model.empty()) loading.emplace(o.model, pam::cli::ModelLoading::What::MeshModel, vt_path);

    std::vector<std::string> warnings;
    pam::ReadOptions ropt;
    ropt.format = o.input_format;
    const pam::Mesh mesh = pam::read_mesh(o.input(), ropt, &warnings);
    for (const std::string& w : warnings) log.warn(w);
    const pam::cli::SizeFrom size_from =
        pam::cli::read_size_from(size_from_path, size_lineage_path, mesh.node_count(), o.input(), 1);
    ro.size_from = size_from.mesh();
    ro.size_lineage = size_from.through();
    const pam::MeshModel* model = loading ? loading->get(log).mesh_model.get() : nullptr;
    log.progress("remeshing " + o.input());
    const pam::remesh::RemeshResult result =
        pam::cli::naming_input("cannot remesh", o.input(), [&] { return pam::remesh::remesh_region(mesh, ro, model); });
    const pam::remesh::RemeshStats& s = result.stats;
    const int exit_code = s.target_met ? pam::cli::kDone : pam::cli::kCheckFailed;

    pam::WriteOptions wopt;
    wopt.format = o.format;
    pam::OutputSet outputs;  // all or nothing
    pam::write_mesh(result.mesh, o.output, wopt, outputs);
    if (!lineage_path.empty())
      pam::lineage::write_lineage(outputs, lineage_path, result.lineage, result.mesh, pam::cli::lineage_write_options(o));
    if (!o.json.empty())
      outputs.add(o.json, pam::remesh::remesh_report(o.input(), o.output, exit_code, ro, s).dump(2) + "\n");
    outputs.commit();

    using pam::cli::number_text;
    log.info(o.input() + ": " + std::to_string(s.failing_before) + " tets failing (" + std::to_string(s.inverted_before) +
             " inverted); " +
             (s.from_model_surface ? std::string("the whole mesh filled inside the model's own surface, ") : std::string()) +
             (s.remeshed ? std::to_string(s.region_tets) + " remeshed into " + std::to_string(s.tets_created) + " in " +
                               std::to_string(s.parts.size()) + " parts, " + std::to_string(s.tets_kept) + " of " +
                               std::to_string(s.tets_before) + " kept"
                         : std::string("nothing remeshed")) +
             "; " + std::to_string(s.failing_after) + " failing after");
    if (!s.failure.empty()) log.warn("the region could not be filled: " + s.failure);
    if (!s.target_met && s.remeshed)
      log.warn("target not met: " + std::to_string(s.failing_after) + " tets over radius-edge " +
               number_text(ro.radius_edge) + " or under " + number_text(ro.min_dihedral) + " deg (worst " +
               number_text(s.worst_radius_edge_after) + ", " + number_text(s.min_dihedral_after) + " deg)");
    return exit_code;
  });
}
