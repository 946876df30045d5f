#pragma once
// Independent sets of nodes for a parallel Gauss-Seidel sweep (Freitag,
// Jones & Plassmann's parallel smoothing): no element holds two nodes of the
// same colour, so the nodes of one colour can move at once, each seeing only
// nodes of other colours, which stand still meanwhile. The sweep visits the
// colours in order, so its result is the same for any number of threads.
// Greedy colouring in node index order: deterministic, and a tet mesh needs
// a few dozen colours.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth {

struct NodeColouring {
  // classes[c]: the nodes of colour c, in increasing index order.
  std::vector<std::vector<Index>> classes;
};

// Colours the nodes flagged in `nodes` (#nodes flags); the others get none.
NodeColouring colour_nodes(const Mesh& mesh, const SmoothingDomain& domain, const std::vector<std::uint8_t>& nodes);

}  // namespace pam::smooth
