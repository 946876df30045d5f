#pragma once
// Limits how fast a size map may grow from node to node, as MMG's -hgrad
// does before it meshes to a map: across an edge of length L, a node's size
// may exceed its neighbour's by at most (G - 1) L (an edge as long as the
// smaller size may reach G times it). A map that grows faster cannot be met
// by elements of good shape: the transition needs room. Sizes only shrink,
// each to the smallest value the rule allows from any node (a shortest-path
// relaxation, Dijkstra's order: smallest size first, ties by node index),
// so the result does not depend on the order of the mesh.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace pam::sizing {

// Over the edges of `mesh`'s elements of top dimension; `gradation` > 1.
// Returns how many sizes it lowered.
std::int64_t limit_size_gradation(const Mesh& mesh, double gradation, std::vector<double>& sizes);

}  // namespace pam::sizing
