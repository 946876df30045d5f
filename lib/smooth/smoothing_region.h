#pragma once
// Which part of the mesh to smooth (§4.2: local methods where quality is
// low): the poor elements, grown by K layers of elements that share a node
// with the previous layer. The nodes of the grown set may move; the
// elements just outside it can change shape (they share those nodes) but
// are held to the same exact validity test as every other element.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth {

// Domain elements (SmoothingDomain order) whose signed mean ratio is below
// threshold; inverted elements always are.
std::vector<std::uint8_t> elements_below_mean_ratio(const Mesh& mesh, const SmoothingDomain& domain,
                                                    double threshold);

// Domain-element flags from per-cell flags over all of the mesh's elements
// (cell-data order: edges, triangles, quads, tets, hexes); flags of lower-
// dimensional cells are ignored. Throws BadInput on a wrong length.
std::vector<std::uint8_t> domain_elements_from_cells(const Mesh& mesh, const SmoothingDomain& domain,
                                                     const std::vector<std::uint8_t>& cells);

// seed grown by `layers` rings of node-adjacent elements. Needs no
// adjacency of the domain (a pass over its elements per ring).
std::vector<std::uint8_t> grow_by_layers(const Mesh& mesh, const SmoothingDomain& domain,
                                         std::vector<std::uint8_t> seed, int layers);

// #nodes flags: the nodes of the flagged elements.
std::vector<std::uint8_t> nodes_of_elements(const Mesh& mesh, const SmoothingDomain& domain,
                                            const std::vector<std::uint8_t>& elements);

}  // namespace pam::smooth
