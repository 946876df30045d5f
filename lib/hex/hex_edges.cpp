#include "hex/hex_edges.h"

namespace pam::hex {

const int kHexEdges[3][4][2] = {
    {{0, 1}, {3, 2}, {4, 5}, {7, 6}},
    {{0, 3}, {1, 2}, {4, 7}, {5, 6}},
    {{0, 4}, {1, 5}, {2, 6}, {3, 7}},
};

const CornerOnEdge kCornerOnEdge[3][8] = {
    {{0, 0}, {0, 1}, {1, 1}, {1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 0}},
    {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}, {3, 0}, {3, 1}, {2, 1}},
    {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {0, 1}, {1, 1}, {2, 1}, {3, 1}},
};

const int kHexFacesAcross[3][2][4] = {
    {{0, 4, 7, 3}, {1, 2, 6, 5}},
    {{0, 1, 5, 4}, {3, 7, 6, 2}},
    {{0, 3, 2, 1}, {4, 5, 6, 7}},
};

MeshEdges mesh_edges(const HexMesh& h) {
  MeshEdges m;
  m.of_hex.resize(h.hexes.size());
  m.index.reserve(h.hexes.size() * 4);
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    for (int d = 0; d < 3; ++d)
      for (int k = 0; k < 4; ++k) {
        Index a = h.hexes[e][kHexEdges[d][k][0]], b = h.hexes[e][kHexEdges[d][k][1]];
        const auto [it, added] = m.index.emplace(edge_key(a, b), static_cast<Index>(m.ends.size()));
        if (added) m.ends.push_back({std::min(a, b), std::max(a, b)});
        m.of_hex[e][d][k] = it->second;
      }
  return m;
}

}  // namespace pam::hex
