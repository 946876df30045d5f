#pragma once
// An SVG picture of metric histograms, written by hand (no dependency): one
// panel per element type and metric, the bars of a second mesh drawn over
// the first's (before/after) on the same bins.

#include <string>
#include <vector>

#include "quality/metric_catalog.h"
#include "quality/mesh_quality.h"

namespace pam {

struct HistogramSeries {
  std::string label;  // shown in the legend (the file name)
  const MeshQuality* quality = nullptr;
};

// metrics: the metrics to draw; each is drawn for every element type it was
// computed on in any series. Returns a standalone SVG document.
std::string histogram_svg(const std::vector<HistogramSeries>& series, const std::vector<Metric>& metrics);

}  // namespace pam
