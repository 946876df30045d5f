#pragma once
// vtcopy's copy of a mesh model onto a changed design model (paper §3),
// over the two design models as loaded: the old mesh model read and checked
// against the old design model, the entities matched (entity_match.h), and
// when the connectivity is the same, the mesh model rebased onto the new
// design model (vt_rebase.h) and its suppressed features measured anew
// (feature_check.h). The tool loads the models and writes the files; what a
// run found is the entity map's content (entity_map.h) and one outcome.

#include <string>
#include <vector>

#include "model/design_model.h"
#include "vt/entity_map.h"

namespace pam {

enum class VtCopyOutcome {
  Copied,                 // same connectivity, every suppressed feature still below the mesh size
  SuppressedFeatureGrew,  // copied, but a suppressed feature is no longer below the mesh size
  ConnectivityChanged,    // nothing copied; the map names what differs
};
// What the report's status says: "done", "suppressed feature grew",
// "connectivity changed".
const char* vtcopy_status(VtCopyOutcome outcome);

struct VtCopyInputs {
  std::string old_model, new_model;  // the design models' paths as given (recorded in the map)
  std::string old_vt;                // the old mesh model's .vt.json; "": the old design model itself
  std::string output;                // where the copy goes (names it in an error)
  double mesh_size = 0;              // H the suppressed features are checked against; 0: the .vt.json's
};

struct VtCopyResult {
  VtCopyOutcome outcome = VtCopyOutcome::Copied;
  // The map file's content: the paths, the correspondence, the rebased
  // mesh model (none unless the connectivity is the same), the feature
  // checks and the mesh size they used (0: none). With NoMeshSize only the
  // paths are filled in.
  EntityMapContent map;
};

// Reads inputs.old_vt (when given) and copies it from old_model onto
// new_model. Throws BadInput for a .vt.json that cannot be read or is not a
// mesh model of old_model, or one that suppresses features with no mesh
// size in it or in inputs.mesh_size; Internal when the copy is not a mesh model of
// new_model with the old one's entities.
VtCopyResult copy_mesh_model(const DesignModel& old_model, const DesignModel& new_model, const VtCopyInputs& inputs);

// "vertex 8, vertex 10, edge 10": the first `at_most` names, then
// " and N more".
std::string entity_names(const std::vector<EntityKey>& keys, std::size_t at_most = 12);

}  // namespace pam
