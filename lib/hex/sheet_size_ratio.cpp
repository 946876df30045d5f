#include "hex/sheet_size_ratio.h"

#include <cmath>
#include <limits>

#include "hex/hex_edges.h"

namespace pam::hex {

double hex_size_ratio(const HexMesh& h, Index e, int direction, const SizeRatioMeshes& m) {
  constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  if (!m.old_points || m.old_points->empty()) return kUnknown;
  const auto at = [](const std::vector<double>& c, Index n) {
    const double* p = c.data() + 3 * static_cast<std::size_t>(n);
    return Vec3{p[0], p[1], p[2]};
  };
  double now = 0, before = 0;
  for (int k = 0; k < 4; ++k) {
    const Index a = h.hexes[e][kHexEdges[direction][k][0]], b = h.hexes[e][kHexEdges[direction][k][1]];
    if (a >= h.input_nodes || b >= h.input_nodes) return kUnknown;
    now += m.copied_points ? distance(at(*m.copied_points, a), at(*m.copied_points, b)) : distance(h.points[a], h.points[b]);
    before += distance(at(*m.old_points, a), at(*m.old_points, b));
  }
  return before > 0 ? now / before : kUnknown;
}

double sheet_size_ratio(const HexMesh& h, const Sheet& s, const SizeRatioMeshes& m) {
  double log_sum = 0;
  int n = 0;
  for (const SheetHex& x : s.hexes) {
    const double r = hex_size_ratio(h, x.hex, x.direction, m);
    if (r > 0) {
      log_sum += std::log(r);
      ++n;
    }
  }
  return n > 0 ? std::exp(log_sum / n) : std::numeric_limits<double>::quiet_NaN();
}

int layers_for_size_ratio(double r) {
  constexpr int kMostLayers = 64;
  if (!(r >= std::sqrt(2.0))) return 1;
  int k = 2;
  while (k < kMostLayers && r >= std::sqrt(static_cast<double>(k) * (k + 1))) ++k;
  return k;
}

bool contracted(double r) { return r <= 1 / std::sqrt(2.0); }

}  // namespace pam::hex
