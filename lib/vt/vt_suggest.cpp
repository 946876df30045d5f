#include "vt/vt_suggest.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "vt/mesh_model.h"

namespace pam {

namespace {

// Union-find over ids, deterministic: the root of a set is its smallest id.
class Groups {
 public:
  int root(int x) {
    auto it = parent_.find(x);
    if (it == parent_.end()) return parent_[x] = x;
    return it->second == x ? x : it->second = root(it->second);
  }
  void join(int a, int b) {
    int ra = root(a), rb = root(b);
    if (ra != rb) parent_[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::map<int, std::vector<int>> sets() {
    std::map<int, std::vector<int>> out;
    for (auto& [x, p] : parent_) out[root(x)].push_back(x);
    return out;
  }

 private:
  std::map<int, int> parent_;
};

std::vector<int> shared(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// The pieces of a composite edge in chain order, from an end (or, for a
// closed chain, from its smallest id).
std::vector<int> chain_order(const DesignModel& m, std::vector<int> pieces) {
  std::map<int, int> vertex_uses;
  for (int e : pieces)
    for (int v : m.boundary({1, e})) ++vertex_uses[v];
  // Start at a piece with a vertex no other piece shares (an open chain's end).
  int start = *std::min_element(pieces.begin(), pieces.end());
  for (auto it = pieces.rbegin(); it != pieces.rend(); ++it)
    for (int v : m.boundary({1, *it}))
      if (vertex_uses[v] == 1) start = *it;
  std::vector<int> order{start};
  std::set<int> left(pieces.begin(), pieces.end());
  left.erase(start);
  while (!left.empty()) {
    int last = order.back();
    int next = 0;
    for (int e : left)
      if (m.adjacent({1, last}, {1, e})) {
        next = e;
        break;
      }
    if (!next) break;
    order.push_back(next);
    left.erase(next);
  }
  order.insert(order.end(), left.begin(), left.end());
  return order;
}

}  // namespace

Suggestion suggest_virtual_topology(const DesignModel& m, double h) {
  Suggestion out;
  out.vt.mesh_size = h;

  // Faces narrower than h join the neighbours across their longest shared
  // boundary (all of them when several are equally long, as both walls of a slot).
  Groups faces;
  std::vector<int> narrow;
  for (int f : m.ids(2))
    if (m.face_width(f) < h) narrow.push_back(f);
  for (int f : narrow) {
    std::vector<std::pair<double, int>> by_length;
    for (int g : m.ids(2)) {
      if (g == f || !m.adjacent({2, f}, {2, g})) continue;
      double length = 0;
      for (int e : shared(m.boundary({2, f}), m.boundary({2, g}))) length += m.edge_length(e);
      by_length.push_back({length, g});
    }
    if (by_length.empty()) continue;
    double longest = 0;
    for (auto& [len, g] : by_length) longest = std::max(longest, len);
    for (auto& [len, g] : by_length)
      if (len >= longest * (1 - 1e-6)) faces.join(f, g);
    out.vt.suppressed.push_back({2, f, "face narrower than the mesh size", m.face_width(f)});
  }
  VirtualTopology with_faces;
  for (auto& [root, members] : faces.sets()) {
    if (members.size() < 2) continue;
    // The composite keeps the id of its largest member.
    int id = members[0];
    for (int g : members)
      if (m.face_area(g) > m.face_area(id)) id = g;
    with_faces.entities.push_back({2, id, members, {}, "faces merged over a feature narrower than the mesh size"});
  }

  // Chain edges at vertices where exactly two mesh-model edges meet and
  // both bound the same mesh-model faces.
  MeshModel mm(m, with_faces);
  Groups edges;
  std::set<int> chained;
  for (int v : m.ids(0)) {
    if (mm.absorbed_into({0, v}) != EntityKey{0, v}) continue;
    const auto& incident = mm.cobounding({0, v});
    if (incident.size() != 2) continue;
    int a = incident[0], b = incident[1];
    if (mm.cobounding({1, a}) != mm.cobounding({1, b})) continue;
    if (m.edge_is_closed(a) || m.edge_is_closed(b)) continue;
    edges.join(a, b);
    chained.insert(a);
    chained.insert(b);
  }
  out.vt.entities = with_faces.entities;
  for (auto& [root, members] : edges.sets()) {
    if (members.size() < 2) continue;
    std::vector<int> order = chain_order(m, members);
    int id = order[0];
    for (int e : order)
      if (m.edge_length(e) > m.edge_length(id)) id = e;
    out.vt.entities.push_back({1, id, order, {}, "edges chained across vertices between the same faces"});
  }
  for (int e : m.ids(1)) {
    double length = m.edge_length(e);
    if (!(length < h)) continue;
    bool absorbed = mm.absorbed_into({1, e}).dim > 1;
    if (chained.count(e))
      out.vt.suppressed.push_back({1, e, "edge shorter than the mesh size", length});
    else if (!absorbed)
      out.short_edges_left.push_back(e);
  }
  return out;
}

}  // namespace pam
