#include "quality/quality_report.h"

#include <array>

#include "core/parallel_chunks.h"

namespace pam {

namespace {

using nlohmann::ordered_json;

ordered_json stats_json(const Stats& s) {
  ordered_json j;
  j["count"] = s.count;
  j["min"] = s.min;
  j["max"] = s.max;
  j["mean"] = s.mean;
  j["median"] = s.median;
  // 1-based position in the element type's block, as MEDIT numbers elements.
  j["min_element"] = s.count ? s.argmin + 1 : 0;
  j["max_element"] = s.count ? s.argmax + 1 : 0;
  return j;
}

ordered_json requirement_json(const RequirementResult& r, const std::string& input) {
  ordered_json j;
  j["expr"] = r.requirement.expr;
  j["input"] = input;
  j["passed"] = r.passed;
  j["evaluated"] = r.evaluated;
  j["failing"] = r.failing;
  j["worst"] = r.worst;
  return j;
}

// Each metric's statistics and histogram, one metric per task on `threads`
// threads (a median is a selection over a copy of a million values); the
// figures do not depend on the count.
struct MetricFigures {
  // By element type (its enum value), then metric.
  std::array<std::vector<Stats>, kElementTypeCount> stats;
  std::array<std::vector<Histogram>, kElementTypeCount> histograms;
};

MetricFigures metric_figures(const MeshQuality& q, const std::vector<const MeshQuality*>& all, int threads) {
  MetricFigures f;
  std::vector<std::pair<ElementType, std::size_t>> tasks;  // (type, metric)
  for (ElementType t : kAllElementTypes) {
    const TypeQuality& tq = q.of(t);
    if (tq.count == 0) continue;
    f.stats[static_cast<std::size_t>(t)].resize(tq.metrics.size());
    f.histograms[static_cast<std::size_t>(t)].resize(tq.metrics.size());
    for (std::size_t k = 0; k < tq.metrics.size(); ++k) tasks.push_back({t, k});
  }
  parallel_chunks(tasks.size(), threads, 1, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t j = begin; j < end; ++j) {
      const auto [t, k] = tasks[j];
      const TypeQuality& tq = q.of(t);
      f.stats[static_cast<std::size_t>(t)][k] = stats(tq.values[k]);
      f.histograms[static_cast<std::size_t>(t)][k] = histogram(tq.values[k], histogram_edges(tq.metrics[k], t, all));
    }
  });
  return f;
}

ordered_json mesh_json(const MeasuredMesh& m, const std::vector<const MeshQuality*>& all, bool by_ref_wanted,
                       int threads) {
  const MeshQuality& q = *m.quality;
  const MetricFigures figures = metric_figures(q, all, threads);
  ordered_json j;
  j["nodes"] = m.mesh->node_count();
  ordered_json counts = ordered_json::object();
  for (ElementType t : kAllElementTypes) counts[element_type_plural(t)] = q.of(t).count;
  j["counts"] = counts;
  j["inverted"] = q.inverted;
  j["degenerate"] = q.degenerate;
  ordered_json validity = ordered_json::object();
  for (ElementType t : kAllElementTypes) {
    if (q.of(t).count == 0) continue;
    validity[element_type_plural(t)] = {{"inverted", q.of(t).inverted}, {"degenerate", q.of(t).degenerate}};
  }
  j["validity"] = validity;
  j["planar"] = q.planar;
  if (!q.size_source.empty()) {
    ordered_json size;
    size["source"] = q.size_source;
    if (q.size > 0) size["target"] = q.size;
    j["size"] = size;
  }

  ordered_json metrics = ordered_json::object();
  for (ElementType t : kAllElementTypes) {
    const TypeQuality& tq = q.of(t);
    if (tq.count == 0 || tq.metrics.empty()) continue;
    ordered_json per = ordered_json::object();
    for (std::size_t k = 0; k < tq.metrics.size(); ++k)
      per[metric_name(tq.metrics[k])] = stats_json(figures.stats[static_cast<std::size_t>(t)][k]);
    metrics[element_type_plural(t)] = per;
  }
  j["metrics"] = metrics;

  if (by_ref_wanted) {
    ordered_json by = ordered_json::object();
    for (ElementType t : kAllElementTypes) {
      const TypeQuality& tq = q.of(t);
      if (tq.count == 0) continue;
      ordered_json list = ordered_json::array();
      for (const RefSummary& r : by_ref(m.mesh->block(t), tq)) {
        ordered_json e;
        e["ref"] = r.ref;
        e["count"] = r.count;
        e["inverted"] = r.inverted;
        e["degenerate"] = r.degenerate;
        ordered_json rm = ordered_json::object();
        for (std::size_t k = 0; k < tq.metrics.size(); ++k) rm[metric_name(tq.metrics[k])] = stats_json(r.metrics[k]);
        e["metrics"] = rm;
        list.push_back(e);
      }
      by[element_type_plural(t)] = list;
    }
    j["by_ref"] = by;
  }

  ordered_json hists = ordered_json::object();
  for (ElementType t : kAllElementTypes) {
    const TypeQuality& tq = q.of(t);
    if (tq.count == 0 || tq.metrics.empty()) continue;
    ordered_json per = ordered_json::object();
    for (std::size_t k = 0; k < tq.metrics.size(); ++k) {
      const Histogram& h = figures.histograms[static_cast<std::size_t>(t)][k];
      per[metric_name(tq.metrics[k])] = {{"edges", h.edges}, {"counts", h.counts}, {"below", h.below}, {"above", h.above}};
    }
    hists[element_type_plural(t)] = per;
  }
  j["histograms"] = hists;
  return j;
}

}  // namespace

nlohmann::ordered_json quality_report(const std::vector<MeasuredMesh>& measured, const QualityReportOptions& options) {
  std::vector<const MeshQuality*> all;
  for (const MeasuredMesh& m : measured) all.push_back(m.quality);

  ordered_json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "quality";
  j["input"] = measured.empty() ? "" : measured.front().path;
  j["output"] = options.output.empty() ? ordered_json(nullptr) : ordered_json(options.output);
  bool passed = true;
  for (const MeasuredMesh& m : measured)
    for (const RequirementResult& r : m.requirements) passed = passed && r.passed;
  j["status"] = passed ? "ok" : "requirements_failed";
  j["exit_code"] = options.exit_code;
  if (!measured.empty()) {
    const ordered_json body = mesh_json(measured.front(), all, options.by_ref, options.threads);
    for (auto it = body.begin(); it != body.end(); ++it) j[it.key()] = *it;
  }
  ordered_json reqs = ordered_json::array();
  for (const MeasuredMesh& m : measured)
    for (const RequirementResult& r : m.requirements) reqs.push_back(requirement_json(r, m.path));
  j["requirements"] = reqs;
  if (!options.figures_from.empty() && !measured.empty()) {
    // What this run measured and what it took from the earlier figures:
    // the work a gate did after a local change.
    std::size_t reused = 0, elements = 0;
    for (const TypeQuality& tq : measured.front().quality->types) {
      reused += tq.reused;
      elements += tq.count;
    }
    j["figures"] = {{"reused_from", options.figures_from}, {"reused", reused}, {"measured", elements - reused}};
  }
  if (measured.size() > 1) {
    ordered_json after;
    after["input"] = measured[1].path;
    const ordered_json body = mesh_json(measured[1], all, options.by_ref, options.threads);
    for (auto it = body.begin(); it != body.end(); ++it) after[it.key()] = *it;
    j["after"] = after;
  }
  return j;
}

}  // namespace pam
