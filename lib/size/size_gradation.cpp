#include "size/size_gradation.h"

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

#include "core/error.h"
#include "mesh/topology.h"

namespace pam::sizing {

std::int64_t limit_size_gradation(const Mesh& mesh, double gradation, std::vector<double>& sizes) {
  if (!(gradation > 1) || !std::isfinite(gradation))
    throw_bad_input("cannot grade the size map", "", 0, "the gradation must be a number above 1");
  if (sizes.size() != mesh.node_count()) throw_internal("size gradation: one size per node expected");
  const Index n = static_cast<Index>(mesh.node_count());
  const Edges edges = unique_edges(top_elements(mesh), n);
  const Csr neighbours = nodes2nodes(edges, n);
  const double slope = gradation - 1;
  std::vector<std::uint8_t> lowered(sizes.size(), 0), done(sizes.size(), 0);
  using Entry = std::pair<double, Index>;  // (size, node): smallest first, ties by node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (Index v = 0; v < n; ++v) queue.push({sizes[static_cast<std::size_t>(v)], v});
  while (!queue.empty()) {
    const auto [h, a] = queue.top();
    queue.pop();
    if (done[static_cast<std::size_t>(a)] || h != sizes[static_cast<std::size_t>(a)]) continue;
    done[static_cast<std::size_t>(a)] = 1;
    const double* pa = mesh.point(a);
    for (const Index b : neighbours.row(a)) {
      if (done[static_cast<std::size_t>(b)]) continue;
      const double* pb = mesh.point(b);
      const double length = std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                                      (pa[2] - pb[2]) * (pa[2] - pb[2]));
      const double allowed = h + slope * length;
      if (allowed < sizes[static_cast<std::size_t>(b)]) {
        sizes[static_cast<std::size_t>(b)] = allowed;
        lowered[static_cast<std::size_t>(b)] = 1;
        queue.push({allowed, b});
      }
    }
  }
  std::int64_t count = 0;
  for (std::uint8_t l : lowered) count += l;
  return count;
}

}  // namespace pam::sizing
