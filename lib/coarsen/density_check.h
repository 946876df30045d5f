#pragma once
// Whether a mesh is denser than its target (coarsen --check, the
// pipeline's density gate): its short edges counted exactly as coarsen
// would find them (collapse_candidates.h), and its long ones (over
// max_length x their target: the hex branch's splits are for them, the
// quality gate holds no size), from the mesh's own edges,
// without building a complex, so that a copy with nothing to coarsen costs
// one pass over its edges. Any element type: the gate runs before the
// pipeline knows whether the mesh is simplicial.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "coarsen/coarsen.h"
#include "simplex/simplex_geometry.h"

namespace pam::coarsen {

struct DensityCheck {
  std::int64_t edges = 0;        // of the top-dimension elements
  std::int64_t short_edges = 0;  // under min_length x their target
  std::int64_t long_edges = 0;   // over max_length x their length in the original (a copy), else x their target
  double shortest_ratio = 0;     // the smallest length / target (0 without edges)
  double longest_ratio = 0;      // the largest such ratio
  double fraction = 0;           // the share of short (long) edges above which the mesh is over- (under-)dense
  double max_length = 0;
  bool over_dense() const { return static_cast<double>(short_edges) > fraction * static_cast<double>(edges); }
  bool under_dense() const { return static_cast<double>(long_edges) > fraction * static_cast<double>(edges); }
};

// The mesh is over-dense when more than `fraction` of its edges are short
// (0: any), under-dense when more than `fraction` are long. A copy the
// model stretched has a few edges its smoothing shortened, a shrunk one a
// large share (docs/coarsen.md). Throws BadInput as coarsen does for a
// missing or bad size.
inline constexpr double kDefaultMaxLength = 1.4142135623730951;  // Omega_h's, the inverse of min_length's
DensityCheck check_density(const Mesh& mesh, const CoarsenOptions& options, double fraction = 0,
                           double max_length = kDefaultMaxLength);

// The counting both ways of checking share (check_density, and a targets
// file's check, density_targets.h), so that they give the same numbers:
// over `edges` edges, edge e joining edge_nodes[2e] and edge_nodes[2e + 1]
// of `mesh`, ratio(e, length) its length over its target and
// stretch(e, length) its length over its length in the original (or its
// ratio, for an edge the original lacks).
template <class Ratio, class Stretch>
DensityCheck count_density(const Mesh& mesh, const Index* edge_nodes, std::size_t edges, double min_length,
                           double fraction, double max_length, Ratio ratio, Stretch stretch) {
  DensityCheck d;
  d.fraction = fraction;
  d.max_length = max_length;
  d.edges = static_cast<std::int64_t>(edges);
  d.shortest_ratio = d.edges > 0 ? INFINITY : 0;
  for (std::size_t e = 0; e < edges; ++e) {
    const double length = std::sqrt(simplex::dist2(mesh.point(edge_nodes[2 * e]), mesh.point(edge_nodes[2 * e + 1])));
    const double r = ratio(e, length);
    d.shortest_ratio = std::min(d.shortest_ratio, r);
    if (r < min_length) ++d.short_edges;
    const double s = stretch(e, length, r);
    d.longest_ratio = std::max(d.longest_ratio, s);
    if (s > max_length) ++d.long_edges;
  }
  return d;
}

}  // namespace pam::coarsen
