#include "smooth/smoothing_region.h"

#include <string>

#include "core/error.h"

namespace pam::smooth {

std::vector<std::uint8_t> elements_below_mean_ratio(const Mesh& mesh, const SmoothingDomain& domain,
                                                    double threshold) {
  std::vector<std::uint8_t> below(domain.element_count(), 0);
  for (std::size_t e = 0; e < below.size(); ++e) {
    const ElementView v = domain.view(mesh, e);
    below[e] = mean_ratio(mesh, domain.frame(), v) < threshold || !is_valid(mesh, domain.frame(), v);
  }
  return below;
}

std::vector<std::uint8_t> domain_elements_from_cells(const Mesh& mesh, const SmoothingDomain& domain,
                                                     const std::vector<std::uint8_t>& cells) {
  if (cells.size() != mesh.element_count())
    throw_bad_input("cannot select the region to smooth", "", 0,
                    "expected one flag per element (" + std::to_string(mesh.element_count()) + "), got " +
                        std::to_string(cells.size()));
  std::vector<std::uint8_t> flags(domain.element_count(), 0);
  for (std::size_t e = 0; e < flags.size(); ++e) {
    const DomainElement& de = domain.element(e);
    flags[e] = cells[mesh.cell_offset(de.type) + static_cast<std::size_t>(de.index)] != 0;
  }
  return flags;
}

std::vector<std::uint8_t> grow_by_layers(const Mesh& mesh, const SmoothingDomain& domain,
                                         std::vector<std::uint8_t> seed, int layers) {
  // A pass over the elements per ring rather than the node-to-element
  // adjacency, which the region's domain builds only once it knows the
  // region: an element joins when one of its nodes is a node of the ring
  // before, the same elements the adjacency would give.
  for (int layer = 0; layer < layers; ++layer) {
    const std::vector<std::uint8_t> nodes = nodes_of_elements(mesh, domain, seed);
    for (std::size_t e = 0; e < seed.size(); ++e) {
      if (seed[e]) continue;
      const ElementView v = domain.view(mesh, e);
      for (int k = 0; k < nodes_per_element(v.type); ++k)
        if (nodes[static_cast<std::size_t>(v.nodes[k])]) {
          seed[e] = 1;
          break;
        }
    }
  }
  return seed;
}

std::vector<std::uint8_t> nodes_of_elements(const Mesh& mesh, const SmoothingDomain& domain,
                                            const std::vector<std::uint8_t>& elements) {
  std::vector<std::uint8_t> nodes(mesh.node_count(), 0);
  for (std::size_t e = 0; e < elements.size(); ++e) {
    if (!elements[e]) continue;
    const ElementView v = domain.view(mesh, e);
    for (int k = 0; k < nodes_per_element(v.type); ++k) nodes[v.nodes[k]] = 1;
  }
  return nodes;
}

}  // namespace pam::smooth
