#include "size/local_edge_length.h"

#include <cmath>

#include "mesh/topology.h"

namespace pam::sizing {
namespace {

// Adds each edge of `elements` to the sums of its two nodes, once per
// element holding it, so edges shared by more elements weigh more (refine's
// guard was measured against this weighting).
void add_edges(const Mesh& mesh, const ElementSet& elements, std::vector<double>& sum, std::vector<int>& count) {
  // In element order, so the sums add in the same order.
  for_each_element_edge(elements, [&](Index p, Index q) {
    const double* a = mesh.point(p);
    const double* b = mesh.point(q);
    const double length =
        std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    for (const Index n : {p, q}) {
      sum[static_cast<std::size_t>(n)] += length;
      ++count[static_cast<std::size_t>(n)];
    }
  });
}

void divide(std::vector<double>& sum, const std::vector<int>& count) {
  for (std::size_t n = 0; n < sum.size(); ++n)
    if (count[n] > 0) sum[n] /= count[n];
}

}  // namespace

std::vector<double> local_edge_length(const Mesh& mesh) {
  std::vector<double> sum(mesh.node_count(), 0.0);
  const ElementSet top = top_elements(mesh);
  if (top.empty() || top.dimension() < 2) return sum;
  std::vector<int> count(mesh.node_count(), 0);
  add_edges(mesh, top, sum, count);
  divide(sum, count);
  return sum;
}

std::vector<double> local_edge_length_along_boundary(const Mesh& mesh) {
  std::vector<double> h = local_edge_length(mesh);
  const ElementSet top = top_elements(mesh);
  if (top.empty() || top.dimension() < 3) return h;
  const ElementSet facets = surface_elements(mesh);
  if (facets.empty()) return h;
  std::vector<double> sum(mesh.node_count(), 0.0);
  std::vector<int> count(mesh.node_count(), 0);
  add_edges(mesh, facets, sum, count);
  divide(sum, count);
  for (std::size_t n = 0; n < h.size(); ++n)
    if (count[n] > 0 && sum[n] > 0) h[n] = sum[n];
  return h;
}

}  // namespace pam::sizing
