#include "quality/metric_selection.h"

#include "core/error.h"

namespace pam {

std::vector<Metric> metrics_from_names(const std::vector<std::string>& names) {
  std::vector<Metric> out;
  for (const std::string& n : names) {
    const std::optional<Metric> m = metric_from_name(n);
    if (!m) throw_bad_input("unknown metric '" + n + "'", "", 0, "expected one of: " + metric_names_list());
    out.push_back(*m);
  }
  return out;
}

void add_unique(std::vector<Metric>& list, Metric m) {
  for (Metric x : list)
    if (x == m) return;
  list.push_back(m);
}

std::vector<Metric> gated_metrics(const std::vector<Requirement>& requirements) {
  std::vector<Metric> out;
  for (const Requirement& r : requirements)
    if (r.subject == RequirementSubject::Metric) add_unique(out, r.metric);
  return out;
}

std::vector<Metric> plotted_metrics(const std::vector<Metric>& chosen) {
  if (!chosen.empty()) return chosen;
  std::vector<Metric> out;
  for (const MetricDefinition& d : metric_definitions())
    if (d.main) add_unique(out, d.metric);
  return out;
}

}  // namespace pam
