#include "coarsen/coarsen_report.h"

#include <algorithm>

namespace pam::coarsen {

namespace {

using Json = nlohmann::ordered_json;

Json quality_json(const CoarsenQuality& q, bool tets) {
  Json j;
  j["count"] = q.elements;
  j["inverted"] = q.inverted;
  j["worst_radius_edge"] = q.worst_radius_edge;
  j["over_radius_edge"] = q.over_radius_edge;
  if (tets) {
    j["min_dihedral"] = q.min_dihedral;
    j["under_min_dihedral"] = q.under_min_dihedral;
    j["worst_triangle_radius_edge"] = q.worst_triangle_radius_edge;
  } else {
    j["min_angle"] = q.min_angle;
  }
  return j;
}

}  // namespace

Json coarsen_report(const CoarsenReportInput& in) {
  const CoarsenStats& s = in.result->stats;
  const CoarsenOptions& o = *in.options;
  Json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "coarsen";
  j["input"] = in.input;
  j["output"] = in.output;
  j["model"] = in.model;
  j["status"] = s.target_met ? "target met" : "target not met";
  j["exit_code"] = in.exit_code;
  j["mesh"] = s.tets ? "tetrahedra" : s.planar ? "planar triangles" : "surface triangles";
  Json opts;
  opts["size"] = o.size;
  if (!o.size_map.empty()) {
    const auto [lo, hi] = std::minmax_element(o.size_map.sizes.begin(), o.size_map.sizes.end());
    opts["size_map"] = Json{{"source", o.size_map.source}, {"nodes", o.size_map.sizes.size()}, {"min", *lo}, {"max", *hi}};
  }
  opts["size_from"] = in.size_from;
  opts["size_lineage"] = in.size_lineage;
  opts["min_length"] = o.min_length;
  opts["radius_edge"] = o.radius_edge;
  opts["min_dihedral"] = o.min_dihedral;
  opts["swap"] = o.swap;
  opts["smooth"] = o.smooth;
  opts["quality_pass"] = o.quality_pass;
  opts["relocate"] = o.relocate;
  j["options"] = opts;
  j["elements"] = Json{{"before", s.quality_before.elements},
                       {"after", s.quality_after.elements},
                       {"kept", s.kept},
                       {"created", s.created},
                       {"removed", s.removed},
                       {"kept_fraction", s.quality_before.elements
                                             ? static_cast<double>(s.kept) / static_cast<double>(s.quality_before.elements)
                                             : 1.0}};
  j["nodes"] = Json{{"before", s.nodes_before}, {"after", s.nodes_after}, {"merged", s.nodes_before - s.nodes_after}};
  j["collapses"] = Json{{"total", s.collapses()},
                        {"edge", s.collapses_by_dim[1]},
                        {"face", s.collapses_by_dim[2]},
                        {"volume", s.collapses_by_dim[3]},
                        {"quality_pass", s.quality_collapses},
                        {"relocated", s.relocated_collapses}};
  Json rejected;
  for (int r = 1; r < kRejectionCount; ++r) rejected[rejection_name(static_cast<Rejection>(r))] = s.rejected[static_cast<std::size_t>(r)];
  j["rejected"] = rejected;
  j["short_edges"] = Json{{"before", s.short_before}, {"after", s.short_after}};
  j["passes"] = s.passes;
  j["flips"] = s.flips;
  j["smoothing_moves"] = s.smoothing_moves;
  j["quality"] = Json{{"before", quality_json(s.quality_before, s.tets)}, {"after", quality_json(s.quality_after, s.tets)}};
  Json regions = Json::array();
  for (const RegionMeasure& r : s.regions)
    regions.push_back(Json{{"ref", r.ref}, {"before", r.before}, {"after", r.after}, {"relative_change", r.relative_change()}});
  j[s.tets ? "volumes" : "areas"] = regions;
  j["max_relative_change"] = s.max_relative_region_change;
  j["target_met"] = s.target_met;
  return j;
}

Json density_report(const std::string& input, const std::string& size_from, int exit_code, const CoarsenOptions& o,
                    const DensityCheck& d, const std::string& size_lineage, const std::string& targets) {
  Json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "coarsen";
  j["mode"] = "check";
  j["input"] = input;
  j["output"] = nullptr;
  j["status"] = d.over_dense() ? "over-dense" : "not over-dense";
  j["exit_code"] = exit_code;
  j["options"] = Json{{"size", o.size},
                      {"size_from", size_from},
                      {"size_lineage", size_lineage},
                      {"min_length", o.min_length},
                      {"max_length", d.max_length},
                      {"min_fraction", d.fraction}};
  if (!o.size_map.empty()) j["options"]["size_map_source"] = o.size_map.source;
  if (!targets.empty()) j["options"]["targets"] = targets;
  j["edges"] = d.edges;
  j["short_edges"] = d.short_edges;
  j["shortest_ratio"] = d.shortest_ratio;
  j["over_dense"] = d.over_dense();
  j["long_edges"] = d.long_edges;
  j["longest_ratio"] = d.longest_ratio;
  j["under_dense"] = d.under_dense();
  return j;
}

}  // namespace pam::coarsen
