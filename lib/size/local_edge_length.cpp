#include "size/local_edge_length.h"

#include <cmath>

#include "core/error.h"
#include "mesh/topology.h"

namespace pam::sizing {

std::vector<double> local_edge_lengths(const Mesh& mesh) {
  const ElementSet top = top_elements(mesh);
  if (top.empty() || top.dimension() < 2)
    throw_bad_input("cannot measure the mesh's size", "", 0, "it has no triangles, quadrilaterals, tetrahedra or hexahedra");
  const Index n = static_cast<Index>(mesh.node_count());
  const Edges edges = unique_edges(top, n);
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  std::vector<int> count(static_cast<std::size_t>(n), 0);
  double total = 0;
  for (Index e = 0; e < edges.size(); ++e) {
    const Index a = edges.ev2v[2 * static_cast<std::size_t>(e)], b = edges.ev2v[2 * static_cast<std::size_t>(e) + 1];
    const double* p = mesh.point(a);
    const double* q = mesh.point(b);
    const double l = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
    sum[static_cast<std::size_t>(a)] += l;
    sum[static_cast<std::size_t>(b)] += l;
    ++count[static_cast<std::size_t>(a)];
    ++count[static_cast<std::size_t>(b)];
    total += l;
  }
  const double mean = edges.size() > 0 ? total / edges.size() : 0;
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = count[i] ? sum[i] / count[i] : mean;
  for (double s : sum)
    if (!(s > 0) || !std::isfinite(s))
      throw_bad_input("cannot measure the mesh's size", "", 0, "it has an edge of length 0 (two nodes at one place)");
  return sum;
}

}  // namespace pam::sizing
