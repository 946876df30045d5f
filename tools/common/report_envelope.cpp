#include "common/report_envelope.h"

namespace pam::cli {

nlohmann::ordered_json report_envelope(const ReportEnvelope& e) {
  nlohmann::ordered_json j;
  j["schema"] = "pam.report/1";
  j["tool"] = e.tool;
  if (!e.mode.empty()) j["mode"] = e.mode;
  j["input"] = e.input;
  j["output"] = e.output;
  j["status"] = e.status;
  j["exit_code"] = e.exit_code;
  return j;
}

}  // namespace pam::cli
