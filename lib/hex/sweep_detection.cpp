#include "hex/sweep_detection.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>

#include "hex/hex_edges.h"

namespace pam::hex {
namespace {

using FaceKey = std::array<Index, 4>;

FaceKey face_key(const std::array<Index, 8>& hex, const int (&corners)[4]) {
  FaceKey k{hex[corners[0]], hex[corners[1]], hex[corners[2]], hex[corners[3]]};
  std::sort(k.begin(), k.end());
  return k;
}

// One hex's side of a face: the hex and the face's direction and side.
struct FaceUse {
  Index hex = kNoIndex;
  int direction = 0, side = 0;
};

struct FaceMaps {
  std::map<FaceKey, std::vector<FaceUse>> hexes;  // every hex face of the mesh
  std::map<FaceKey, std::vector<Index>> quads;
};

FaceMaps face_maps(const HexMesh& h) {
  FaceMaps f;
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s)
        f.hexes[face_key(h.hexes[e], kHexFacesAcross[d][s])].push_back({static_cast<Index>(e), d, s});
  for (std::size_t q = 0; q < h.quads.size(); ++q) {
    FaceKey k = h.quads[q];
    std::sort(k.begin(), k.end());
    f.quads[k].push_back(static_cast<Index>(q));
  }
  return f;
}

// The direction of hex `e` whose edges include the edge a-b, -1 when none.
int direction_of_edge(const HexMesh& h, Index e, Index a, Index b) {
  for (int d = 0; d < 3; ++d)
    for (int k = 0; k < 4; ++k) {
      const Index x = h.hexes[e][kHexEdges[d][k][0]], y = h.hexes[e][kHexEdges[d][k][1]];
      if ((x == a && y == b) || (x == b && y == a)) return d;
    }
  return -1;
}

// An edge of direction d of hex e lying in face (fd, fs) of it (fd != d).
std::array<Index, 2> edge_in_face(const HexMesh& h, Index e, int d, int fd, int fs) {
  const int (&f)[4] = kHexFacesAcross[fd][fs];
  for (int k = 0; k < 4; ++k) {
    const int a = kHexEdges[d][k][0], b = kHexEdges[d][k][1];
    if (std::find(f, f + 4, a) != f + 4 && std::find(f, f + 4, b) != f + 4) return {h.hexes[e][a], h.hexes[e][b]};
  }
  return {kNoIndex, kNoIndex};
}

// The neighbour across face (d, s) of hex e among the part's hexes, with
// its side of the face; hex kNoIndex when none.
FaceUse part_neighbour(const HexMesh& h, const FaceMaps& f, const std::vector<std::uint8_t>& in_part, Index e, int d,
                       int s) {
  const auto it = f.hexes.find(face_key(h.hexes[e], kHexFacesAcross[d][s]));
  for (const FaceUse& u : it->second)
    if (u.hex != e && in_part[u.hex]) return u;
  return {};
}

std::string hex_name(const HexMesh& h, Index e) {
  return "hex " + std::to_string(e) +
         (h.hex_source[e] != kNoIndex ? " (input element " + std::to_string(h.hex_source[e]) + ")" : "");
}

// The sweep with the seed hex's sweep along direction `seed_direction`.
SweepPart sweep_along(const HexMesh& h, const FaceMaps& f, const std::vector<std::uint8_t>& in_part, SweepPart part,
                      int seed_direction) {
  const std::size_t nh = h.hexes.size();
  std::vector<int>& dir = part.hex_direction;
  dir.assign(nh, -1);
  const Index seed = part.hexes.front();
  dir[seed] = seed_direction;
  std::deque<Index> queue{seed};
  // The direction each neighbour must have for the sweep to agree across
  // the face they share.
  while (!queue.empty()) {
    const Index a = queue.front();
    queue.pop_front();
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s) {
        const FaceUse b = part_neighbour(h, f, in_part, a, d, s);
        if (b.hex == kNoIndex) continue;
        int wanted = b.direction;  // across the sweep in a: across it in b
        if (d != dir[a]) {
          const std::array<Index, 2> edge = edge_in_face(h, a, dir[a], d, s);
          wanted = direction_of_edge(h, b.hex, edge[0], edge[1]);
        }
        if (dir[b.hex] < 0) {
          dir[b.hex] = wanted;
          queue.push_back(b.hex);
        } else if (dir[b.hex] != wanted) {
          part.reason = "the layers turn at " + hex_name(h, b.hex) + ": its sweep direction would be " +
                        std::to_string(dir[b.hex]) + " from one neighbour and " + std::to_string(wanted) +
                        " from " + hex_name(h, a) + " (an inner sheet turns)";
          return part;
        }
      }
  }
  for (Index e : part.hexes)
    if (dir[e] < 0) {
      part.reason = "its hexes are not connected through faces (" + hex_name(h, e) + " is apart)";
      return part;
    }
  // Orientation: flip[e] reverses hex e's sweep edges (kHexEdges runs them
  // from the low side to the high side).
  std::vector<int> flip(nh, -1);
  flip[seed] = 0;
  queue = {seed};
  while (!queue.empty()) {
    const Index a = queue.front();
    queue.pop_front();
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s) {
        const FaceUse b = part_neighbour(h, f, in_part, a, d, s);
        if (b.hex == kNoIndex) continue;
        int wanted;
        if (d == dir[a]) {
          // a's upper face is b's lower one.
          const bool up_a = (s == 1) != (flip[a] == 1);
          wanted = ((b.side == 1) != !up_a) ? 1 : 0;
        } else {
          std::array<Index, 2> edge = edge_in_face(h, a, dir[a], d, s);  // low to high in a's VTK order
          if (flip[a] == 1) std::swap(edge[0], edge[1]);
          int k = 0;
          while (k < 4 && !((h.hexes[b.hex][kHexEdges[dir[b.hex]][k][0]] == edge[0] &&
                             h.hexes[b.hex][kHexEdges[dir[b.hex]][k][1]] == edge[1]) ||
                            (h.hexes[b.hex][kHexEdges[dir[b.hex]][k][0]] == edge[1] &&
                             h.hexes[b.hex][kHexEdges[dir[b.hex]][k][1]] == edge[0])))
            ++k;
          wanted = h.hexes[b.hex][kHexEdges[dir[b.hex]][k][0]] == edge[0] ? 0 : 1;
        }
        if (flip[b.hex] < 0) {
          flip[b.hex] = wanted;
          queue.push_back(b.hex);
        } else if (flip[b.hex] != wanted) {
          part.reason = "its sweep edges cannot be oriented alike (at " + hex_name(h, b.hex) + ")";
          return part;
        }
      }
  }
  // Columns: the sweep edges, oriented, chained.
  const std::size_t nn = h.node_count();
  std::vector<Index> up(nn, kNoIndex), down(nn, kNoIndex);
  for (Index e : part.hexes)
    for (int k = 0; k < 4; ++k) {
      Index a = h.hexes[e][kHexEdges[dir[e]][k][0]], b = h.hexes[e][kHexEdges[dir[e]][k][1]];
      if (flip[e] == 1) std::swap(a, b);
      if ((up[a] != kNoIndex && up[a] != b) || (down[b] != kNoIndex && down[b] != a)) {
        part.reason = "node " + std::to_string(up[a] != kNoIndex && up[a] != b ? a : b) +
                      " has two sweep edges on one side (columns merge: not a one-to-one sweep)";
        return part;
      }
      up[a] = b;
      down[b] = a;
    }
  part.node_column.assign(nn, -1);
  part.node_level.assign(nn, -1);
  int length = -1;
  for (std::size_t n = 0; n < nn; ++n) {
    if (up[n] == kNoIndex || down[n] != kNoIndex) continue;
    std::vector<Index> column{static_cast<Index>(n)};
    while (up[column.back()] != kNoIndex && column.size() <= nn) column.push_back(up[column.back()]);
    const int edges = static_cast<int>(column.size()) - 1;
    if (length >= 0 && edges != length) {
      part.reason = "its columns have different lengths (" + std::to_string(length) + " and " +
                    std::to_string(edges) + " hexes, from nodes " + std::to_string(part.columns.front().front()) +
                    " and " + std::to_string(n) + "): not a one-to-one sweep";
      return part;
    }
    length = edges;
    for (int l = 0; l <= edges; ++l) {
      part.node_column[column[l]] = static_cast<int>(part.columns.size());
      part.node_level[column[l]] = l;
    }
    part.columns.push_back(std::move(column));
  }
  for (Index e : part.hexes)
    for (int k = 0; k < 4; ++k)
      if (part.node_column[h.hexes[e][kHexEdges[dir[e]][k][0]]] < 0) {
        part.reason = "its sweep edges close on themselves (a column with no source, at " + hex_name(h, e) + ")";
        return part;
      }
  part.layers = length;
  // Each hex between two levels, the same for its four sweep edges.
  part.hex_layer.assign(nh, -1);
  part.column_hexes.assign(part.columns.size(), std::vector<Index>(length, kNoIndex));
  for (Index e : part.hexes) {
    int layer = -1;
    for (int k = 0; k < 4; ++k) {
      const Index a = h.hexes[e][kHexEdges[dir[e]][k][flip[e]]];
      const int l = part.node_level[a];
      if (layer >= 0 && l != layer) {
        part.reason = "its layers are not flat: " + hex_name(h, e) + " spans levels " + std::to_string(layer) +
                      " and " + std::to_string(l) + " of its columns";
        return part;
      }
      layer = l;
      std::vector<Index>& ch = part.column_hexes[part.node_column[a]];
      if (ch[l] == kNoIndex) ch[l] = e;
    }
    part.hex_layer[e] = layer;
  }
  // The faces around the part: source (below layer 0), target (above the
  // last), linking (along the sweep).
  std::set<Ref> faces[3], neighbours[3];
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for (Index e : part.hexes)
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s) {
        if (part_neighbour(h, f, in_part, e, d, s).hex != kNoIndex) continue;
        const bool up_side = (s == 1) != (flip[e] == 1);
        const int kind = d != dir[e] ? 2 : up_side ? 1 : 0;
        const FaceKey key = face_key(h.hexes[e], kHexFacesAcross[d][s]);
        if (const auto q = f.quads.find(key); q != f.quads.end())
          for (Index qi : q->second) faces[kind].insert(h.quad_refs[qi]);
        for (const FaceUse& u : f.hexes.at(key))
          if (u.hex != e) neighbours[kind].insert(h.hex_refs[u.hex]);
        if (kind == 0) {
          const int (&corners)[4] = kHexFacesAcross[d][s];
          part.source_quads.push_back(
              {h.hexes[e][corners[0]], h.hexes[e][corners[1]], h.hexes[e][corners[2]], h.hexes[e][corners[3]]});
          for (int c = 0; c < 4; ++c) {
            edge_sum += distance(h.points[h.hexes[e][corners[c]]], h.points[h.hexes[e][corners[(c + 1) % 4]]]);
            ++edge_count;
          }
        }
      }
  part.source_faces.assign(faces[0].begin(), faces[0].end());
  part.target_faces.assign(faces[1].begin(), faces[1].end());
  part.linking_faces.assign(faces[2].begin(), faces[2].end());
  part.source_neighbours.assign(neighbours[0].begin(), neighbours[0].end());
  part.target_neighbours.assign(neighbours[1].begin(), neighbours[1].end());
  part.linking_neighbours.assign(neighbours[2].begin(), neighbours[2].end());
  part.source_edge_length = edge_count ? edge_sum / static_cast<double>(edge_count) : 0;
  // The distribution along the columns.
  part.distribution.assign(length + 1, 0.0);
  double total = 0;
  for (const std::vector<Index>& column : part.columns) {
    std::vector<double> arc(length + 1, 0.0);
    for (int l = 1; l <= length; ++l) arc[l] = arc[l - 1] + distance(h.points[column[l - 1]], h.points[column[l]]);
    total += arc[length];
    for (int l = 0; l <= length; ++l) part.distribution[l] += arc[length] > 0 ? arc[l] / arc[length] : 0;
  }
  for (double& x : part.distribution) x /= static_cast<double>(part.columns.size());
  part.distribution.front() = 0;
  part.distribution.back() = 1;
  part.length = total / static_cast<double>(part.columns.size());
  part.sweep = true;
  return part;
}

}  // namespace

