#pragma once
// The reassign report (schema "pam.report/1", tool "reassign";
// schemas/reassign-report.schema.json) and the lineage sidecar. ordered_json
// keeps the key order stable: reruns give byte-identical files.

#include <nlohmann/json.hpp>
#include <string>

#include "lineage/lineage_file.h"
#include "mesh/mesh.h"
#include "quality/mesh_quality.h"
#include "reassign/reassign.h"

namespace pam {

struct ReassignReportInputs {
  std::string input, output, from, to, map, vt, background;  // "" when not given
  InteriorMethod interior = InteriorMethod::Background;
  double reach = 0;  // ReassignOptions::reach
  bool background_reused = false;  // read from --background rather than built
  int exit_code = 0;
  double radius_edge_bound = 2.5;  // tets counted above this radius-edge ratio
};

// The metrics the report summarises (and radius-edge, which the tool logs):
// the main metrics that need no target size. Measuring only these spares a
// value array per metric nobody reads.
QualityOptions reported_metrics();

// Tets of `quality` whose radius-edge ratio exceeds `bound`.
std::size_t tets_above_radius_edge(const MeshQuality& quality, double bound);

nlohmann::ordered_json reassign_report(const ReassignReport& report, const Mesh& copy, const MeshQuality& quality,
                                       const ReassignReportInputs& inputs);

// What reassign adds to its lineage (lineage/lineage_file.h): per node its
// displacement and how it was placed, as JSON under "reassign"
// ({"displacement": [[dx, dy, dz], ...], "method": ["vertex", ...]}) and as
// VTK point data "reassign:displacement" (3 components) and
// "reassign:method" (the PlacementMethod codes, in the order of
// placement_method_name).
lineage::ToolData lineage_tool_data(const ReassignReport& report);

}  // namespace pam
