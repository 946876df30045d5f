#pragma once
// The lineage (pam.lineage/1, docs/lineage.md) of a run of sheet
// operations, read off the edited hex mesh: each output node kept or moved
// (an input node, renumbered densely after removals) or inserted (a split
// node, a mix of input nodes along its axis edge); each input node a
// removal merged, `merged` into the output node that took its place; each
// inner node of a re-swept part (resweep.h), `deleted`; each
// element kept when its nodes are the input element's, else created.

#include "hex/hex_mesh.h"
#include "lineage/lineage.h"
#include "vt/mesh_model.h"

namespace pam::hex {

// `input` is the mesh `h` was made from; `output` = to_mesh(h, &old_to_new).
lineage::Lineage sheet_lineage(const Mesh& input, const HexMesh& h, const std::vector<Index>& old_to_new,
                               const MeshModel* model);

}  // namespace pam::hex
