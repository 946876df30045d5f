#include "hex/hex_validity.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>

#include "hex/hex_edges.h"
#include "quality/hex_quad_metrics.h"

namespace pam::hex {
namespace {

// The six faces of a hex, outward.
constexpr int kFaces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};

std::array<Index, 4> sorted_face(const std::array<Index, 8>& hex, int f) {
  std::array<Index, 4> k{};
  for (int i = 0; i < 4; ++i) k[i] = hex[kFaces[f][i]];
  std::sort(k.begin(), k.end());
  return k;
}

std::map<std::array<Index, 4>, int> face_uses(const HexMesh& h) {
  std::map<std::array<Index, 4>, int> uses;
  for (const auto& hex : h.hexes)
    for (int f = 0; f < 6; ++f) ++uses[sorted_face(hex, f)];
  return uses;
}

}  // namespace

double hex_scaled_jacobian(const HexMesh& h, Index e) {
  const double* p[8];
  for (int i = 0; i < 8; ++i) p[i] = h.points[h.hexes[e][i]].data();
  const HexMetrics m = hex_metrics(p);
  return m.validity == Validity::Valid ? m.scaled_jacobian : std::min(m.scaled_jacobian, 0.0);
}

double min_scaled_jacobian(const HexMesh& h) {
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < h.hexes.size(); ++e) worst = std::min(worst, hex_scaled_jacobian(h, static_cast<Index>(e)));
  return worst;
}

double min_scaled_jacobian(const HexMesh& h, const std::vector<std::uint8_t>& among) {
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < h.hexes.size() && e < among.size(); ++e)
    if (among[e]) worst = std::min(worst, hex_scaled_jacobian(h, static_cast<Index>(e)));
  return worst;
}

bool quads_cover_boundary(const HexMesh& h) {
  std::map<std::array<Index, 4>, int> quads;
  for (const auto& q : h.quads) {
    std::array<Index, 4> k = q;
    std::sort(k.begin(), k.end());
    ++quads[k];
  }
  for (const auto& [face, n] : face_uses(h))
    if (n == 1 && quads.find(face) == quads.end()) return false;
  return true;
}

std::string hex_mesh_problem(const HexMesh& h, const std::vector<std::uint8_t>& check_shape, bool require_cover) {
  std::map<std::array<Index, 8>, Index> seen;
  for (std::size_t e = 0; e < h.hexes.size(); ++e) {
    std::array<Index, 8> k = h.hexes[e];
    std::sort(k.begin(), k.end());
    if (std::adjacent_find(k.begin(), k.end()) != k.end())
      return "hex " + std::to_string(e) + " would have a repeated node";
    if (!seen.emplace(k, static_cast<Index>(e)).second)
      return "hexes " + std::to_string(seen[k]) + " and " + std::to_string(e) + " would have the same nodes";
  }
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    if (e < check_shape.size() && check_shape[e] && hex_scaled_jacobian(h, static_cast<Index>(e)) <= 0)
      return "hex " + std::to_string(e) + " would have a corner with a scaled Jacobian <= 0";
  const std::map<std::array<Index, 4>, int> uses = face_uses(h);
  for (const auto& [face, n] : uses)
    if (n > 2) return "a face would be shared by " + std::to_string(n) + " hexes";
  std::map<std::array<Index, 4>, int> quads;
  for (std::size_t q = 0; q < h.quads.size(); ++q) {
    std::array<Index, 4> k = h.quads[q];
    std::sort(k.begin(), k.end());
    if (std::adjacent_find(k.begin(), k.end()) != k.end()) return "quad " + std::to_string(q) + " would have a repeated node";
    if (++quads[k] > 1) return "two boundary quads would have the same nodes";
    const auto it = uses.find(k);
    if (it == uses.end()) return "boundary quad " + std::to_string(q) + " would lie on no face of a hex";
  }
  if (require_cover)
    for (const auto& [face, n] : uses)
      if (n == 1 && quads.find(face) == quads.end()) return "a boundary face would have no boundary quad";
  for (std::size_t e = 0; e < h.edges.size(); ++e)
    if (h.edges[e][0] == h.edges[e][1]) return "model edge element " + std::to_string(e) + " would collapse";
  return "";
}

}  // namespace pam::hex
