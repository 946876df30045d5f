#pragma once
// A mesh with its nodes numbered again by a one-to-one map (compact_nodes.h
// drops nodes and keeps the relative order; this keeps every node and puts
// each where the map says).

#include <span>

#include "mesh/mesh.h"

namespace pam {

// `mesh` with node n as node new_id[n]: coordinates, node refs, point data,
// MSH node classification, elements, corners and required vertices (the
// lists in their order, ids mapped). new_id must be a permutation of
// [0, node_count); throws Internal otherwise.
Mesh permute_nodes(const Mesh& mesh, std::span<const Index> new_id);

}  // namespace pam
