#pragma once
// The lineage file refine writes with --lineage, for tet and triangle
// meshes alike: {"schema": "pam.refine-lineage/1", "input_nodes": N,
// "nodes": [...]}, one record per new node: its id, kind and entity, the
// input cell and barycentric coordinates it was inserted in, and for
// boundary splits the input triangle or edge with its coordinates.

#include <nlohmann/json.hpp>
#include <vector>

#include "mesh/mesh.h"
#include "refine/refine_tets.h"

namespace pam::refine {

// Which input cell a record names first: a tet (with the boundary triangle
// only for a boundary-face split) or, for a triangle mesh, the triangle.
enum class LineageCells { Tets, Triangles };

nlohmann::ordered_json lineage_json(const std::vector<NodeLineage>& lineage, Index input_nodes, LineageCells cells);

}  // namespace pam::refine
