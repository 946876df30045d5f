#pragma once
// The JSON report of `refine` on a triangle mesh, laid
// out as the tet engine's (refine_report.h): same schema names and keys,
// with "triangles" in place of "tets" and face areas in place of region
// volumes. ordered_json keeps key order stable so reruns are byte-identical.

#include <nlohmann/json.hpp>
#include <string>

#include "mesh/mesh.h"
#include "refine/refine_triangles.h"

namespace pam::refine {

struct TriangleReportInput {
  std::string input;
  std::string output;
  std::string model;  // "" without --model
  int exit_code = 0;
  const Mesh* before = nullptr;
  const TriangleRefineResult* result = nullptr;
  const RefineTriangleOptions* options = nullptr;
};

nlohmann::ordered_json triangle_refine_report(const TriangleReportInput& in);

}  // namespace pam::refine
