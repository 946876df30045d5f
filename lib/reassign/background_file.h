#pragma once
// The volume background mesh on disk (`reassign --background FILE`), so that
// it is built once for the old mesh and reused for every variant (§4.1.1:
// "can be done once for the original model"). JSON, schema
// "pam.background/1": the old mesh's node count and fingerprint, the
// Delaunay tets over its boundary nodes, and each interior node's containing
// tet with its barycentric weights:
//   {"schema": "pam.background/1", "nodes": N, "fingerprint": "<16 hex>",
//    "tets": [[a, b, c, d], ...],
//    "placements": [[node, a, b, c, d, wa, wb, wc, wd], ...]}
// Node indices are 0-based indices of the old mesh.

#include <cstdint>
#include <string>

#include "mesh/mesh.h"
#include "reassign/background_mesh.h"

namespace pam {

// FNV-1a over the coordinates, the node refs, the corners and every block's
// connectivity and refs: a background built for another mesh is refused.
std::uint64_t mesh_fingerprint(const Mesh& mesh);

std::string background_json(const VolumeBackground& background, const Mesh& old_mesh);

// Throws BadInput naming `path` for a malformed file or one built for another
// mesh (node count or fingerprint differ).
VolumeBackground parse_background(const std::string& text, const std::string& path, const Mesh& old_mesh);

}  // namespace pam
