#pragma once
// coarsen's lineage (pam.lineage/1, lineage/lineage.h): each output node is
// the input node it was (compacted ids), kept where it did not move and
// moved where the smoothing moved it; each removed input node merged into
// the output node that took its place; each output element the input
// element it is, or created.

#include "coarsen/coarsen.h"
#include "lineage/lineage.h"

namespace pam::coarsen {

lineage::Lineage coarsen_lineage(const Mesh& input, const CoarsenResult& result);

}  // namespace pam::coarsen
