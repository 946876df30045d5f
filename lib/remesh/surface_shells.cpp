#include "remesh/surface_shells.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "remesh/orientation.h"

namespace pam::remesh {

SurfaceShells surface_shells(const Mesh& mesh, std::span<const std::array<Index, 3>> triangles) {
  SurfaceShells s;
  const std::size_t n = triangles.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t t = 0; t < n; ++t) parent[t] = t;
  const auto root = [&](std::size_t t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  // Triangles that share a side are in one shell.
  std::vector<std::pair<std::pair<Index, Index>, std::size_t>> sides;
  sides.reserve(3 * n);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      sides.push_back({{std::min(a, b), std::max(a, b)}, t});
    }
  std::sort(sides.begin(), sides.end());
  for (std::size_t i = 1; i < sides.size(); ++i)
    if (sides[i].first == sides[i - 1].first) parent[root(sides[i].second)] = root(sides[i - 1].second);

  s.shell.assign(n, -1);
  std::vector<int> id_of_root(n, -1);
  const double* origin = n ? mesh.point(triangles.front()[0]) : nullptr;
  for (std::size_t t = 0; t < n; ++t) {
    int& id = id_of_root[root(t)];
    if (id < 0) {
      id = static_cast<int>(s.volume.size());
      s.volume.push_back(0);
    }
    s.shell[t] = id;
    const auto& f = triangles[t];
    s.volume[static_cast<std::size_t>(id)] += signed_volume(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), origin);
  }
  for (std::size_t k = 1; k < s.volume.size(); ++k)
    if (std::abs(s.volume[k]) > std::abs(s.volume[s.outer])) s.outer = k;
  return s;
}

}  // namespace pam::remesh
