#pragma once
// The parameter check of paper §3 (Figure 4): a feature suppressed because
// it was smaller than the mesh size must still be smaller in the new model,
// or the copied mesh would not follow a feature that now matters.

#include <vector>

#include "model/design_model.h"
#include "vt/entity_match.h"
#include "vt/virtual_topology.h"

namespace pam {

struct FeatureCheck {
  EntityKey old_entity;   // design entity in the old model
  int new_id = 0;         // its id in the new model
  std::string why;        // as the .vt.json recorded it
  double old_size = 0;    // DesignModel::feature_size in the old model
  double new_size = 0;    // ... in the new model
  double mesh_size = 0;
  bool passed = false;    // new_size < mesh_size
};

// One check per suppressed feature of `old_vt`, in file order.
// `correspondence` must be complete.
std::vector<FeatureCheck> check_suppressed_features(const VirtualTopology& old_vt, const DesignModel& old_model,
                                                    const DesignModel& new_model,
                                                    const EntityCorrespondence& correspondence, double mesh_size);

}  // namespace pam
