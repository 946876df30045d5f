#pragma once
// Chaining lineages: the lineage of stage A (X -> Y) followed by stage B
// (Y -> Z) is the lineage X -> Z. A node kept by both is kept; kept by one
// and moved by the other, moved; a node B inserted among nodes A inserted
// is the mix of their mixes (weights multiplied out, equal input nodes
// summed, in order of first appearance), placed in the input element A kept
// of the one B named (none when A created it). Input nodes A merged follow
// the node they merged into through B; a node B removes that came from an
// input node removes that input node.

#include "lineage/lineage.h"

namespace pam::lineage {

// Throws BadInput when B's input is not A's output (node or element counts).
Lineage compose(const Lineage& a, const Lineage& b);

}  // namespace pam::lineage
