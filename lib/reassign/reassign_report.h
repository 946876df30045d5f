#pragma once
// The reassign report (schema "pam.report/1", tool "reassign";
// schemas/reassign-report.schema.json) and the lineage sidecar. ordered_json
// keeps the key order stable: reruns give byte-identical files.

#include <nlohmann/json.hpp>
#include <string>

#include "mesh/mesh.h"
#include "quality/mesh_quality.h"
#include "reassign/reassign.h"

namespace pam {

struct ReassignReportInputs {
  std::string input, output, from, to, map, vt, background;  // "" when not given
  InteriorMethod interior = InteriorMethod::Background;
  bool background_reused = false;  // read from --background rather than built
  int exit_code = 0;
  double radius_edge_bound = 2.5;  // tets counted above this radius-edge ratio
};

// Tets of `quality` whose radius-edge ratio exceeds `bound`.
std::size_t tets_above_radius_edge(const MeshQuality& quality, double bound);

nlohmann::ordered_json reassign_report(const ReassignReport& report, const Mesh& copy, const MeshQuality& quality,
                                       const ReassignReportInputs& inputs);

// The lineage as JSON, schema "pam.lineage/1": every node and element keeps
// its index, so the file lists per node its displacement and how it was
// placed: {"schema", "tool", "nodes", "elements", "ids": "kept",
// "displacement": [[dx, dy, dz], ...], "method": ["vertex", ...]}.
std::string lineage_json(const ReassignReport& report, const Mesh& copy);

// The copy with the lineage as VTK point data: "reassign:displacement" (3
// components) and "reassign:method" (the PlacementMethod codes, in the
// order of placement_method_name).
Mesh lineage_mesh(const ReassignReport& report, const Mesh& copy);

}  // namespace pam
