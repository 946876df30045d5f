#include "model/model_report.h"

namespace pam {

nlohmann::ordered_json entity_counts_json(const DesignModel& model) {
  nlohmann::ordered_json j;
  for (int dim = 0; dim <= 3; ++dim) j[entity_dim_plural(dim)] = model.ids(dim).size();
  return j;
}

nlohmann::ordered_json compile_report(const DesignModel& model, std::uint64_t bytes,
                                      const std::vector<std::string>& notes) {
  std::size_t segments = 0, triangles = 0;
  for (int e : model.ids(1)) {
    const std::size_t points = model.edge_polyline(e).size();
    segments += points > 1 ? points - 1 : 0;
  }
  for (int f : model.ids(2)) triangles += model.face_triangles(f).size();
  nlohmann::ordered_json j;
  j["counts"] = entity_counts_json(model);
  j["nodes"] = model.node_count();
  j["segments"] = segments;
  j["triangles"] = triangles;
  j["bytes"] = bytes;
  j["notes"] = notes;
  return j;
}

}  // namespace pam
