#include "vt/feature_check.h"

namespace pam {

std::vector<FeatureCheck> check_suppressed_features(const VirtualTopology& old_vt, const DesignModel& old_model,
                                                    const DesignModel& new_model, const EntityCorrespondence& c,
                                                    double mesh_size) {
  std::vector<FeatureCheck> checks;
  for (const SuppressedFeature& sf : old_vt.suppressed) {
    FeatureCheck fc;
    fc.old_entity = {sf.dim, sf.id};
    fc.new_id = c.old_to_new[sf.dim].at(sf.id);
    fc.why = sf.why;
    fc.old_size = old_model.feature_size(fc.old_entity);
    fc.new_size = new_model.feature_size({sf.dim, fc.new_id});
    fc.mesh_size = mesh_size;
    fc.passed = fc.new_size < mesh_size;
    checks.push_back(fc);
  }
  return checks;
}

}  // namespace pam
