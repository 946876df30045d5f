#include "coarsen/density_check.h"

#include <algorithm>
#include <cmath>

#include "coarsen/collapse_candidates.h"
#include "mesh/topology.h"
#include "simplex/simplex_geometry.h"

namespace pam::coarsen {

DensityCheck check_density(const Mesh& mesh, const CoarsenOptions& o, double fraction) {
  const EdgeTargets targets = coarsen_targets(mesh, o);
  const std::vector<Index> ev2v = unique_edge_nodes(top_elements(mesh), static_cast<Index>(mesh.node_count()));
  DensityCheck d;
  d.fraction = fraction;
  d.edges = static_cast<std::int64_t>(ev2v.size() / 2);
  d.shortest_ratio = d.edges > 0 ? INFINITY : 0;
  for (std::size_t e = 0; 2 * e < ev2v.size(); ++e) {
    const Index a = ev2v[2 * e], b = ev2v[2 * e + 1];
    const double r = targets.ratio(std::sqrt(simplex::dist2(mesh.point(a), mesh.point(b))), a, b);
    d.shortest_ratio = std::min(d.shortest_ratio, r);
    if (r < o.min_length) ++d.short_edges;
  }
  return d;
}

}  // namespace pam::coarsen
