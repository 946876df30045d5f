#pragma once
// Copying a mesh model onto a changed design model (paper §3: "the virtual
// topology model can be simply copied on top of the new design model").

#include "vt/entity_match.h"
#include "vt/mesh_model.h"

namespace pam {

// The old mesh model's virtual topology with every design id replaced by its
// new id. Mesh-model ids do not change (they are the old mesh's refs), so a
// design entity whose id changed and that no composite names gets a
// one-member composite under its old id. `correspondence` must be complete.
// Suppressed features keep their recorded size (the check measures anew).
VirtualTopology rebase_virtual_topology(const MeshModel& old_mesh_model, const EntityCorrespondence& correspondence);

}  // namespace pam
