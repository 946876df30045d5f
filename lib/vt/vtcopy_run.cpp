#include "vt/vtcopy_run.h"

#include "core/error.h"
#include "vt/feature_check.h"
#include "vt/mesh_model.h"
#include "vt/virtual_topology.h"
#include "vt/vt_rebase.h"

namespace pam {

const char* vtcopy_status(VtCopyOutcome outcome) {
  switch (outcome) {
    case VtCopyOutcome::Copied: return "done";
    case VtCopyOutcome::SuppressedFeatureGrew: return "suppressed feature grew";
    case VtCopyOutcome::ConnectivityChanged: return "connectivity changed";
  }
  return "";
}

VtCopyResult copy_mesh_model(const DesignModel& old_model, const DesignModel& new_model, const VtCopyInputs& in) {
  VtCopyResult result;
  EntityMapContent& content = result.map;
  content.old_model = in.old_model;
  content.new_model = in.new_model;
  content.old_vt = in.old_vt;
  VirtualTopology old_vt;
  if (!in.old_vt.empty()) old_vt = read_virtual_topology(in.old_vt);
  const MeshModel old_mm(old_model, old_vt, in.old_vt);
  // Suppressed features and no mesh size: bad input naming the .vt.json.
  const double h = suppression_mesh_size(old_vt, in.mesh_size, in.old_vt);

  content.mesh_size = h;
  content.correspondence = match_entities(old_model, new_model);
  const EntityCorrespondence& c = content.correspondence;
  if (!c.complete) {
    result.outcome = VtCopyOutcome::ConnectivityChanged;
    return result;
  }
  VirtualTopology new_vt = rebase_virtual_topology(old_mm, c);
  // The copy must be a mesh model of the new design with the same entities.
  const MeshModel new_mm(new_model, new_vt, in.output);
  for (int dim = 0; dim <= 3; ++dim)
    if (new_mm.ids(dim) != old_mm.ids(dim))
      throw_internal("the copied mesh model has other " + std::string(entity_dim_plural(dim)) + " than the old one");
  content.mesh_model = std::move(new_vt);
  content.feature_checks = check_suppressed_features(old_vt, old_model, new_model, c, h);
  result.outcome = VtCopyOutcome::Copied;
  for (const FeatureCheck& fc : content.feature_checks)
    if (!fc.passed) result.outcome = VtCopyOutcome::SuppressedFeatureGrew;
  return result;
}

std::string entity_names(const std::vector<EntityKey>& keys, std::size_t at_most) {
  std::string s;
  for (std::size_t i = 0; i < keys.size() && i < at_most; ++i) s += (i ? ", " : "") + entity_name(keys[i]);
  if (keys.size() > at_most) s += " and " + std::to_string(keys.size() - at_most) + " more";
  return s;
}

}  // namespace pam