namespace {

double distance_at(const std::vector<double>& points, Index a, Index b) {
  const double* p = points.data() + 3 * static_cast<std::size_t>(a);
  const double* q = points.data() + 3 * static_cast<std::size_t>(b);
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

}  // namespace

double columns_length(const SweepPart& part, const std::vector<double>& points) {
  if (part.columns.empty()) return 0;
  double total = 0;
  for (const std::vector<Index>& column : part.columns)
    for (std::size_t l = 1; l < column.size(); ++l) total += distance_at(points, column[l - 1], column[l]);
  return total / static_cast<double>(part.columns.size());
}

double source_edge_length(const SweepPart& part, const std::vector<double>& points) {
  if (part.source_quads.empty()) return 0;
  double total = 0;
  for (const std::array<Index, 4>& q : part.source_quads)
    for (int c = 0; c < 4; ++c) total += distance_at(points, q[c], q[(c + 1) % 4]);
  return total / static_cast<double>(4 * part.source_quads.size());
}

std::vector<Ref> hex_volumes(const HexMesh& h) {
  std::set<Ref> s(h.hex_refs.begin(), h.hex_refs.end());
  return {s.begin(), s.end()};
}

SweepPart find_sweep(const HexMesh& h, Ref volume) {
  SweepPart base;
  base.volume = volume;
  std::vector<std::uint8_t> in_part(h.hexes.size(), 0);
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    if (h.hex_refs[e] == volume) {
      in_part[e] = 1;
      base.hexes.push_back(static_cast<Index>(e));
    }
  if (base.hexes.empty()) {
    base.reason = "no hexahedron has ref " + std::to_string(volume);
    return base;
  }
  const FaceMaps f = face_maps(h);
  std::string reasons;
  SweepPart best;
  double best_score = -1;
  for (int d = 0; d < 3; ++d) {
    SweepPart p = sweep_along(h, f, in_part, base, d);
    if (!p.sweep) {
      reasons += std::string(reasons.empty() ? "" : "; ") + "along the first hex's direction " + std::to_string(d) +
                 ": " + p.reason;
      continue;
    }
    // The direction furthest from cube-shaped layers; the first on a tie.
    const double score = std::fabs(std::log(p.layer_thickness() / p.source_edge_length));
    if (score > best_score) {
      best_score = score;
      best = std::move(p);
    }
  }
  if (best.sweep) return best;
  base.reason = "not a sweep: " + reasons;
  return base;
}

}  // namespace pam::hex
