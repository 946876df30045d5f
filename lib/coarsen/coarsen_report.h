#pragma once
// The JSON report of the coarsen tool (schema "pam.report/1", laid out as
// schemas/coarsen-report.schema.json). ordered_json keeps the key order
// stable, so reruns are byte-identical.

#include <nlohmann/json.hpp>
#include <string>

#include "coarsen/coarsen.h"

namespace pam::coarsen {

struct CoarsenReportInput {
  std::string input;
  std::string output;
  std::string model;      // "" without --model
  std::string size_from;  // "" without --size-from
  int exit_code = 0;
  const CoarsenResult* result = nullptr;
  const CoarsenOptions* options = nullptr;
};

nlohmann::ordered_json coarsen_report(const CoarsenReportInput& in);

}  // namespace pam::coarsen
