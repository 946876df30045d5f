#pragma once
// The coarsening driver on a tetrahedral mesh (coarsen.h says what it
// does): passes over the short edges, shortest first, each collapse tried
// in both directions and applied in the one whose new tets are best;
// later passes look only at edges around what the last one changed. Then
// 2-3 / 3-2 flips of the touched tets where they lower the worst
// radius-edge, and a guarded move of each touched interior node to the
// centre of its neighbours where that raises its star's smallest dihedral
// without passing the bounds.

#include "coarsen/coarsen.h"

namespace pam::coarsen {

CoarsenResult coarsen_tets(const Mesh& mesh, const MeshModel* model, const CoarsenOptions& options);

}  // namespace pam::coarsen
