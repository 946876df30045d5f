#pragma once
// Geometry meshes of boxes built in code for the model tests: a structured
// triangulation of the box surface, n cells per side, whose face refs come
// from a callback; edges and corners are derived the way a CAD export would
// carry them (an edge per pair of faces that meet, a corner where three or
// more faces meet).

#include <array>
#include <functional>
#include <map>
#include <set>

#include "mesh/mesh.h"

namespace pam::test {

// face_ref(axis, side, u, v): ref of the surface cell whose centre has
// normalised coordinates (u, v) in [0,1]^2 on face (axis 0..2, side 0/1).
using FaceRefFn = std::function<int(int axis, int side, double u, double v)>;

// The standard six faces: -x 1, +x 2, -y 3, +y 4, -z 5, +z 6.
inline int six_faces(int axis, int side, double, double) { return 1 + 2 * axis + side; }

inline Mesh box_geometry(std::array<double, 3> size, int n, const FaceRefFn& face_ref = six_faces) {
  Mesh mesh;
  std::map<std::array<int, 3>, Index> node_at;
  auto node = [&](std::array<int, 3> g) {
    auto it = node_at.find(g);
    if (it != node_at.end()) return it->second;
    Index id = mesh.add_node(size[0] * g[0] / n, size[1] * g[1] / n, size[2] * g[2] / n);
    node_at[g] = id;
    return id;
  };
  ElementBlock& tris = mesh.block(ElementType::Triangle);
  std::map<std::pair<Index, Index>, std::set<int>> side_faces;
  std::map<Index, std::set<int>> node_faces;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto g = [&](int di, int dj) {
            std::array<int, 3> c{};
            c[axis] = side * n;
            c[a1] = i + di;
            c[a2] = j + dj;
            return node(c);
          };
          int ref = face_ref(axis, side, (i + 0.5) / n, (j + 0.5) / n);
          Index q[4] = {g(0, 0), g(1, 0), g(1, 1), g(0, 1)};
          // Outward orientation: (a1, a2) is right-handed with +axis.
          Index t1[3] = {q[0], q[1], q[2]}, t2[3] = {q[0], q[2], q[3]};
          if (side == 0) {
            std::swap(t1[1], t1[2]);
            std::swap(t2[1], t2[2]);
          }
          tris.add(t1, ref);
          tris.add(t2, ref);
          for (const Index* t : {t1, t2})
            for (int k = 0; k < 3; ++k) {
              Index a = t[k], b = t[(k + 1) % 3];
              side_faces[{std::min(a, b), std::max(a, b)}].insert(ref);
              node_faces[a].insert(ref);
            }
        }
    }
  std::map<std::pair<int, int>, int> pair_edge;
  ElementBlock& edges = mesh.block(ElementType::Edge);
  for (auto& [s, faces] : side_faces) {
    if (faces.size() != 2) continue;
    std::pair<int, int> key{*faces.begin(), *faces.rbegin()};
    pair_edge.emplace(key, 0);
  }
  int next = 1;
  for (auto& [key, id] : pair_edge) id = next++;
  for (auto& [s, faces] : side_faces) {
    if (faces.size() != 2) continue;
    Index seg[2] = {s.first, s.second};
    edges.add(seg, pair_edge[{*faces.begin(), *faces.rbegin()}]);
  }
  int corner = 1;
  for (auto& [nd, faces] : node_faces)
    if (faces.size() >= 3) {
      mesh.corners.push_back(nd);
      mesh.node_refs[nd] = corner++;
    }
  return mesh;
}

}  // namespace pam::test
