// compose-lineage: the lineage of a chain of stages from theirs
// (lineage/compose.h): stage 1 maps the first input to its output, stage 2
// that output to the next, and so on; the result maps the first input to
// the last output (the pipeline's OUT/lineage.json, old mesh -> final.mesh).
//
//   compose-lineage -i STAGE1.json -i STAGE2.json ... -o OUT.json|OUT.vtk
//                   [--check-meshes FIRST_INPUT LAST_OUTPUT] [--json REPORT]

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "common/report_envelope.h"
#include "common/tool.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "core/output_set.h"
#include "io/mesh_io.h"
#include "lineage/compose.h"
#include "lineage/lineage_file.h"

int main(int argc, char** argv) {
  CLI::App app{"compose-lineage: chain the lineages of consecutive stages into the lineage from the first\n"
               "stage's input to the last stage's output (pam.lineage/1).\n"
               "  compose-lineage -i STAGE1.json -i STAGE2.json ... -o OUT.json|OUT.vtk\n"
               "                  [--check-meshes FIRST_INPUT LAST_OUTPUT] [--json REPORT]\n"
               "Exit 3 when a stage's input is not the previous stage's output, or the meshes given to\n"
               "--check-meshes are not the ones the lineage describes.",
               "compose-lineage"};
  pam::cli::CommonOptions o;
  pam::cli::add_common_flags(app, o, {.output = true, .model = false, .many_inputs = true});
  app.get_option("--input")->description("the stages' lineage files (JSON), in pipeline order");
  std::vector<std::string> check;
  app.add_option("--check-meshes", check,
                 "the first stage's input and the last stage's output: refuse a lineage that does not describe "
                 "them (counts; kept nodes at their exact input position); needed for a .vtk output")
      ->expected(2);

  return pam::cli::run("compose-lineage", app, argc, argv, o, [&]() -> int {
    const pam::cli::Log log("compose-lineage", o);
    if (pam::cli::missing_output(log, o, "no output; give -o OUT.json")) return pam::cli::kUsage;
    if (pam::lineage::lineage_path_is_vtk(o.output) && check.empty()) {
      log.error("a .vtk output is the last mesh with the lineage on it: give --check-meshes FIRST_INPUT LAST_OUTPUT");
      return pam::cli::kUsage;
    }
    pam::lineage::Lineage l = pam::lineage::read_lineage(o.inputs.front());
    for (std::size_t i = 1; i < o.inputs.size(); ++i) {
      const pam::lineage::Lineage next = pam::lineage::read_lineage(o.inputs[i]);
      if (next.input_nodes != l.output_nodes() || next.input_elements != l.output_elements())
        pam::throw_bad_input("cannot compose lineages", o.inputs[i], 0,
                             "this stage starts from " + std::to_string(next.input_nodes) + " nodes and " +
                                 std::to_string(next.input_elements) + " elements, but the stages before end with " +
                                 std::to_string(l.output_nodes()) + " and " + std::to_string(l.output_elements()));
      l = pam::lineage::compose(l, next);
    }
    pam::Mesh last;
    if (!check.empty()) {
      // Both are only compared with the lineage, so an element listed twice
      // is not looked for (io/mesh_io.h), but in the last where the lineage
      // is written onto it as VTK arrays.
      pam::ReadOptions compared;
      compared.check_repeated_elements = false;
      const pam::Mesh first = pam::read_mesh(check[0], compared);
      pam::ReadOptions written;
      written.check_repeated_elements = pam::lineage::lineage_path_is_vtk(o.output);
      last = pam::read_mesh(check[1], written);
      if (const std::string why = pam::lineage::mismatch(l, first, last); !why.empty())
        pam::throw_bad_input("the lineage does not describe these meshes", check[1], 0, why);
    }
    pam::WriteOptions wopt;
    wopt.vtk_binary = o.vtk_binary;
    std::string json_text;
    if (!o.json.empty()) {
      nlohmann::ordered_json j = pam::cli::report_envelope(
          {.tool = "compose-lineage", .input = o.inputs, .output = o.output, .status = "done", .exit_code = 0});
      const pam::lineage::LineageCounts c = pam::lineage::counts(l);
      j["stages"] = l.stages;
      nlohmann::ordered_json nodes;
      for (int k = 0; k < pam::lineage::kNodeFateCount; ++k)
        nodes[pam::lineage::node_fate_name(static_cast<pam::lineage::NodeFate>(k))] = c.nodes[k];
      j["nodes"] = nodes;
      j["elements"] = {{"kept", c.elements_kept}, {"created", c.elements_created}, {"removed", c.elements_removed}};
      j["checked_against_meshes"] = !check.empty();
      json_text = j.dump(2) + "\n";
    }
    pam::OutputSet outputs;  // all or nothing
    pam::lineage::write_lineage(outputs, o.output, l, last, wopt);
    if (!o.json.empty()) outputs.add(o.json, json_text);
    outputs.commit();
    const pam::lineage::LineageCounts c = pam::lineage::counts(l);
    log.info(o.output + ": " + std::to_string(o.inputs.size()) + " stages, " + std::to_string(c.nodes[0]) + " nodes kept, " +
             std::to_string(c.nodes[1]) + " moved, " + std::to_string(c.nodes[2]) + " inserted, " +
             std::to_string(c.nodes[3] + c.nodes[4]) + " removed");
    return pam::cli::kDone;
  });
}
