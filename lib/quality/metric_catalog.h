#pragma once
// Every quality metric defined once: its name, the element types it applies
// to, its formula per type, range, ideal value, acceptable range, direction
// and the fixed histogram bins that make two meshes comparable. The tool's
// --list-metrics, the report, the requirement parser and docs/metrics.md all
// speak of these names.

#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

enum class Metric : int {
  RadiusEdge,
  RadiusRatio,
  AspectRatio,
  MeanRatio,
  ScaledJacobian,
  Jacobian,
  MinDihedral,
  MaxDihedral,
  EdgeRatio,
  Volume,
  MinAngle,
  MaxAngle,
  Area,
  Shape,
  Skew,
  Condition,
  Taper,
  Stretch,
  SizeMax,
  SizeMin,
};
constexpr int kMetricCount = 20;

// Histogram bins: `bins` equal bins over [lo, hi], with values below and
// above counted apart. Dimensional metrics (volume, area, jacobian) have no
// fixed scale: their bins span the data of all meshes measured together.
struct HistogramBins {
  double lo = 0;
  double hi = 0;
  int bins = 20;
  bool from_data = false;
};

struct MetricInfo {
  Metric metric;
  const char* name;         // as used in --metrics, --require and reports
  const char* description;  // one line
  const char* unit;         // "" (dimensionless), "degrees", "length^3", ...
  bool higher_is_better;    // false: lower is better; for angles see `ideal`
  HistogramBins histogram;
  bool needs_size;          // sizing metrics need --size H or a 'size' point array
};

// One metric on one element type.
struct MetricDefinition {
  Metric metric;
  ElementType type;
  const char* formula;
  double range_lo, range_hi;            // -inf/inf where unbounded
  double ideal;                         // NaN where no single ideal (sizes, volume)
  double acceptable_lo, acceptable_hi;  // Verdict's acceptable range where it gives one
  const char* reference;                // "Verdict tet_radius_ratio", "pam", ...
  bool main;                            // shown in the short summary
};

const std::vector<MetricInfo>& metric_infos();
const MetricInfo& metric_info(Metric m);
const char* metric_name(Metric m);
std::optional<Metric> metric_from_name(const std::string& name);
// "radius_edge, radius_ratio, ..." for error messages.
std::string metric_names_list();

// All definitions, grouped by element type in block order.
const std::vector<MetricDefinition>& metric_definitions();
// nullptr when the metric does not apply to the type.
const MetricDefinition* find_definition(Metric m, ElementType t);

// The text `quality --list-metrics` prints.
std::string metric_catalog_text();

}  // namespace pam
