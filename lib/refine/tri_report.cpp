#include "refine/tri_report.h"

#include <cmath>

#include "quality/mesh_quality.h"

#include "refine/refine_report.h"

namespace pam::refine {

namespace {

using Json = nlohmann::ordered_json;

Json triangle_quality_summary(const Mesh& m) {
  return element_quality_summary(m, ElementType::Triangle, {Metric::RadiusEdge, Metric::MinAngle, Metric::MaxAngle});
}

}  // namespace

Json triangle_refine_report(const TriangleReportInput& in) {
  const TriangleRefineStats& s = in.result->stats;
  const RefineTriangleOptions& o = *in.options;
  const Mesh& after = in.result->mesh;
  Json j = refine_report_head(in.input, in.output, in.model, s.target_met, in.exit_code);
  j["mesh"] = s.planar ? "planar" : "surface";
  j["options"] = Json{{"radius_edge", o.radius_edge}, {"size", o.size},     {"swap", o.swap},
                      {"insert", o.insert},           {"max_insertions", s.max_insertions},
                      {"fold_angle", o.fold_angle}};
  if (!o.size_map.empty()) j["options"]["size_map"] = size_map_json(o.size_map, s.sizes_graded);
  j["triangles"] = Json{{"before", s.triangles_before},
                        {"after", s.triangles_after},
                        {"kept", s.kept},
                        {"created", s.created},
                        {"removed", s.removed},
                        {"kept_fraction", s.triangles_before ? static_cast<double>(s.kept) / static_cast<double>(s.triangles_before) : 1.0}};
  j["nodes"] = Json{{"before", s.nodes_before}, {"after", s.nodes_after}, {"inserted", s.nodes_after - s.nodes_before}};
  j["insertions"] = Json{{"interior", s.insertions_interior},
                         {"boundary_edge", s.insertions_edge},
                         {"total", s.insertions()},
                         {"rejected", s.rejected},
                         {"skipped_short_edges", s.skipped_short_edges},
                         {"skipped_input_angles", s.skipped_input_angles}};
  j["flips"] = Json{{"swap", s.swap_flips}, {"repair", s.repair_flips}};
  j["bad"] = Json{{"radius_edge_input", s.bad_input},
                  {"radius_edge_before", s.bad_before},
                  {"radius_edge_after", s.bad_after},
                  {"oversized_before", s.oversized_before},
                  {"oversized_after", s.oversized_after}};
  j["quality"] = Json{{"before", triangle_quality_summary(*in.before)}, {"after", triangle_quality_summary(after)}};
  Json areas = Json::array();
  for (const FaceAreaChange& f : s.faces)
    areas.push_back(Json{{"ref", f.ref}, {"before", f.before}, {"after", f.after}, {"relative_change", f.relative_change()}});
  j["areas"] = areas;
  j["max_relative_area_change"] = s.max_relative_area_change;
  j["max_projection_distance"] = s.max_projection;
  j["target_met"] = s.target_met;
  return j;
}

}  // namespace pam::refine
