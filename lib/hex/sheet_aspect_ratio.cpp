#include "hex/sheet_aspect_ratio.h"

#include "hex/figure_tolerance.h"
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

bool hex_out_of_bounds(const HexMesh& h, Index e, double min_ar, double max_ar) {
  for (int d = 0; d < 3; ++d) {
    const double ar = hex_aspect_ratio(h, e, d);
    if (!(at_least(ar, min_ar) && at_least(max_ar, ar))) return true;  // within figure_tolerance.h's tolerance
  }
  return false;
}

std::size_t hexes_out_of_bounds(const HexMesh& h, double min_ar, double max_ar) {
  std::size_t n = 0;
  for (std::size_t e = 0; e < h.hexes.size(); ++e) n += hex_out_of_bounds(h, static_cast<Index>(e), min_ar, max_ar);
  return n;
}

}  // namespace pam::hex
