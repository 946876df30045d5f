#include "remesh/tet_faces.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "simplex/tet_complex.h"

namespace pam::remesh {

std::array<Index, 3> tet_face(const Index* tet, int k) {
  const auto& s = simplex::kTetFaceSlots[static_cast<std::size_t>(k)];
  return {tet[s[0]], tet[s[1]], tet[s[2]]};
}

std::array<Index, 3> sorted_face(std::array<Index, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

TetFaces tet_faces(const Mesh& mesh) {
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  const std::size_t n = tets.size();
  TetFaces f;
  f.neighbor.assign(4 * n, kNoIndex);
  f.wall.assign(4 * n, 0);

  // Every tet face by its sorted nodes; equal keys are the two sides of a face.
  struct Side {
    std::array<Index, 3> key;
    Index slot;  // 4 * tet + k
  };
  std::vector<Side> sides;
  sides.reserve(4 * n);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 4; ++k)
      sides.push_back({sorted_face(tet_face(tets.element(t), k)), static_cast<Index>(4 * t + k)});
  std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
    return a.key != b.key ? a.key < b.key : a.slot < b.slot;
  });

  std::vector<std::array<Index, 3>> triangle_keys;
  const ElementBlock& tris = mesh.block(ElementType::Triangle);
  triangle_keys.reserve(tris.size());
  for (std::size_t e = 0; e < tris.size(); ++e) {
    const Index* v = tris.element(e);
    triangle_keys.push_back(sorted_face({v[0], v[1], v[2]}));
  }
  std::sort(triangle_keys.begin(), triangle_keys.end());
  const auto has_triangle = [&triangle_keys](const std::array<Index, 3>& key) {
    return std::binary_search(triangle_keys.begin(), triangle_keys.end(), key);
  };

  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    if (j - i > 2) {
      const auto& k = sides[i].key;
      throw_bad_input("cannot remesh", "", 0,
                      "the face of nodes " + std::to_string(k[0] + 1) + ", " + std::to_string(k[1] + 1) + ", " +
                          std::to_string(k[2] + 1) + " is shared by " + std::to_string(j - i) +
                          " tetrahedra (a mesh has at most two at a face)");
    }
    const bool triangle = has_triangle(sides[i].key);
    if (j - i == 1) {
      f.wall[static_cast<std::size_t>(sides[i].slot)] = 1;
    } else {
      const Index a = sides[i].slot, b = sides[i + 1].slot;
      f.neighbor[static_cast<std::size_t>(a)] = b / 4;
      f.neighbor[static_cast<std::size_t>(b)] = a / 4;
      const bool wall = triangle || tets.refs[static_cast<std::size_t>(a / 4)] != tets.refs[static_cast<std::size_t>(b / 4)];
      f.wall[static_cast<std::size_t>(a)] = f.wall[static_cast<std::size_t>(b)] = wall ? 1 : 0;
    }
    i = j;
  }

  f.node_tet_offsets.assign(mesh.node_count() + 1, 0);
  for (Index v : tets.nodes) ++f.node_tet_offsets[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < mesh.node_count(); ++v) f.node_tet_offsets[v + 1] += f.node_tet_offsets[v];
  f.node_tets.resize(tets.nodes.size());
  std::vector<Index> at(f.node_tet_offsets.begin(), f.node_tet_offsets.end() - 1);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 4; ++k) f.node_tets[static_cast<std::size_t>(at[static_cast<std::size_t>(tets.element(t)[k])]++)] = static_cast<Index>(t);
  return f;
}

}  // namespace pam::remesh
