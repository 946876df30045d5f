#pragma once
// Which metrics a quality run measures and draws: the ones named on the
// command line (--metrics), the ones its gates need (--require), and, for
// the histograms, the catalogue's main metrics when none were named.

#include <string>
#include <vector>

#include "quality/metric_catalog.h"
#include "quality/requirement.h"

namespace pam {

// The metrics named, in the order given. Throws BadInput ("unknown metric
// 'x'") listing the valid names.
std::vector<Metric> metrics_from_names(const std::vector<std::string>& names);

// Appends `m` to `list` unless it is there already.
void add_unique(std::vector<Metric>& list, Metric m);

// The metrics the metric gates among `requirements` measure, each once, in
// the order of their first gate (QualityOptions::required).
std::vector<Metric> gated_metrics(const std::vector<Requirement>& requirements);

// The histograms' metrics: `chosen`, or when it is empty every main metric
// of the catalogue (MetricDefinition::main) once, in catalogue order.
std::vector<Metric> plotted_metrics(const std::vector<Metric>& chosen);

}  // namespace pam
