#pragma once
// The JSON report of the coarsen tool (schema "pam.report/1", laid out as
// schemas/coarsen-report.schema.json). ordered_json keeps the key order
// stable, so reruns are byte-identical.

#include <nlohmann/json.hpp>
#include <string>

#include "coarsen/coarsen.h"
#include "coarsen/density_check.h"

namespace pam::coarsen {

struct CoarsenReportInput {
  std::string input;
  std::string output;
  std::string model;      // "" without --model
  std::string size_from;  // "" without --size-from
  int exit_code = 0;
  const CoarsenResult* result = nullptr;
  const CoarsenOptions* options = nullptr;
  std::string size_lineage;  // "" without --size-lineage
};

nlohmann::ordered_json coarsen_report(const CoarsenReportInput& in);

// The report of coarsen --check (schemas/coarsen-check-report.schema.json):
// mode "check", no output, status "over-dense" or "not over-dense";
// `targets` names the density targets file checked against (--targets).
nlohmann::ordered_json density_report(const std::string& input, const std::string& size_from, int exit_code,
                                      const CoarsenOptions& options, const DensityCheck& check,
                                      const std::string& size_lineage = "", const std::string& targets = "");

}  // namespace pam::coarsen
