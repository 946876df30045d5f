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
  DensityCheck d;
  d.fraction = fraction;
  d.max_length = max_length;
  d.edges = static_cast<std::int64_t>(ev2v.size() / 2);
  d.shortest_ratio = d.edges > 0 ? INFINITY : 0;
  for (std::size_t e = 0; 2 * e < ev2v.size(); ++e) {
    const Index a = ev2v[2 * e], b = ev2v[2 * e + 1];
    const double length = std::sqrt(simplex::dist2(mesh.point(a), mesh.point(b)));
    // An original's edge needs no lookup: it is edge e of the list.
    const double r = as_original ? targets.ratio_of_original_edge(length, static_cast<Index>(e)) : targets.ratio(length, a, b);
    d.shortest_ratio = std::min(d.shortest_ratio, r);
    if (r < o.min_length) ++d.short_edges;
    // A copy's edge is long when it stretched past max_length: against its
    // own length in the original, not the size at its ends, which is a mean
    // of the edges there (a tet's long edges are over sqrt 2 of that mean in
    // any original).
    const double stretch = as_original ? length / targets.original_length(static_cast<Index>(e)) : r;
    d.longest_ratio = std::max(d.longest_ratio, stretch);
    if (stretch > max_length) ++d.long_edges;
  }
  return d;
}

}  // namespace pam::coarsen
