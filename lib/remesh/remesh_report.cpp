#include "remesh/remesh_report.h"

namespace pam::remesh {

using Json = nlohmann::ordered_json;

const char* remesh_status(const RemeshStats& s) {
  if (s.target_met) return "target met";
  return s.remeshed ? "target not met" : "not remeshed";
}

Json remesh_report(const std::string& input, const std::string& output, int exit_code, const RemeshOptions& o,
                   const RemeshStats& s) {
  Json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "remesh-region";
  j["input"] = input;
  j["output"] = output;
  j["status"] = remesh_status(s);
  j["exit_code"] = exit_code;
  j["options"] = Json{{"radius_edge", o.radius_edge},
                      {"min_dihedral", o.min_dihedral},
                      {"layers", o.layers},
                      {"max_attempts", o.max_attempts},
                      {"whole_above", o.whole_above},
                      {"surface_radius_edge", o.surface_radius_edge},
                      {"model_surface_fallback", o.model_surface_fallback},
                      {"whole_from_model", o.whole_from_model}};
  j["failing"] = Json{{"before", s.failing_before},
                      {"inverted_before", s.inverted_before},
                      {"after", s.failing_after},
                      {"inverted_after", s.inverted_after}};
  Json region;
  region["attempts"] = s.attempts;
  region["layers"] = s.layers;
  region["whole"] = s.whole;
  region["from_model_surface"] = s.from_model_surface;
  region["model_surface_collapses"] = s.model_surface_collapses;
  region["tets"] = s.region_tets;
  region["pinched_edges"] = s.pinched_edges;
  region["pinched_vertices"] = s.pinched_vertices;
  Json parts = Json::array();
  for (const RemeshPart& p : s.parts)
    parts.push_back(Json{{"ref", p.ref},
                         {"tets_removed", p.tets_removed},
                         {"tets_created", p.tets_created},
                         {"nodes_inserted", p.nodes_inserted},
                         {"surface_triangles", p.surface_triangles}});
  region["parts"] = parts;
  region["tetgen_switches"] = s.remeshed ? s.switches : "";
  region["failure"] = s.failure;
  j["region"] = region;
  const double before = static_cast<double>(s.tets_before);
  j["tets"] = Json{{"before", s.tets_before},
                   {"after", s.tets_after},
                   {"kept", s.tets_kept},
                   {"removed", s.region_tets},
                   {"created", s.tets_created},
                   {"kept_fraction", before > 0 ? static_cast<double>(s.remeshed ? s.tets_kept : s.tets_before) / before : 1.0},
                   {"remeshed_fraction", before > 0 ? static_cast<double>(s.region_tets) / before : 0.0}};
  j["nodes"] = Json{{"before", s.nodes_before}, {"after", s.nodes_after}, {"deleted", s.nodes_deleted}, {"inserted", s.nodes_inserted}};
  // The surface remesh (with --model): the triangles whose every tet was
  // cut out, and what became of them.
  j["surface"] = Json{{"with_model", s.surface},
                      {"bad_triangles_before", s.bad_triangles_before},
                      {"bad_triangles_after", s.bad_triangles_after},
                      {"patch_triangles", s.patch_triangles},
                      {"triangles_removed", s.triangles_removed},
                      {"triangles_created", s.triangles_created},
                      {"nodes_inserted", s.surface_nodes_inserted}};
  j["quality_after"] = Json{{"worst_radius_edge", s.worst_radius_edge_after}, {"min_dihedral", s.min_dihedral_after}};
  j["remeshed"] = s.remeshed;
  j["target_met"] = s.target_met;
  return j;
}

}  // namespace pam::remesh
