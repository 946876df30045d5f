#pragma once
// The quality tool's --plot: the histograms (histogram_svg.h) of one mesh,
// or of a before and an after drawn over each other, labelled with their
// paths.

#include <string>
#include <vector>

#include "quality/metric_catalog.h"
#include "quality/quality_report.h"

namespace pam {

// measured: one or two meshes, in legend order; chosen: the metrics asked
// for (empty: the catalogue's main metrics, metric_selection.h's
// plotted_metrics). Returns a standalone SVG document.
std::string quality_plot_svg(const std::vector<MeasuredMesh>& measured, const std::vector<Metric>& chosen);

}  // namespace pam
