#pragma once
// The node mixes of --probe, with no lineage: each new node located in the
// old mesh's tetrahedra (or a planar mesh's triangles) by its position
// (element_locator.h), its values the barycentric mix of that element's
// nodes; a node outside the old mesh extrapolated from the element nearest
// in barycentric terms. The baseline the lineage is measured against (gmsh's
// probe, MOAB's coupler do this).

#include <cstdint>

#include "transfer/node_mixes.h"

namespace pam::transfer {

struct ProbeCounts {
  std::int64_t inside = 0;        // in (or on) an old element
  std::int64_t extrapolated = 0;  // outside the old mesh
};

// Throws BadInput when the old mesh has neither tetrahedra nor planar
// triangles. The result does not depend on `threads`.
NodeMixes probe_mixes(const Mesh& old_mesh, const Mesh& new_mesh, int threads, ProbeCounts* counts = nullptr);

// The old top-dimensional block probe_mixes locates in.
ElementType probe_block(const Mesh& old_mesh);

}  // namespace pam::transfer
