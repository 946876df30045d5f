#pragma once
// The edges and faces of a hexahedron in VTK order (bottom 0-3, top 4-7
// above them), grouped by the three directions of its parallel edges, and
// the distinct edges of a whole hex mesh, numbered in the order the hexes
// first use them.

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "hex/hex_mesh.h"

namespace pam::hex {

// The twelve edges: kHexEdges[d][k] is the k-th of the four edges of
// direction d (0: along 0-1, 1: along 0-3, 2: along 0-4), from its end at
// the hex's "low" side to its "high" side in that direction.
extern const int kHexEdges[3][4][2];
// Per corner: which of the four edges of direction d it lies on and at
// which end (0 low, 1 high), so that a hex can be cut across direction d.
struct CornerOnEdge {
  int edge = 0;
  int end = 0;
};
extern const CornerOnEdge kCornerOnEdge[3][8];
// The two faces across direction d (low, high), as corner lists oriented
// outward.
extern const int kHexFacesAcross[3][2][4];

inline std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// The distinct edges of the hexes, numbered in the order of first use.
struct MeshEdges {
  std::vector<std::array<Index, 2>> ends;  // lower node id first
  std::unordered_map<std::uint64_t, Index> index;
  // Per hex, per direction, per k: the edge id of kHexEdges[d][k].
  std::vector<std::array<std::array<Index, 4>, 3>> of_hex;

  Index find(Index a, Index b) const {
    const auto it = index.find(edge_key(a, b));
    return it == index.end() ? kNoIndex : it->second;
  }
};

MeshEdges mesh_edges(const HexMesh& h);

}  // namespace pam::hex
