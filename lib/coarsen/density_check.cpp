#include "coarsen/density_check.h"

#include <algorithm>
#include <cmath>

#include "coarsen/collapse_candidates.h"
#include "mesh/topology.h"
#include "simplex/simplex_geometry.h"

namespace pam::coarsen {

DensityCheck check_density(const Mesh& mesh, const CoarsenOptions& o, double fraction) {
  const EdgeTargets targets = coarsen_targets(mesh, o);
  const Edges edges = unique_edges(top_elements(mesh), static_cast<Index>(mesh.node_count()));
  DensityCheck d;
  d.fraction = fraction;
  d.edges = edges.size();
  d.shortest_ratio = edges.size() > 0 ? INFINITY : 0;
  for (Index e = 0; e < edges.size(); ++e) {
    const Index a = edges.ev2v[2 * static_cast<std::size_t>(e)], b = edges.ev2v[2 * static_cast<std::size_t>(e) + 1];
    const double r = targets.ratio(std::sqrt(simplex::dist2(mesh.point(a), mesh.point(b))), a, b);
    d.shortest_ratio = std::min(d.shortest_ratio, r);
    if (r < o.min_length) ++d.short_edges;
  }
  return d;
}

}  // namespace pam::coarsen
