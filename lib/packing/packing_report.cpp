#include "packing/packing_report.h"

#include "coarsen/rejection.h"

namespace pam::packing {

namespace {

using Json = nlohmann::ordered_json;

Json check_json(const PackingCheck& c) {
  return Json{{"simplices", c.simplices}, {"gaps", c.gaps},         {"worst_gap_ratio", c.worst_gap},
              {"edges", c.edges},         {"overlaps", c.overlaps}, {"worst_overlap_ratio", c.worst_overlap},
              {"beta_reached", c.beta_reached}};
}

Json quality_json(const PackingQuality& q, bool tets) {
  Json j{{"elements", q.elements}, {"worst_radius_edge", q.worst_radius_edge}, {"over_radius_edge", q.over_radius_edge}};
  if (tets) {
    j["min_dihedral"] = q.min_angle;
    j["under_min_dihedral"] = q.under_min_dihedral;
    j["boundary_triangles_over_radius_edge"] = q.boundary_over_radius_edge;
  } else {
    j["min_angle"] = q.min_angle;
  }
  return j;
}

Json by_dim(const std::array<std::int64_t, 4>& n) {
  return Json{{"edge", n[1]}, {"face", n[2]}, {"volume", n[3]}, {"total", n[1] + n[2] + n[3]}};
}

}  // namespace

Json packing_report(const PackingReportInput& in) {
  const PackingStats& s = in.result->stats;
  const PackingOptions& o = *in.options;
  Json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "refine";
  j["input"] = in.input;
  j["output"] = in.output;
  j["model"] = in.model;
  j["status"] = s.target_met ? "target met" : "target not met";
  j["exit_code"] = in.exit_code;
  j["engine"] = "pam";
  j["method"] = "packing";
  j["mesh"] = s.tets ? "tetrahedral" : "triangle";
  j["options"] = Json{{"beta", o.bounds.beta},          {"overlap", o.bounds.overlap}, {"radius_edge", o.radius_edge},
                      {"min_dihedral", s.tets ? o.min_dihedral : 0.0}, {"remove", o.remove},
                      {"max_rounds", o.max_rounds}, {"max_insertions", o.max_insertions}, {"smooth", o.smooth}};
  j["spacing"] = Json{{"source", in.spacing},
                      {"feature_samples", s.feature_samples},
                      {"feature_bound_nodes", s.feature_bound},
                      {"lipschitz_limited_nodes", s.spacing_limited},
                      {"min", s.spacing_min},
                      {"max", s.spacing_max}};
  j["packing"] = Json{{"rounds", s.rounds},
                      {"before", check_json(s.before)},
                      {"after_insertions", check_json(s.after_insertion)},
                      {"after", check_json(s.after)}};
  j["insertions"] = by_dim(s.insertions_by_dim);
  j["insertions"]["for_slivers"] = s.sliver_insertions;
  j["insertions"]["final_step"] = s.final_insertions;
  j["packing"]["final_step"] = s.final_step;
  j["removals"] = by_dim(s.removals_by_dim);
  Json refused;
  for (int r = 1; r < coarsen::kRejectionCount; ++r)
    refused[coarsen::rejection_name(static_cast<coarsen::Rejection>(r))] = s.removals_refused[static_cast<std::size_t>(r)];
  j["removals"]["refused_by_last_removal"] = refused;
  j["nodes"] = Json{{"before", s.nodes_before}, {"after_insertions", s.nodes_after_insertion}, {"after", s.nodes_after}};
  const std::int64_t before = s.quality_before.elements;
  j["elements"] = Json{{"before", before},
                       {"after", s.quality_after.elements},
                       {"kept", s.kept},
                       {"created", s.created},
                       {"removed", s.removed},
                       {"kept_fraction", before ? static_cast<double>(s.kept) / static_cast<double>(before) : 1.0}};
  j["smoothing"] = Json{{"ran", s.smoothed},
                        {"quality_before", quality_json(s.quality_before_smoothing, s.tets)},
                        {"region_elements", s.smoothing_region},
                        {"nodes_moved", s.smoothing_moved}};
  j["quality"] = Json{{"before", quality_json(s.quality_before, s.tets)}, {"after", quality_json(s.quality_after, s.tets)}};
  j["target_met"] = s.target_met;
  return j;
}

}  // namespace pam::packing
