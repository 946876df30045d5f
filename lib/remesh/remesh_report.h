#pragma once
// The JSON report of the remesh-region tool (schema "pam.report/1", laid
// out as schemas/remesh-region-report.schema.json). ordered_json keeps the
// key order stable, so reruns are byte-identical.

#include <nlohmann/json.hpp>
#include <string>

#include "remesh/remesh_region.h"

namespace pam::remesh {

// The status: "target met" (no tet fails after), "target not met" (a
// filling was stitched in, some tets still fail), "not remeshed" (no
// attempt could fill the region: the mesh is the input's).
const char* remesh_status(const RemeshStats& s);

nlohmann::ordered_json remesh_report(const std::string& input, const std::string& output, int exit_code,
                                     const RemeshOptions& options, const RemeshStats& stats);

}  // namespace pam::remesh
