#include "size/local_edge_length.h"

#include <cmath>

#include "mesh/topology.h"

namespace pam::sizing {

std::vector<double> local_edge_length(const Mesh& mesh) {
  std::vector<double> sum(mesh.node_count(), 0.0);
  const ElementSet top = top_elements(mesh);
  if (top.empty() || top.dimension() < 2) return sum;
  std::vector<int> count(mesh.node_count(), 0);
  // An edge counts once per element holding it, so edges shared by more
  // elements weigh more (refine's guard was measured against this weighting).
  for (Index e = 0; e < top.size(); ++e) {
    const ElementType type = top.type(e);
    const Index* v = top.nodes(e);
    for (int k = 0; k < local_edge_count(type); ++k) {
      const Index p = v[local_edge(type, k)[0]], q = v[local_edge(type, k)[1]];
      const double* a = mesh.point(p);
      const double* b = mesh.point(q);
      const double length =
          std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      for (const Index n : {p, q}) {
        sum[static_cast<std::size_t>(n)] += length;
        ++count[static_cast<std::size_t>(n)];
      }
    }
  }
  for (std::size_t n = 0; n < sum.size(); ++n)
    if (count[n] > 0) sum[n] /= count[n];
  return sum;
}

}  // namespace pam::sizing
