#pragma once
// The keys every tool's JSON report begins with (schema "pam.report/1"),
// in the order the schemas list them: schema, tool, mode (for a tool with
// modes), input, output, status, exit_code. The tool adds its own keys
// after them.

#include <nlohmann/json.hpp>
#include <string>

namespace pam::cli {

struct ReportEnvelope {
  std::string tool;
  std::string mode;  // "": the tool has one mode (no "mode" key)
  nlohmann::ordered_json input;
  nlohmann::ordered_json output;  // null where nothing was written
  std::string status;
  int exit_code = 0;
};

nlohmann::ordered_json report_envelope(const ReportEnvelope& envelope);

}  // namespace pam::cli
