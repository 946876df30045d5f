#pragma once
// What each node of the new mesh takes its point values from: input nodes
// of the old mesh and their weights (one node with weight 1 for a node the
// new mesh kept or moved; the barycentric mix of an inserted node; the
// containing old element's barycentric coordinates for a probed node).
// A point field is carried over by mixing its old values with them.

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace pam::transfer {

struct NodeMixes {
  // CSR: node n's mix is nodes/weights[offsets[n], offsets[n + 1]).
  std::vector<std::int64_t> offsets{0};
  std::vector<Index> nodes;
  std::vector<double> weights;

  Index size() const { return static_cast<Index>(offsets.size() - 1); }
  void add(Index node, double weight) {
    nodes.push_back(node);
    weights.push_back(weight);
  }
  void end_node() { offsets.push_back(static_cast<std::int64_t>(nodes.size())); }
  std::span<const Index> nodes_of(Index n) const {
    return {nodes.data() + offsets[static_cast<std::size_t>(n)],
            static_cast<std::size_t>(offsets[static_cast<std::size_t>(n) + 1] - offsets[static_cast<std::size_t>(n)])};
  }
  std::span<const double> weights_of(Index n) const {
    return {weights.data() + offsets[static_cast<std::size_t>(n)],
            static_cast<std::size_t>(offsets[static_cast<std::size_t>(n) + 1] - offsets[static_cast<std::size_t>(n)])};
  }
};

// The old array `in` (one tuple per old node) on the new nodes: each
// component the weighted sum over the node's mix, summed in mix order. An
// integer array (a label, an id) does not blend: the mix's node with the
// largest weight (the first of equal ones) gives its tuple.
DataArray mix_point_array(const DataArray& in, const NodeMixes& mixes);

// The old mesh's coordinates mixed the same way: where in the old mesh each
// new node's values come from (its material point, for a lineage).
std::vector<double> mixed_coordinates(const Mesh& old_mesh, const NodeMixes& mixes);

}  // namespace pam::transfer
