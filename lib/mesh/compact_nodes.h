#pragma once
// Dropping nodes from a mesh and numbering the rest densely (ARCHITECTURE
// §2.6: only tools that remove nodes compact the numbering, and they record
// old -> new). The nodes kept keep their relative order, so a node's new id
// is the number of kept nodes before it.

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

// old -> new for each node of `keep` (1: kept), kNoIndex for a dropped one.
std::vector<Index> compacted_node_ids(std::span<const std::uint8_t> keep);

// `mesh` without the dropped nodes: elements, corners, required vertices,
// node refs, point data and MSH node classification renumbered by
// `old_to_new` (from compacted_node_ids). A corner or required vertex that
// was dropped is dropped with it. Throws Internal when an element uses a
// dropped node.
Mesh compact_nodes(const Mesh& mesh, std::span<const Index> old_to_new);

}  // namespace pam
