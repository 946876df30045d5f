#include "hex/sheet_aspect_ratio.h"

#include "hex/hex_edges.h"

namespace pam::hex {

double hex_aspect_ratio(const HexMesh& h, Index e, int direction) {
  double along = 0, across = 0;
  for (int d = 0; d < 3; ++d)
    for (int k = 0; k < 4; ++k) {
      const double l = distance(h.points[h.hexes[e][kHexEdges[d][k][0]]], h.points[h.hexes[e][kHexEdges[d][k][1]]]);
      (d == direction ? along : across) += l;
    }
  return across / (2 * along);
}

}  // namespace pam::hex
