#pragma once
// The JSON report of the refine tool (schema "pam.report/1", laid out as
// schemas/refine-report.schema.json) and the lineage sidecar (--lineage).
// ordered_json keeps key order stable so reruns are byte-identical.

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "mesh/mesh.h"
#include "refine/refine_tets.h"

namespace pam::refine {

struct RefineReportInput {
  std::string input;
  std::string output;
  std::string model;  // "" without --model
  int exit_code = 0;
  const Mesh* before = nullptr;
  const RefineResult* result = nullptr;
  const RefineOptions* options = nullptr;
};

nlohmann::ordered_json refine_report(const RefineReportInput& in);

// The report's options.size_map: {"source": where the sizes came from,
// "nodes": their count, "min", "max" (as given), "gradation" (0: none),
// "sizes_graded": how many the gradation limit lowered}.
nlohmann::ordered_json size_map_json(const SizeMap& map, std::int64_t sizes_graded);

// {"schema": "pam.refine-lineage/1", "input_nodes": N, "nodes": [...]}: one
// record per new node (its id, kind, entity, the input tet and barycentric
// coordinates it was inserted in, and for boundary splits the input
// triangle or edge with its coordinates).
nlohmann::ordered_json lineage_json(const RefineResult& result, Index input_nodes);

// Volume of each tet ref, summed in long double; ascending by ref.
struct RegionVolume {
  Ref ref = 0;
  double before = 0;
  double after = 0;
  double relative_change() const { return before != 0 ? (after - before) / before : after; }
};
std::vector<RegionVolume> region_volumes(const Mesh& before, const Mesh& after);
// The same from each ref's summed volume.
std::vector<RegionVolume> region_volumes(const std::map<Ref, long double>& before,
                                         const std::map<Ref, long double>& after);

}  // namespace pam::refine
