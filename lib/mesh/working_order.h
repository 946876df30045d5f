#pragma once
// A tool's own numbering of a mesh, for speed. Nodes go in order along the
// Z-order curve of their positions (geom/curve_order.h), and each block's
// elements in order of their lowest node in that numbering, so a node's
// elements and their other nodes lie near it in memory.
//
// The numbering a file has is never changed (ARCHITECTURE §2.6: a kept node
// keeps its index): a tool renumbers a working copy, works on it, and maps
// what it found back onto the mesh it read. Files with no spatial order
// are common: TetGen numbers its points in insertion order and its tets in
// the order of its memory pool. Smoothing such a mesh in file order spent
// most of its time waiting on memory (docs/smooth.md gives the figures).
//
// Deterministic: ties go by index, so the same mesh gets the same numbering.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

class WorkingOrder {
 public:
  explicit WorkingOrder(const Mesh& mesh);

  // `mesh` (the one this order was made for) renumbered: its nodes with
  // their refs, MSH classification and point data, its corners and required
  // vertices, and each block's elements with their refs, ridges and cell data.
  Mesh renumbered(const Mesh& mesh) const;

  // Per-cell values in the mesh's cell-data order, in the working order.
  template <class T>
  std::vector<T> cells_to_working(const std::vector<T>& per_cell) const {
    std::vector<T> out(per_cell.size());
    for (std::size_t w = 0; w < cell_original_.size() && w < out.size(); ++w) out[w] = per_cell[cell_original_[w]];
    return out;
  }

  // The working copy's node positions onto the mesh it was made from (same
  // nodes and elements; only positions may differ).
  void copy_positions_back(const Mesh& working, Mesh* original) const;

  Index working_node(Index original) const { return node_working_[static_cast<std::size_t>(original)]; }
  Index original_node(Index working) const { return node_original_[static_cast<std::size_t>(working)]; }
  std::size_t original_cell(std::size_t working) const { return cell_original_[working]; }

 private:
  std::vector<Index> node_original_;         // working node -> original node
  std::vector<Index> node_working_;          // original node -> working node
  std::vector<std::size_t> cell_original_;   // working cell -> original cell, over all blocks
};

}  // namespace pam
