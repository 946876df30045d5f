#include "coarsen/density_check.h"

#include <algorithm>
#include <cmath>

#include "coarsen/collapse_candidates.h"
#include "mesh/topology.h"
#include "simplex/simplex_geometry.h"

namespace pam::coarsen {

namespace {

// Whether the two sets hold the same elements, in the same blocks and order
// (a copy that only moved nodes): then they have the same edges.
bool same_elements(const ElementSet& x, const ElementSet& y) {
  if (x.spans().size() != y.spans().size()) return false;
  for (std::size_t k = 0; k < x.spans().size(); ++k) {
    const ElementSpan& a = x.spans()[k];
    const ElementSpan& b = y.spans()[k];
    if (a.type != b.type || a.count != b.count) return false;
    const std::size_t n = static_cast<std::size_t>(a.count) * static_cast<std::size_t>(nodes_per_element(a.type));
    if (!std::equal(a.nodes, a.nodes + n, b.nodes)) return false;
  }
  return true;
}

}  // namespace

DensityCheck check_density(const Mesh& mesh, const CoarsenOptions& o, double fraction, double max_length) {
  const EdgeTargets targets = coarsen_targets(mesh, o);
  // The original's edges were listed for the targets; a copy with the same
  // ids (no lineage) and elements has them too, and is not listed again.
  const ElementSet top = top_elements(mesh);
  const bool as_original = o.size_from && !o.size_lineage && o.size_from->node_count() == mesh.node_count() &&
                           same_elements(top, top_elements(*o.size_from));
  const std::vector<Index> listed =
      as_original ? std::vector<Index>{} : unique_edge_nodes(top, static_cast<Index>(mesh.node_count()));
  const std::vector<Index>& ev2v = as_original ? targets.original_edge_nodes() : listed;
  // An original's edge needs no lookup: it is edge e of the list. A copy's
  // edge is long when it stretched past max_length: against its own length
  // in the original, not the size at its ends, which is a mean of the edges
  // there (a tet's long edges are over sqrt 2 of that mean in any original).
  if (as_original)
    return count_density(
        mesh, ev2v.data(), ev2v.size() / 2, o.min_length, fraction, max_length,
        [&](std::size_t e, double length) { return targets.ratio_of_original_edge(length, static_cast<Index>(e)); },
        [&](std::size_t e, double length, double) { return length / targets.original_length(static_cast<Index>(e)); });
  return count_density(
      mesh, ev2v.data(), ev2v.size() / 2, o.min_length, fraction, max_length,
      [&](std::size_t e, double length) { return targets.ratio(length, ev2v[2 * e], ev2v[2 * e + 1]); },
      [](std::size_t, double, double r) { return r; });
}

}  // namespace pam::coarsen
