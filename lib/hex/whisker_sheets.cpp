#include "hex/whisker_sheets.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "hex/sheet_aspect_ratio.h"

namespace pam::hex {
namespace {

struct UnionFind {
  std::vector<Index> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), Index{0}); }
  Index find(Index a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the lower id is the root: order-independent
  }
};

}  // namespace

SheetSet whisker_sheets(const HexMesh& h) {
  SheetSet s;
  s.edges = mesh_edges(h);
  UnionFind uf(s.edges.ends.size());
  for (const auto& of_hex : s.edges.of_hex)
    for (int d = 0; d < 3; ++d)
      for (int k = 1; k < 4; ++k) uf.unite(of_hex[d][0], of_hex[d][k]);
  // Roots are the lowest edge id of each class, so numbering the roots in
  // increasing order numbers the sheets by their first edge.
  std::vector<int> sheet_of_root(s.edges.ends.size(), -1);
  for (std::size_t e = 0; e < s.edges.ends.size(); ++e) {
    const Index r = uf.find(static_cast<Index>(e));
    if (sheet_of_root[r] < 0) {
      sheet_of_root[r] = static_cast<int>(s.sheets.size());
      s.sheets.push_back({});
      s.sheets.back().id = sheet_of_root[r];
    }
    s.sheets[sheet_of_root[r]].axis_edges.push_back(static_cast<Index>(e));
  }
  s.sheet_of_hex.resize(h.hexes.size());
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    for (int d = 0; d < 3; ++d) {
      const int id = sheet_of_root[uf.find(s.edges.of_hex[e][d][0])];
      s.sheet_of_hex[e][d] = id;
      Sheet& sh = s.sheets[id];
      if (!sh.hexes.empty() && sh.hexes.back().hex == static_cast<Index>(e)) sh.self_intersecting = true;
      sh.hexes.push_back({static_cast<Index>(e), d});
    }
  for (Sheet& sh : s.sheets) {
    double sum = 0;
    std::vector<NodeEntity> entities;
    for (const SheetHex& x : sh.hexes) {
      sum += hex_aspect_ratio(h, x.hex, x.direction);
      for (Index n : h.hexes[x.hex]) entities.push_back(h.entities[n]);
    }
    sh.aspect_ratio = sum / static_cast<double>(sh.hexes.size());
    std::sort(entities.begin(), entities.end());
    entities.erase(std::unique(entities.begin(), entities.end()), entities.end());
    sh.entities = std::move(entities);
  }
  return s;
}

ChordSet whisker_chords(const HexMesh& h) {
  // Faces keyed by their sorted corners; a hex joins its two faces across
  // each direction, and a chord is a class of faces so joined.
  std::map<std::array<Index, 4>, Index> face_ids;
  std::vector<std::array<std::array<Index, 2>, 3>> faces(h.hexes.size());
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        std::array<Index, 4> key{};
        for (int i = 0; i < 4; ++i) key[i] = h.hexes[e][kHexFacesAcross[d][side][i]];
        std::sort(key.begin(), key.end());
        const auto it = face_ids.emplace(key, static_cast<Index>(face_ids.size())).first;
        faces[e][d][side] = it->second;
      }
  UnionFind uf(face_ids.size());
  for (const auto& f : faces)
    for (int d = 0; d < 3; ++d) uf.unite(f[d][0], f[d][1]);
  ChordSet c;
  c.chord_of_hex.resize(h.hexes.size());
  std::vector<int> chord_of_root(face_ids.size(), -1);
  // Chords numbered in the order of their first hex and direction.
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    for (int d = 0; d < 3; ++d) {
      const Index r = uf.find(faces[e][d][0]);
      if (chord_of_root[r] < 0) {
        chord_of_root[r] = static_cast<int>(c.chords.size());
        c.chords.push_back({});
      }
      const int id = chord_of_root[r];
      c.chord_of_hex[e][d] = id;
      std::vector<Index>& hexes = c.chords[id].hexes;
      if (hexes.empty() || hexes.back() != static_cast<Index>(e)) hexes.push_back(static_cast<Index>(e));
    }
  return c;
}

}  // namespace pam::hex
