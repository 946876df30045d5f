#pragma once
// The JSON report of the quality tool (schema "pam.report/1", the
// schemas/quality-report.schema.json layout). ordered_json keeps the key
// order stable, so reruns give byte-identical reports.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "quality/mesh_quality.h"
#include "quality/requirement.h"

namespace pam {

struct MeasuredMesh {
  std::string path;
  const Mesh* mesh = nullptr;
  const MeshQuality* quality = nullptr;
  std::vector<RequirementResult> requirements;
};

struct QualityReportOptions {
  std::string output;  // "" when no mesh was written
  int exit_code = 0;
  bool by_ref = false;
  // Threads for the per-metric figures (statistics, histograms); the report
  // is the same for any count.
  int threads = 1;
  // --reuse-figures: the figures file the first mesh's unchanged elements
  // took their figures from ("": none; no "figures" object).
  std::string figures_from;
};

// measured: one or two meshes; the first is described at the top level, the
// second (the "after" of a comparison) under "after". Histograms of both use
// the same bin edges.
nlohmann::ordered_json quality_report(const std::vector<MeasuredMesh>& measured, const QualityReportOptions& options);

}  // namespace pam
