#pragma once
// How far a change reaches into a face or a volume (docs/reassign.md,
// "Reach"). The paper's background mesh (§4.1.1) spans a whole entity: its
// cells join every boundary node to every other, so a change at one end of
// a face or a part moves every node inside it by a share of the change,
// however far away. A node moved by d is instead given a reach of
// `reach * |d|`, the distance over which its displacement dies out: the
// strain that spreading it puts on the elements is about 1 / reach. A node
// to place lies in the change's reach when some moved node's reach is
// longer than the path to it along the mesh's edges (at the old positions,
// through nodes to place only; the graph distance is never shorter than the
// straight one, so the reach is within that ball). Nodes beyond every
// reach keep their old position; those within it are placed from the
// moved nodes and from the unmoved ones at the reach's edge (anchors: zero
// displacement), so the displacement falls to zero there.

#include <cmath>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

#include "geom/vec3.h"
#include "mesh/mesh.h"

namespace pam::reassign_detail {

// What a change reaches among `count` nodes (local indices 0..count-1).
struct ChangeReach {
  // Per node, the reach left on arriving there (> 0: within reach; only
  // nodes to place are ever reached).
  std::vector<double> left;
  std::size_t reached = 0;  // nodes to place within reach
  std::size_t to_place = 0;
  bool everything() const { return reached == to_place; }
  bool within(std::size_t k) const { return left[k] > 0; }
};

// count: nodes; to_place(k): node k is to be placed (it can be reached and
// passed through); moved(k) -> |d| (0 for a node to place or one that did
// not move); point(k): old position; for_neighbours(k, visit): visit(j) for
// every node j joined to k by an edge. Deterministic: a Dijkstra walk on the
// reach left, ties in node order.
template <class ToPlace, class Moved, class Point, class ForNeighbours>
ChangeReach change_reach(std::size_t count, double reach, ToPlace to_place, Moved moved, Point point,
                         ForNeighbours for_neighbours) {
  ChangeReach r;
  std::vector<double> best(count, 0.0);  // the reach left, at moved nodes too
  using Entry = std::pair<double, std::size_t>;  // (reach left, node): the longest first, then the highest node
  std::priority_queue<Entry> open;
  for (std::size_t k = 0; k < count; ++k) {
    if (to_place(k)) {
      ++r.to_place;
      continue;
    }
    const double d = moved(k);
    if (d > 0) {
      best[k] = reach * d;
      open.emplace(best[k], k);
    }
  }
  while (!open.empty()) {
    const auto [left, k] = open.top();
    open.pop();
    if (left < best[k]) continue;  // a longer reach arrived here since
    const Vec3 p = point(k);
    for_neighbours(k, [&, left = left](std::size_t j) {
      if (!to_place(j)) return;
      const double there = left - norm(point(j) - p);
      if (there <= best[j]) return;
      if (best[j] <= 0) ++r.reached;
      best[j] = there;
      open.emplace(there, j);
    });
  }
  r.left.assign(count, 0.0);
  for (std::size_t k = 0; k < count; ++k)
    if (to_place(k)) r.left[k] = best[k];
  return r;
}

// The nodes a placement within the reach interpolates from: every moved
// node, and each node joined to a reached one that is neither reached nor
// moved (an anchor, at zero displacement). Ascending.
template <class Moved, class ForNeighbours>
std::vector<std::size_t> reach_interpolants(const ChangeReach& r, Moved moved, ForNeighbours for_neighbours) {
  const std::size_t count = r.left.size();
  std::vector<std::uint8_t> taken(count, 0);
  for (std::size_t k = 0; k < count; ++k) {
    if (moved(k) > 0) taken[k] = 1;
    if (!r.within(k)) continue;
    for_neighbours(k, [&](std::size_t j) {
      if (!r.within(j)) taken[j] = 1;
    });
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < count; ++k)
    if (taken[k]) out.push_back(k);
  return out;
}

}  // namespace pam::reassign_detail
