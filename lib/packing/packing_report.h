#pragma once
// The JSON report of `refine --packing` (schemas/refine-packing-report.schema.json):
// the spacing, the packing check before, after the insertions and after the
// removals (gaps, overlaps, beta reached, with beta and the overlap fraction
// stated), insertions and removals by entity dimension, quality before and
// after, elements kept. ordered_json: reruns are byte-identical.

#include <nlohmann/json.hpp>
#include <string>

#include "mesh/mesh.h"
#include "packing/packing.h"

namespace pam::packing {

struct PackingReportInput {
  std::string input;
  std::string output;
  std::string model;      // "" without --model
  std::string spacing;    // where nsf came from: "size H", the map's source, "size-from PATH"
  int exit_code = 0;
  const Mesh* before = nullptr;
  const PackingResult* result = nullptr;
  const PackingOptions* options = nullptr;
};

nlohmann::ordered_json packing_report(const PackingReportInput& in);

}  // namespace pam::packing
