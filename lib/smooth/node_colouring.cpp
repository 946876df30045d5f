#include "smooth/node_colouring.h"

namespace pam::smooth {

NodeColouring colour_nodes(const Mesh& mesh, const SmoothingDomain& domain, const std::vector<std::uint8_t>& nodes) {
  NodeColouring out;
  std::vector<int> colour(nodes.size(), -1);
  // forbidden[c] == n: colour c is taken by a neighbour of node n.
  std::vector<Index> forbidden;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!nodes[i]) continue;
    const Index n = static_cast<Index>(i);
    std::size_t count = 0;
    const Index* elems = domain.elements_of(n, &count);
    for (std::size_t j = 0; j < count; ++j) {
      const ElementView v = domain.view(mesh, elems[j]);
      for (int k = 0; k < nodes_per_element(v.type); ++k) {
        const int c = colour[static_cast<std::size_t>(v.nodes[k])];
        if (c >= 0) forbidden[static_cast<std::size_t>(c)] = n;
      }
    }
    std::size_t c = 0;
    while (c < forbidden.size() && forbidden[c] == n) ++c;
    if (c == forbidden.size()) {
      forbidden.push_back(kNoIndex);
      out.classes.emplace_back();
    }
    colour[i] = static_cast<int>(c);
    out.classes[c].push_back(n);
  }
  return out;
}

}  // namespace pam::smooth
