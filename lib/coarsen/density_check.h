#pragma once
// Whether a mesh is denser than its target (coarsen --check, the
// pipeline's density gate): its short edges counted exactly as coarsen
// would find them (collapse_candidates.h), from the mesh's own edges,
// without building a complex, so that a copy with nothing to coarsen costs
// one pass over its edges. Any element type: the gate runs before the
// pipeline knows whether the mesh is simplicial.

#include <cstdint>

#include "coarsen/coarsen.h"

namespace pam::coarsen {

struct DensityCheck {
  std::int64_t edges = 0;        // of the top-dimension elements
  std::int64_t short_edges = 0;  // under min_length x their target
  double shortest_ratio = 0;     // the smallest length / target (0 without edges)
  double fraction = 0;           // the share of short edges above which the mesh is over-dense
  bool over_dense() const { return static_cast<double>(short_edges) > fraction * static_cast<double>(edges); }
};

// The mesh is over-dense when more than `fraction` of its edges are short
// (0: any). A copy the model stretched has a few edges its smoothing
// shortened, a shrunk one a large share (docs/coarsen.md). Throws BadInput
// as coarsen does for a missing or bad size.
DensityCheck check_density(const Mesh& mesh, const CoarsenOptions& options, double fraction = 0);

}  // namespace pam::coarsen
