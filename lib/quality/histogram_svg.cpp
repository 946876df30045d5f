#include "quality/histogram_svg.h"

#include <algorithm>
#include <cstdio>

namespace pam {

namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

constexpr const char* kColours[2] = {"#4c78a8", "#f58518"};
constexpr double kPanelWidth = 520, kPanelHeight = 220, kMarginLeft = 60, kMarginRight = 20, kMarginTop = 30,
                 kMarginBottom = 40;

}  // namespace

std::string histogram_svg(const std::vector<HistogramSeries>& series, const std::vector<Metric>& metrics) {
  struct Panel {
    ElementType type;
    Metric metric;
  };
  std::vector<Panel> panels;
  for (ElementType t : kAllElementTypes)
    for (Metric m : metrics)
      for (const HistogramSeries& s : series)
        if (s.quality->of(t).find(m)) {
          panels.push_back({t, m});
          break;
        }

  std::vector<const MeshQuality*> all;
  for (const HistogramSeries& s : series) all.push_back(s.quality);

  const double legend_height = 24.0 * static_cast<double>(series.size()) + 10;
  const double width = kPanelWidth;
  const double height = legend_height + kPanelHeight * static_cast<double>(std::max<std::size_t>(panels.size(), 1));
  std::string svg;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(width) + "\" height=\"" + px(height) +
         "\" viewBox=\"0 0 " + px(width) + " " + px(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"" + px(width) + "\" height=\"" + px(height) + "\" fill=\"white\"/>\n";
  for (std::size_t s = 0; s < series.size(); ++s) {
    const double y = 10 + 24.0 * static_cast<double>(s);
    svg += "<rect x=\"" + px(kMarginLeft) + "\" y=\"" + px(y) + "\" width=\"14\" height=\"14\" fill=\"" + kColours[s % 2] +
           "\" fill-opacity=\"0.6\"/>\n";
    svg += "<text x=\"" + px(kMarginLeft + 20) + "\" y=\"" + px(y + 12) + "\">" + xml_escape(series[s].label) + "</text>\n";
  }
  if (panels.empty()) {
    svg += "<text x=\"" + px(kMarginLeft) + "\" y=\"" + px(legend_height + 40) + "\">no metric to plot</text>\n";
  }
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    const double top = legend_height + kPanelHeight * static_cast<double>(p);
    const double plot_x = kMarginLeft, plot_y = top + kMarginTop;
    const double plot_w = width - kMarginLeft - kMarginRight, plot_h = kPanelHeight - kMarginTop - kMarginBottom;
    const std::vector<double> edges = histogram_edges(panel.metric, panel.type, all);
    std::vector<Histogram> hists;
    std::size_t peak = 1;
    std::string outside;
    for (std::size_t s = 0; s < series.size(); ++s) {
      const std::vector<double>* v = series[s].quality->of(panel.type).find(panel.metric);
      hists.push_back(histogram(v ? *v : std::vector<double>{}, edges));
      for (std::size_t c : hists.back().counts) peak = std::max(peak, c);
      if (hists.back().below || hists.back().above)
        outside += (outside.empty() ? "" : "; ") + std::string(series.size() > 1 ? (s == 0 ? "1st " : "2nd ") : "") +
                   "below " + std::to_string(hists.back().below) + ", above " + std::to_string(hists.back().above);
    }
    const MetricInfo& info = metric_info(panel.metric);
    std::string title = std::string(element_type_plural(panel.type)) + ": " + info.name;
    if (info.unit[0]) title += std::string(" (") + info.unit + ")";
    svg += "<g>\n";
    svg += "<text x=\"" + px(plot_x) + "\" y=\"" + px(top + 18) + "\" font-weight=\"bold\">" + xml_escape(title) + "</text>\n";
    const std::size_t bins = edges.size() - 1;
    const double bar_w = plot_w / static_cast<double>(bins);
    for (std::size_t s = 0; s < hists.size(); ++s) {
      for (std::size_t b = 0; b < bins; ++b) {
        const std::size_t c = hists[s].counts[b];
        if (c == 0) continue;
        const double h = plot_h * static_cast<double>(c) / static_cast<double>(peak);
        svg += "<rect x=\"" + px(plot_x + bar_w * static_cast<double>(b)) + "\" y=\"" + px(plot_y + plot_h - h) +
               "\" width=\"" + px(bar_w) + "\" height=\"" + px(h) + "\" fill=\"" + kColours[s % 2] +
               "\" fill-opacity=\"0.6\"><title>" + num(edges[b]) + " to " + num(edges[b + 1]) + ": " +
               std::to_string(c) + "</title></rect>\n";
      }
    }
    // Axes with the bin range and the peak count.
    svg += "<line x1=\"" + px(plot_x) + "\" y1=\"" + px(plot_y + plot_h) + "\" x2=\"" + px(plot_x + plot_w) + "\" y2=\"" +
           px(plot_y + plot_h) + "\" stroke=\"black\"/>\n";
    svg += "<line x1=\"" + px(plot_x) + "\" y1=\"" + px(plot_y) + "\" x2=\"" + px(plot_x) + "\" y2=\"" +
           px(plot_y + plot_h) + "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + px(plot_x) + "\" y=\"" + px(plot_y + plot_h + 16) + "\" text-anchor=\"middle\">" +
           num(edges.front()) + "</text>\n";
    svg += "<text x=\"" + px(plot_x + plot_w / 2) + "\" y=\"" + px(plot_y + plot_h + 16) + "\" text-anchor=\"middle\">" +
           num(0.5 * (edges.front() + edges.back())) + "</text>\n";
    svg += "<text x=\"" + px(plot_x + plot_w) + "\" y=\"" + px(plot_y + plot_h + 16) + "\" text-anchor=\"end\">" +
           num(edges.back()) + "</text>\n";
    svg += "<text x=\"" + px(plot_x - 6) + "\" y=\"" + px(plot_y + 10) + "\" text-anchor=\"end\">" +
           std::to_string(peak) + "</text>\n";
    svg += "<text x=\"" + px(plot_x - 6) + "\" y=\"" + px(plot_y + plot_h) + "\" text-anchor=\"end\">0</text>\n";
    if (!outside.empty())
      svg += "<text x=\"" + px(plot_x) + "\" y=\"" + px(plot_y + plot_h + 32) + "\" font-size=\"10\">outside the bins: " +
             xml_escape(outside) + "</text>\n";
    svg += "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace pam
