#pragma once
// What a new node's values are made of: the input nodes, and their weights,
// of the input simplex (or edge) its lineage names. Linear interpolation
// with them gives a refined mesh's point data at its new nodes (a solution
// to transfer, a size map) and the sizes refinement aims at while it runs.

#include <array>
#include <span>

#include "lineage/insertion.h"
#include "mesh/mesh.h"

namespace pam::lineage {

struct NodeWeights {
  std::array<Index, 4> nodes{};
  std::array<double, 4> weights{};
  int count = 0;
};

// A boundary edge's end nodes (by its parameter), else the input tet, else
// (the triangle engine) the input triangle, by barycentric coordinates. A
// node just outside its simplex (a boundary node projected outward, a tet
// only nearest to it) has its coordinates clamped to the simplex, so a
// value never leaves the range of the nodes it comes from.
// Throws Internal when the lineage names no input piece.
NodeWeights input_weights(const Insertion& lineage, const Mesh& input);

double interpolate(const NodeWeights& w, std::span<const double> values, int components = 1, int component = 0);

// out = refine's output of `input`, its new nodes appended in lineage
// order: every point data array gets, at each new node, the interpolation
// of its input values (instead of the zeros the output started with);
// an integer array (a label, an id) takes the value of the node with the
// largest weight.
void interpolate_point_data(Mesh& out, const Mesh& input, std::span<const Insertion> lineage);

}  // namespace pam::lineage
