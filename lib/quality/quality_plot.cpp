#include "quality/quality_plot.h"

#include "quality/histogram_svg.h"
#include "quality/metric_selection.h"

namespace pam {

std::string quality_plot_svg(const std::vector<MeasuredMesh>& measured, const std::vector<Metric>& chosen) {
  std::vector<HistogramSeries> series;
  for (const MeasuredMesh& m : measured) series.push_back({m.path, m.quality});
  return histogram_svg(series, plotted_metrics(chosen));
}

}  // namespace pam
