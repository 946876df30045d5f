#pragma once
// What each element of the new mesh takes its cell values from: an element
// the lineage kept, the old element it is; any other (created, or every
// element under --probe) inherits from the old element of its type holding
// its centroid (element_locator.h), the centroid taken where its nodes'
// values come from in the old mesh (the mixed old coordinates of its
// nodes: the material point, through a lineage; the nodes' own positions
// under --probe).

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace pam::transfer {

struct CellSources {
  std::vector<Index> source;  // per new element (cell order), an old element (cell order)
  std::int64_t kept = 0;       // the lineage's kept elements
  std::int64_t inherited = 0;  // the others
};

// element_source: the lineage's (per new element, kNoIndex when created),
// empty for --probe. node_points: 3 per new node, where its values come
// from in the old mesh. Throws BadInput when an element must inherit and
// the old mesh has no element of its type. Does not depend on `threads`.
CellSources cell_sources(const Mesh& old_mesh, const Mesh& new_mesh, std::span<const Index> element_source,
                         std::span<const double> node_points, int threads);

// The old cell array `in` on the new elements.
DataArray cell_array_from(const DataArray& in, const CellSources& sources);

}  // namespace pam::transfer
