#pragma once
// A measured mesh against the quality tool's gates (--require): each
// requirement evaluated on the mesh's quality (requirement.h), and whether
// they all passed, which is the tool's exit code.

#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "quality/mesh_quality.h"
#include "quality/quality_report.h"
#include "quality/requirement.h"

namespace pam {

// `mesh` and `quality` (what mesh_quality measured on it) are referred to,
// not copied: they must outlive the result. One result per requirement, in
// the order given.
MeasuredMesh gate_mesh(const std::string& path, const Mesh& mesh, const MeshQuality& quality,
                       const std::vector<Requirement>& requirements);

// True when every requirement passed (none given: true).
bool gates_passed(const MeasuredMesh& measured);

// True for an unqualified requirement that measured no element of the
// mesh, which suggests a mistake; a qualified one on a type the mesh lacks
// is meant to pass (one list of gates for every kind of mesh).
bool measures_nothing(const RequirementResult& result);

}  // namespace pam
