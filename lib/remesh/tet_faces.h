#pragma once
// The face adjacency of a tet block, built from the node ids alone so that
// it holds for a mesh with inverted tets too (TetComplex refuses those, and
// remesh-region is for exactly the meshes that still have them): per tet
// face, the tet across it and whether it is a wall the region may not
// cross (the domain boundary, a face carrying a triangle element, a face
// between tets of different refs). Face k of a tet is the one opposite its
// node k, with its nodes in simplex::kTetFaceSlots order.

#include <array>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace pam::remesh {

struct TetFaces {
  std::vector<Index> neighbor;     // 4 per tet: the tet across face k, kNoIndex on the domain boundary
  std::vector<std::uint8_t> wall;  // 4 per tet: 1 when the face bounds a region part
  // Per node, the tets that have it (CSR).
  std::vector<Index> node_tet_offsets, node_tets;

  Index across(Index t, int k) const { return neighbor[4 * static_cast<std::size_t>(t) + k]; }
  bool is_wall(Index t, int k) const { return wall[4 * static_cast<std::size_t>(t) + k] != 0; }
};

// Throws BadInput for a face shared by three tets or more.
TetFaces tet_faces(const Mesh& mesh);

// The nodes of face k of tet `tet` (4 node ids), in kTetFaceSlots order:
// seen with node k they make a positive tet when the tet is positive.
std::array<Index, 3> tet_face(const Index* tet, int k);

// A face's nodes sorted, as a key.
std::array<Index, 3> sorted_face(std::array<Index, 3> f);

}  // namespace pam::remesh
