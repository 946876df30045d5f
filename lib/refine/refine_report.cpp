#include "refine/refine_report.h"

#include <algorithm>
#include <map>

#include "quality/mesh_quality.h"
#include "quality/simplex_metrics.h"

namespace pam::refine {

using simplex::QualityFloor;
using simplex::TetBlockQuality;
using sizing::SizeMap;

namespace {

using Json = nlohmann::ordered_json;

std::map<Ref, long double> volumes_by_ref(const Mesh& m) {
  std::map<Ref, long double> out;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    out[t.refs[e]] += tet_metrics(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])).volume;
  }
  return out;
}

// The same summary from figures refine already measured.
Json tet_quality_summary(const TetBlockQuality& q) {
  Json j;
  j["count"] = q.count;
  j["inverted"] = q.inverted;
  j["degenerate"] = q.degenerate;
  const std::pair<Metric, const Stats*> columns[] = {{Metric::RadiusEdge, &q.radius_edge},
                                                     {Metric::MinDihedral, &q.min_dihedral},
                                                     {Metric::MaxDihedral, &q.max_dihedral},
                                                     {Metric::MeanRatio, &q.mean_ratio},
                                                     {Metric::ScaledJacobian, &q.scaled_jacobian}};
  for (const auto& [metric, s] : columns) j[metric_name(metric)] = stats_json(*s);
  return j;
}

Json tet_quality_summary(const Mesh& m) {
  return element_quality_summary(m, ElementType::Tetrahedron,
                                 {Metric::RadiusEdge, Metric::MinDihedral, Metric::MaxDihedral, Metric::MeanRatio,
                                  Metric::ScaledJacobian});
}

}  // namespace

Json stats_json(const Stats& s) { return Json{{"min", s.min}, {"max", s.max}, {"mean", s.mean}, {"median", s.median}}; }

Json element_quality_summary(const Mesh& m, ElementType type, const std::vector<Metric>& metrics) {
  QualityOptions qo;
  qo.metrics = metrics;
  const MeshQuality q = mesh_quality(m, qo);
  const TypeQuality& tq = q.of(type);
  Json j;
  j["count"] = tq.count;
  j["inverted"] = tq.inverted;
  j["degenerate"] = tq.degenerate;
  for (Metric metric : qo.metrics) {
    const std::vector<double>* v = tq.find(metric);
    if (!v) continue;
    j[metric_name(metric)] = stats_json(stats(*v));
  }
  return j;
}

std::vector<RegionVolume> region_volumes(const Mesh& before, const Mesh& after) {
  return region_volumes(volumes_by_ref(before), volumes_by_ref(after));
}

std::vector<RegionVolume> region_volumes(const std::map<Ref, long double>& b, const std::map<Ref, long double>& a) {
  std::map<Ref, RegionVolume> all;
  for (const auto& [ref, v] : b) all[ref] = {ref, static_cast<double>(v), 0.0};
  for (const auto& [ref, v] : a) {
    all[ref].ref = ref;
    all[ref].after = static_cast<double>(v);
  }
  std::vector<RegionVolume> out;
  for (const auto& [ref, v] : all) out.push_back(v);
  return out;
}

Json size_map_json(const SizeMap& map, std::int64_t sizes_graded) {
  const auto [lo, hi] = std::minmax_element(map.sizes.begin(), map.sizes.end());
  return Json{{"source", map.source}, {"nodes", map.sizes.size()},  {"min", *lo},
              {"max", *hi},           {"gradation", map.gradation}, {"sizes_graded", sizes_graded}};
}

Json refine_report_head(const std::string& input, const std::string& output, const std::string& model,
                        bool target_met, int exit_code) {
  Json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "refine";
  j["input"] = input;
  j["output"] = output;
  j["model"] = model;
  j["status"] = target_met ? "target met" : "target not met";
  j["exit_code"] = exit_code;
  j["engine"] = "pam";
  return j;
}

Json refine_left_json(const RefineStats& s, const RefineOptions& o) {
  Json left = Json::array();
  if (s.bad_after > 0)
    left.push_back(Json{{"metric", "radius_edge"}, {"bound", o.radius_edge}, {"failing", s.bad_after},
                        {"worst", s.worst_radius_edge_after}});
  if (s.oversized_after > 0)
    left.push_back(Json{{"metric", "edge_over_size"}, {"bound", 1.5}, {"failing", s.oversized_after},
                        {"worst", 1.5 * s.worst_size_ratio_after}});
  if (s.slivers_after > 0)
    left.push_back(Json{{"metric", "min_dihedral"}, {"bound", o.min_dihedral}, {"failing", s.slivers_after},
                        {"worst", s.worst_min_dihedral_after}});
  return left;
}

