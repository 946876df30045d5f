#include "quality/quality_gate.h"

namespace pam {

MeasuredMesh gate_mesh(const std::string& path, const Mesh& mesh, const MeshQuality& quality,
                       const std::vector<Requirement>& requirements) {
  MeasuredMesh m{path, &mesh, &quality, {}};
  for (const Requirement& r : requirements) m.requirements.push_back(evaluate(r, quality));
  return m;
}

bool gates_passed(const MeasuredMesh& measured) {
  for (const RequirementResult& r : measured.requirements)
    if (!r.passed) return false;
  return true;
}

bool measures_nothing(const RequirementResult& result) {
  return result.evaluated == 0 && !result.requirement.type;
}

}  // namespace pam