Json refine_report(const RefineReportInput& in) {
  const RefineStats& s = in.result->stats;
  const RefineOptions& o = *in.options;
  const Mesh& after = in.result->mesh;
  Json j = refine_report_head(in.input, in.output, in.model, s.target_met, in.exit_code);
  j["options"] = Json{{"radius_edge", o.radius_edge}, {"min_dihedral", o.min_dihedral}, {"size", o.size},
                      {"swap", o.swap},           {"insert", o.insert},             {"sliver", o.sliver},
                      {"max_insertions", s.max_insertions}, {"min_edge_fraction", o.min_edge_fraction},
                      {"progress_window", o.progress_window}, {"give_up", o.give_up}};
  if (!o.size_map.empty()) j["options"]["size_map"] = size_map_json(o.size_map, s.sizes_graded);
  const std::size_t tets_before = in.before->block(ElementType::Tetrahedron).size();
  j["tets"] = Json{{"before", tets_before},
                   {"after", after.block(ElementType::Tetrahedron).size()},
                   {"kept", s.kept},
                   {"created", s.created},
                   {"removed", s.removed},
                   {"kept_fraction", tets_before ? static_cast<double>(s.kept) / static_cast<double>(tets_before) : 1.0}};
  j["nodes"] = Json{{"before", in.before->node_count()},
                    {"after", after.node_count()},
                    {"inserted", after.node_count() - in.before->node_count()}};
  j["insertions"] = Json{{"interior", s.insertions_interior},
                         {"boundary_face", s.insertions_face},
                         {"boundary_edge", s.insertions_edge},
                         {"total", s.insertions()},
                         {"rejected", s.rejected},
                         {"alternatives", s.alternatives},
                         {"sliver", s.insertions_sliver},
                         {"relaxed_floor", s.relaxed},
                         {"no_floor", s.unfloored},
                         {"skipped_short_edges", s.skipped_short_edges},
                         {"guarded_edge_splits", s.guarded_edge_splits}};
  j["flips"] = Json{{"swap", Json{{"2-3", s.swap_flips.flip23}, {"3-2", s.swap_flips.flip32}}},
                    {"sliver", Json{{"2-3", s.sliver_flips.flip23}, {"3-2", s.sliver_flips.flip32},
                                    {"edge_removal", s.sliver_flips.edge_removal}}}};
  j["perturbations"] = s.perturbations;
  j["boundary_perturbations"] = s.boundary_perturbations;
  j["bad"] = Json{{"radius_edge_before", s.bad_before}, {"radius_edge_after", s.bad_after},
                  {"oversized_before", s.oversized_before}, {"oversized_after", s.oversized_after},
                  {"slivers_before", s.slivers_before}, {"slivers_after", s.slivers_after},
                  {"slivers_below_bound_after", s.slivers_below_bound}};
  j["left"] = refine_left_json(s, o);
  j["stop"] = Json{{"reason", refine_stop_name(s.stop)}, {"insertions", s.insertions()}};
  const QualityFloor& f = in.result->floor;
  j["quality_floor"] = Json{{"enabled", o.quality_floor},
                            {"sliver_bound", s.sliver_bound},
                            {"max_radius_edge", f.max_radius_edge},
                            {"min_dihedral", f.min_dihedral},
                            {"max_dihedral", f.max_dihedral},
                            {"min_mean_ratio", f.min_mean_ratio},
                            {"min_scaled_jacobian", f.min_scaled_jacobian},
                            {"failing_before_repair", s.floor_failing_before_repair},
                            {"failing_after", s.floor_failing_after},
                            {"repair_moves", s.floor_repair_moves},
                            {"rerun_without_loose_last_resort", s.loose_rerun},
                            {"kept_rerun", s.loose_rerun_kept}};
  const TetBlockQuality &qb = in.result->quality_before, &qa = in.result->quality_after;
  const bool measured = qb.known && qa.known;
  j["quality"] = Json{{"before", measured ? tet_quality_summary(qb) : tet_quality_summary(*in.before)},
                      {"after", measured ? tet_quality_summary(qa) : tet_quality_summary(after)}};
  Json vols = Json::array();
  double worst = 0;
  for (const RegionVolume& v : measured ? region_volumes(qb.volume_by_ref, qa.volume_by_ref)
                                        : region_volumes(*in.before, after)) {
    vols.push_back(Json{{"ref", v.ref}, {"before", v.before}, {"after", v.after}, {"relative_change", v.relative_change()}});
    worst = std::max(worst, std::abs(v.relative_change()));
  }
  j["volumes"] = vols;
  j["max_relative_volume_change"] = worst;
  j["max_projection_distance"] = s.max_projection;
  j["target_met"] = s.target_met;
  return j;
}

}  // namespace pam::refine
