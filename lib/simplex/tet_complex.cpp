#include "simplex/tet_complex.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/bucket_sort.h"
#include "core/error.h"
#include "core/parallel_chunks.h"
#include "geom/predicates.h"
#include "mesh/compact_nodes.h"

namespace pam::simplex {

const std::array<std::array<int, 3>, 4> kTetFaceSlots = {{{2, 1, 3}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}}};

namespace {

using Key3 = std::array<Index, 3>;

// Below these a second worker in from_mesh costs more than it saves.
constexpr std::size_t kMinTetsPerWorker = 20000;
constexpr std::size_t kMinNodesPerWorker = 5000;

Key3 sorted3(Index a, Index b, Index c) {
  // Three compare-exchanges: the ascending order std::sort gives.
  if (b < a) std::swap(a, b);
  if (c < b) std::swap(b, c);
  if (b < a) std::swap(a, b);
  return {a, b, c};
}

// std::array's == and <, component by component: the same answers, without
// the call to memcmp the library's == makes (faces are matched by these keys
// in every cavity replaced).
bool same_key(const Key3& x, const Key3& y) { return x[0] == y[0] && x[1] == y[1] && x[2] == y[2]; }
bool key_less(const Key3& x, const Key3& y) {
  if (x[0] != y[0]) return x[0] < y[0];
  if (x[1] != y[1]) return x[1] < y[1];
  return x[2] < y[2];
}

// A face occurrence while faces are matched: who has it and what it carries.
struct FaceRecord {
  Key3 key;
  Index owner;  // tet slot (outer) or position in new_tets (new)
  int side;     // local face
  bool is_new;
  Index across;   // outer: the tet beyond (kNoIndex on the boundary)
  Index triangle; // outer: its constrained triangle
  bool operator<(const FaceRecord& o) const {
    if (!same_key(key, o.key)) return key_less(key, o.key);
    if (is_new != o.is_new) return is_new < o.is_new;
    if (owner != o.owner) return owner < o.owner;
    return side < o.side;
  }
};

}  // namespace

Index TetComplex::add_node(const double* p) {
  coords.insert(coords.end(), p, p + 3);
  node_tet.push_back(kNoIndex);
  if (!node_dead_.empty()) node_dead_.push_back(0);
  return node_count() - 1;
}

void TetComplex::node_star(Index v, std::vector<Index>& out) const {
  out.clear();
  out.push_back(node_tet[v]);
  // Whether a tet is already in `out`, from a small open-addressed table
  // rather than a search of `out` (a star holds tens of tets, each found up
  // to three times): the same answers, so the same order. A star past half
  // the table is searched as before.
  constexpr std::uint32_t kTableBits = 8;
  constexpr std::size_t kTable = std::size_t{1} << kTableBits;
  std::array<Index, kTable> table;
  table.fill(kNoIndex);
  const auto slot = [&](Index n) {
    return static_cast<std::size_t>((static_cast<std::uint32_t>(n) * 2654435761u) >> (32 - kTableBits));
  };
  const auto add_new = [&](Index n) {  // true when n was not in out yet
    if (out.size() > kTable / 2) {
      if (std::find(out.begin(), out.end(), n) != out.end()) return false;
      out.push_back(n);
      return true;
    }
    for (std::size_t i = slot(n);; i = (i + 1) & (kTable - 1)) {
      if (table[i] == n) return false;
      if (table[i] == kNoIndex) {
        table[i] = n;
        out.push_back(n);
        return true;
      }
    }
  };
  table[slot(out.front())] = out.front();
  for (std::size_t q = 0; q < out.size(); ++q) {
    const Index t = out[q];
    const int sv = slot_of(t, v);
    for (int k = 0; k < 4; ++k) {
      if (k == sv) continue;
      const Index n = neighbor(t, k);
      if (n != kNoIndex) add_new(n);
    }
  }
}

std::vector<std::uint8_t> TetComplex::free_nodes() const {
  std::vector<std::uint8_t> free(static_cast<std::size_t>(node_count()), 1);
  for (const SurfaceTriangle& s : triangles)
    if (s.alive)
      for (Index v : s.nodes) free[v] = 0;
  for (const ConstrainedEdge& e : edges)
    if (e.alive)
      for (Index v : e.nodes) free[v] = 0;
  return free;
}

void TetComplex::edge_star(Index a, Index b, Index start, bool cross_constrained, std::vector<Index>& out,
                           std::size_t limit) const {
  out.clear();
  out.push_back(start);
  for (std::size_t q = 0; q < out.size() && out.size() <= limit; ++q) {
    const Index t = out[q];
    const int ia = slot_of(t, a), ib = slot_of(t, b);
    for (int k = 0; k < 4; ++k) {
      if (k == ia || k == ib) continue;
      const Index n = neighbor(t, k);
      if (n == kNoIndex || (!cross_constrained && face_constrained(t, k))) continue;
      if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
  }
}

Index TetComplex::add_edge(const ConstrainedEdge& e) {
  const Index id = static_cast<Index>(edges.size());
  edges.push_back(e);
  edge_index[edge_key(e.nodes[0], e.nodes[1])] = id;
  return id;
}

void TetComplex::kill_edge(Index e) {
  edges[e].alive = false;
  edge_index.erase(edge_key(edges[e].nodes[0], edges[e].nodes[1]));
}

bool TetComplex::replace(std::span<const Index> old_tets, std::span<const NewTet> new_tets,
                         std::span<const SurfaceTriangle> new_triangles, std::span<const Index> dead_triangles,
                         std::vector<Index>* created) {
  // Whether a tet is one of old_tets, from a small open-addressed table
  // rather than a search of the list (each old tet's four neighbours are
  // asked, and again when the links are made): the same answers.
  thread_local std::vector<Index> old_table;
  std::size_t table_size = 16;
  while (table_size < 2 * old_tets.size()) table_size *= 2;
  old_table.assign(table_size, kNoIndex);
  const std::size_t mask = table_size - 1;
  const auto slot = [&](Index t) { return static_cast<std::size_t>(static_cast<std::uint32_t>(t) * 2654435761u) & mask; };
  for (Index t : old_tets)
    for (std::size_t i = slot(t);; i = (i + 1) & mask) {
      if (old_table[i] == t) break;
      if (old_table[i] == kNoIndex) {
        old_table[i] = t;
        break;
      }
    }
  auto is_old = [&](Index t) {
    if (t == kNoIndex) return false;
    for (std::size_t i = slot(t);; i = (i + 1) & mask) {
      if (old_table[i] == t) return true;
      if (old_table[i] == kNoIndex) return false;
    }
  };
  auto is_dead = [&](Index tri) {
    return std::find(dead_triangles.begin(), dead_triangles.end(), tri) != dead_triangles.end();
  };
  // Scratch kept between calls (coarsen and refine replace cavities many
  // thousand times; the allocations cost more than the small sorts).
  thread_local std::vector<FaceRecord> faces;
  faces.clear();
  for (Index t : old_tets)
    for (int k = 0; k < 4; ++k) {
      const Index n = neighbor(t, k);
      if (n != kNoIndex && is_old(n)) continue;
      const auto f = face_nodes(t, k);
      faces.push_back({sorted3(f[0], f[1], f[2]), t, k, false, n, face_triangle(t, k)});
    }
  for (std::size_t i = 0; i < new_tets.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      const auto& v = new_tets[i].nodes;
      const auto& s = kTetFaceSlots[k];
      faces.push_back({sorted3(v[s[0]], v[s[1]], v[s[2]]), static_cast<Index>(i), k, true, kNoIndex, kNoIndex});
    }
  std::sort(faces.begin(), faces.end());

  thread_local std::vector<Key3> new_tri_keys;
  new_tri_keys.clear();
  for (const SurfaceTriangle& s : new_triangles) new_tri_keys.push_back(sorted3(s.nodes[0], s.nodes[1], s.nodes[2]));
  auto new_tri_of = [&](const Key3& k) -> Index {
    for (std::size_t i = 0; i < new_tri_keys.size(); ++i)
      if (same_key(new_tri_keys[i], k)) return static_cast<Index>(i);
    return kNoIndex;
  };

  // Decide every link before changing anything.
  struct Link {
    Index new_tet;
    int side;
    Index across_new;  // position in new_tets, or kNoIndex
    int across_side;
    Index across_old;  // outer tet, or kNoIndex
    Index triangle;    // existing triangle, or kNoIndex
    Index new_triangle;  // position in new_triangles, or kNoIndex
  };
  thread_local std::vector<Link> links;
  links.clear();
  thread_local std::vector<int> new_tri_uses;
  new_tri_uses.assign(new_triangles.size(), 0);
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && same_key(faces[j].key, faces[i].key)) ++j;
    const std::size_t count = j - i;
    const FaceRecord& f0 = faces[i];
    if (count > 2) return false;
    if (count == 1) {
      if (f0.is_new) {
        const Index nt = new_tri_of(f0.key);
        if (nt == kNoIndex) return false;
        ++new_tri_uses[nt];
        links.push_back({f0.owner, f0.side, kNoIndex, 0, kNoIndex, kNoIndex, nt});
      } else {
        // An old face nobody covers: only a constrained face being split may go.
        if (f0.across != kNoIndex || f0.triangle == kNoIndex || !is_dead(f0.triangle)) return false;
      }
    } else {
      const FaceRecord& f1 = faces[i + 1];
      if (!f0.is_new && !f1.is_new) return false;
      if (f0.is_new && f1.is_new) {
        const Index nt = new_tri_of(f0.key);
        if (nt != kNoIndex) new_tri_uses[nt] += 2;
        links.push_back({f0.owner, f0.side, f1.owner, f1.side, kNoIndex, kNoIndex, nt});
        links.push_back({f1.owner, f1.side, f0.owner, f0.side, kNoIndex, kNoIndex, nt});
      } else {
        const FaceRecord& o = f0.is_new ? f1 : f0;
        const FaceRecord& n = f0.is_new ? f0 : f1;
        if (o.triangle != kNoIndex && is_dead(o.triangle)) return false;
        if (new_tri_of(n.key) != kNoIndex) return false;
        links.push_back({n.owner, n.side, kNoIndex, 0, o.across, o.triangle, kNoIndex});
      }
    }
    i = j;
  }
  for (int u : new_tri_uses)
    if (u == 0) return false;

  // Apply.
  for (Index t : old_tets) {
    tet_alive[t] = 0;
    --live_tets_;
  }
  for (Index tri : dead_triangles) triangles[tri].alive = false;
  const Index first_tri = static_cast<Index>(triangles.size());
  for (const SurfaceTriangle& s : new_triangles) triangles.push_back(s);
  const Index first = tet_slots();
  for (const NewTet& nt : new_tets) {
    tet_nodes.insert(tet_nodes.end(), nt.nodes.begin(), nt.nodes.end());
    tet_refs.push_back(nt.ref);
    tet_adj.insert(tet_adj.end(), 4, kNoIndex);
    tet_face_tri.insert(tet_face_tri.end(), 4, kNoIndex);
    tet_alive.push_back(1);
    tet_origin.push_back(nt.origin);
    ++live_tets_;
    for (Index v : nt.nodes) node_tet[v] = tet_slots() - 1;
    if (created) created->push_back(tet_slots() - 1);
  }
  for (const Link& l : links) {
    const std::size_t at = 4 * static_cast<std::size_t>(first + l.new_tet) + l.side;
    if (l.across_new != kNoIndex) {
      tet_adj[at] = first + l.across_new;
    } else if (l.across_old != kNoIndex) {
      tet_adj[at] = l.across_old;
      for (int k = 0; k < 4; ++k) {
        Index& back = tet_adj[4 * static_cast<std::size_t>(l.across_old) + k];
        if (back != kNoIndex && !tet_alive[back] && is_old(back)) {
          // The outer tet's face toward the cavity: it holds this face's nodes.
          const auto fk = face_nodes(l.across_old, k);
          const auto& v = new_tets[l.new_tet].nodes;
          const auto& s = kTetFaceSlots[l.side];
          if (same_key(sorted3(fk[0], fk[1], fk[2]), sorted3(v[s[0]], v[s[1]], v[s[2]]))) {
            if (remember_input_adjacency_ && l.across_old < input_tets) {
              const std::size_t at_old = 4 * static_cast<std::size_t>(l.across_old);
              input_adjacency_.try_emplace(l.across_old, std::array<Index, 4>{tet_adj[at_old], tet_adj[at_old + 1],
                                                                             tet_adj[at_old + 2], tet_adj[at_old + 3]});
            }
            back = first + l.new_tet;
          }
        }
      }
    }
    const Index tri = l.triangle != kNoIndex ? l.triangle
                      : l.new_triangle != kNoIndex ? first_tri + l.new_triangle
                                                   : kNoIndex;
    if (tri != kNoIndex) {
      tet_face_tri[at] = tri;
      triangles[tri].tet = first + l.new_tet;
    }
  }
  return true;
}

TetComplex TetComplex::from_mesh(const Mesh& mesh, int threads) {
  TetComplex c;
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  const Index nt = static_cast<Index>(tets.size());
  // Room for the nodes and tets refinement appends, so that the first ones
  // do not copy the whole arrays (capacity only: untouched pages cost nothing).
  const std::size_t node_room = mesh.node_count() + mesh.node_count() / 16 + 1024;
  const std::size_t slot_room = static_cast<std::size_t>(nt) + static_cast<std::size_t>(nt) / 8 + 1024;
  c.coords.reserve(3 * node_room);
  c.node_tet.reserve(node_room);
  c.tet_nodes.reserve(4 * slot_room);
  c.tet_refs.reserve(slot_room);
  c.tet_adj.reserve(4 * slot_room);
  c.tet_face_tri.reserve(4 * slot_room);
  c.tet_alive.reserve(slot_room);
  c.tet_origin.reserve(slot_room);
  c.coords.assign(mesh.coords.begin(), mesh.coords.end());
  c.input_nodes = static_cast<Index>(mesh.node_count());
  c.node_tet.assign(mesh.node_count(), kNoIndex);
  c.input_tets = nt;
  c.tet_nodes.assign(tets.nodes.begin(), tets.nodes.end());
  c.tet_refs.assign(tets.refs.begin(), tets.refs.end());
  c.tet_adj.assign(4 * static_cast<std::size_t>(nt), kNoIndex);
  c.tet_face_tri.assign(4 * static_cast<std::size_t>(nt), kNoIndex);
  c.tet_alive.assign(nt, 1);
  c.tet_origin.resize(nt);
  c.live_tets_ = nt;
  // Each chunk stops at its first bad tet and the first chunk's error is the
  // one thrown: the lowest bad tet, as one pass would name it.
  parallel_chunks(static_cast<std::size_t>(nt), threads, kMinTetsPerWorker, [&](std::size_t begin, std::size_t end, int) {
    for (Index t = static_cast<Index>(begin); t < static_cast<Index>(end); ++t) {
      c.tet_origin[t] = t;
      const Index* v = c.tet(t);
      const Sign s = orient3d(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3]));
      if (s != Sign::Positive)
        throw_bad_input("not a valid tetrahedral mesh", "", 0,
                        std::string(s == Sign::Zero ? "degenerate" : "inverted") + " tetrahedron " + std::to_string(t) +
                            " (editing needs a valid mesh; smooth or untangle it first)");
    }
  });
  // A node's tet is the last one listing it, as the walks expect it.
  for (Index t = 0; t < nt; ++t) {
    const Index* v = c.tet(t);
    for (int k = 0; k < 4; ++k) c.node_tet[v[k]] = t;
  }

  // Faces by sorted node triple; equal triples are neighbours. Ordered by
  // (key, code): bucketed by the smallest node first (counting sort), then
  // each small bucket sorted, which is much cheaper than one sort of all
  // 4 #tets faces. The filing is core/bucket_sort.h's on threads, and a
  // bucket's order is then its sort's (a total order: the codes differ),
  // so the complex is the same for any count.
  struct Slot {
    Key3 key;
    Index code;  // 4 * tet + face
    bool operator<(const Slot& o) const {
      if (key[0] != o.key[0]) return key[0] < o.key[0];
      if (key[1] != o.key[1]) return key[1] < o.key[1];
      if (key[2] != o.key[2]) return key[2] < o.key[2];
      return code < o.code;
    }
  };
  const std::size_t n_nodes = mesh.node_count();
  const Buckets<Slot> faces = bucket_sort<Slot>(
      static_cast<std::size_t>(nt), n_nodes, threads, kMinTetsPerWorker,
      [&](std::size_t first, std::size_t last, auto&& emit) {
        for (Index t = static_cast<Index>(first); t < static_cast<Index>(last); ++t)
          for (int k = 0; k < 4; ++k) {
            const auto f = c.face_nodes(t, k);
            const Key3 key = sorted3(f[0], f[1], f[2]);
            emit(key[0], [&] { return Slot{key, 4 * t + k}; });
          }
      });
  const std::span<Slot> slots(faces.slots.get(), faces.size());
  const std::vector<std::size_t>& bucket = faces.start;
  // The buckets of a run of nodes each, sorted and matched: a face's uses
  // share its smallest node, so they meet in one bucket. Each chunk stops at
  // its first face of more than two tets and the first chunk's is thrown,
  // the one a single pass meets first.
  parallel_chunks(n_nodes, threads, kMinNodesPerWorker, [&](std::size_t first, std::size_t last, int) {
    for (std::size_t n = first; n < last; ++n)
      std::sort(slots.begin() + static_cast<std::ptrdiff_t>(bucket[n]),
                slots.begin() + static_cast<std::ptrdiff_t>(bucket[n + 1]));
    const std::size_t end = bucket[last];
    for (std::size_t i = bucket[first]; i < end;) {
      std::size_t j = i + 1;
      while (j < end && same_key(slots[j].key, slots[i].key)) ++j;
      if (j - i > 2)
        throw_bad_input("not a valid tetrahedral mesh", "", 0,
                        "non-manifold face of tetrahedron " + std::to_string(slots[i].code / 4) + " (shared by " +
                            std::to_string(j - i) + " tetrahedra)");
      if (j - i == 2) {
        c.tet_adj[slots[i].code] = slots[i + 1].code / 4;
        c.tet_adj[slots[i + 1].code] = slots[i].code / 4;
      }
      i = j;
    }
  });

  const ElementBlock& tris = mesh.block(ElementType::Triangle);
  for (std::size_t e = 0; e < tris.size(); ++e) {
    const Index* v = tris.element(e);
    const Key3 key = sorted3(v[0], v[1], v[2]);
    if (key[0] < 0 || static_cast<std::size_t>(key[2]) >= n_nodes)
      throw_bad_input("not a valid tetrahedral mesh", "", 0, "triangle " + std::to_string(e) + " is not a face of any tetrahedron");
    // Within the bucket of its smallest node.
    const auto bucket_end = slots.begin() + static_cast<std::ptrdiff_t>(bucket[static_cast<std::size_t>(key[0]) + 1]);
    auto it = std::lower_bound(slots.begin() + static_cast<std::ptrdiff_t>(bucket[static_cast<std::size_t>(key[0])]),
                               bucket_end, Slot{key, -1});
    if (it == bucket_end || !same_key(it->key, key))
      throw_bad_input("not a valid tetrahedral mesh", "", 0,
                      "triangle " + std::to_string(e) + " is not a face of any tetrahedron");
    const Index id = static_cast<Index>(c.triangles.size());
    c.triangles.push_back({{v[0], v[1], v[2]}, tris.refs[e], true, true, static_cast<Index>(e)});
    for (; it != bucket_end && same_key(it->key, key); ++it) {
      if (c.tet_face_tri[it->code] != kNoIndex)
        throw_bad_input("not a valid tetrahedral mesh", "", 0, "triangle " + std::to_string(e) + " repeats another triangle");
      c.tet_face_tri[it->code] = id;
      c.triangles[id].tet = it->code / 4;
    }
  }
  // Faces that bound a region but carry no triangle still constrain the
  // refinement; they get a derived triangle facing out of their first tet.
  for (Index t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k) {
      const std::size_t at = 4 * static_cast<std::size_t>(t) + k;
      if (c.tet_face_tri[at] != kNoIndex) continue;
      const Index n = c.tet_adj[at];
      if (n != kNoIndex && c.tet_refs[n] == c.tet_refs[t]) continue;
      const auto f = c.face_nodes(t, k);
      const Index id = static_cast<Index>(c.triangles.size());
      c.triangles.push_back({{f[0], f[2], f[1]}, 0, true, false, kNoIndex, t});
      c.tet_face_tri[at] = id;
      if (n != kNoIndex)
        for (int m = 0; m < 4; ++m)
          if (c.tet_adj[4 * static_cast<std::size_t>(n) + m] == t) c.tet_face_tri[4 * static_cast<std::size_t>(n) + m] = id;
    }

  const ElementBlock& edges = mesh.block(ElementType::Edge);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Index* v = edges.element(e);
    if (v[0] == v[1]) throw_bad_input("not a valid tetrahedral mesh", "", 0, "edge " + std::to_string(e) + " has one node twice");
    if (c.edge_constrained(v[0], v[1])) continue;
    c.add_edge({{v[0], v[1]}, edges.refs[e], true, true, static_cast<Index>(e), {v[0], v[1]}});
  }
  // Curves where triangles of different refs meet, or where the surface is
  // not a two-sided sheet, are model edges even without edge elements.
  struct SideUse {
    std::uint64_t key;
    Ref ref;
    Index a, b;
    bool operator<(const SideUse& o) const { return key != o.key ? key < o.key : ref < o.ref; }
  };
  // Ordered by (key, ref) as the faces above: bucketed by the lower node
  // (the key's high half), then each small bucket sorted.
  std::vector<std::size_t> side_bucket(n_nodes + 1, 0);
  for (const SurfaceTriangle& s : c.triangles)
    for (int k = 0; k < 3; ++k) ++side_bucket[static_cast<std::size_t>(std::min(s.nodes[k], s.nodes[(k + 1) % 3])) + 1];
  for (std::size_t n = 0; n < n_nodes; ++n) side_bucket[n + 1] += side_bucket[n];
  std::vector<SideUse> uses(side_bucket[n_nodes]);
  {
    std::vector<std::size_t> fill(side_bucket.begin(), side_bucket.end() - 1);
    for (const SurfaceTriangle& s : c.triangles)
      for (int k = 0; k < 3; ++k) {
        const Index a = s.nodes[k], b = s.nodes[(k + 1) % 3];
        uses[fill[static_cast<std::size_t>(std::min(a, b))]++] = {edge_key(a, b), s.ref, std::min(a, b), std::max(a, b)};
      }
  }
  for (std::size_t n = 0; n < n_nodes; ++n)
    std::sort(uses.begin() + static_cast<std::ptrdiff_t>(side_bucket[n]),
              uses.begin() + static_cast<std::ptrdiff_t>(side_bucket[n + 1]));
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    bool mixed = false;
    while (j < uses.size() && uses[j].key == uses[i].key) {
      mixed = mixed || uses[j].ref != uses[i].ref;
      ++j;
    }
    if ((mixed || j - i != 2) && !c.edge_constrained(uses[i].a, uses[i].b))
      c.add_edge({{uses[i].a, uses[i].b}, 0, true, false, kNoIndex, {uses[i].a, uses[i].b}});
    i = j;
  }
  return c;
}

bool TetComplex::remove_node(Index v, std::span<const NewTet> filling,
                             std::span<const SurfaceTriangle> new_triangles, std::span<const Index> dead_triangles,
                             std::span<const ConstrainedEdge> new_edges, std::vector<Index>* created) {
  if (v < 0 || v >= node_count() || !node_alive(v)) return false;
  const Index start = node_tet[v];
  if (start == kNoIndex || !alive(start) || slot_of(start, v) < 0) return false;
  std::vector<Index> star;
  node_star(v, star);
  return remove_node(v, star, filling, new_triangles, dead_triangles, new_edges, created);
}

bool TetComplex::remove_node(Index v, std::span<const Index> star, std::span<const NewTet> filling,
                             std::span<const SurfaceTriangle> new_triangles, std::span<const Index> dead_triangles,
                             std::span<const ConstrainedEdge> new_edges, std::vector<Index>* created) {
  if (v < 0 || v >= node_count() || !node_alive(v)) return false;
  const Index start = node_tet[v];
  if (start == kNoIndex || !alive(start) || slot_of(start, v) < 0) return false;
  for (const NewTet& t : filling)
    if (std::find(t.nodes.begin(), t.nodes.end(), v) != t.nodes.end()) return false;
  // The constrained edges at v join it to nodes of its star.
  thread_local std::vector<Index> edges_at_v;
  edges_at_v.clear();
  for (Index t : star)
    for (int k = 0; k < 4; ++k) {
      const Index u = tet(t)[k];
      if (u == v) continue;
      const auto it = edge_index.find(edge_key(u, v));
      if (it != edge_index.end() && std::find(edges_at_v.begin(), edges_at_v.end(), it->second) == edges_at_v.end())
        edges_at_v.push_back(it->second);
    }
  if (!replace(star, filling, new_triangles, dead_triangles, created)) return false;
  for (Index e : edges_at_v) kill_edge(e);
  for (const ConstrainedEdge& e : new_edges) add_edge(e);
  if (node_dead_.empty()) node_dead_.assign(static_cast<std::size_t>(node_count()), 0);
  node_dead_[static_cast<std::size_t>(v)] = 1;
  node_tet[v] = kNoIndex;
  ++removed_nodes_;
  return true;
}

Mesh TetComplex::to_mesh(const Mesh& input, std::vector<Index>* element_source, std::vector<Index>* old_to_new) const {
  if (has_removed_nodes()) {
    std::vector<std::uint8_t> keep(static_cast<std::size_t>(node_count()));
    for (Index n = 0; n < node_count(); ++n) keep[static_cast<std::size_t>(n)] = node_alive(n) ? 1 : 0;
    const std::vector<Index> ids = compacted_node_ids(keep);
    if (element_source) *element_source = output_element_sources(input);
    if (old_to_new) *old_to_new = ids;
    return compact_nodes(mesh_in_complex_ids(input), ids);
  }
  if (old_to_new) {
    old_to_new->resize(static_cast<std::size_t>(node_count()));
    for (Index n = 0; n < node_count(); ++n) (*old_to_new)[static_cast<std::size_t>(n)] = n;
  }
  if (element_source) *element_source = output_element_sources(input);
  return mesh_in_complex_ids(input);
}

std::vector<Index> TetComplex::output_element_sources(const Mesh& input) const {
  // The order mesh_in_complex_ids writes: edges, triangles, the input's
  // quadrilaterals, tets, the input's hexahedra.
  std::vector<Index> source;
  auto at = [&](ElementType t, Index i) { return static_cast<Index>(input.cell_offset(t)) + i; };
  for (const ConstrainedEdge& e : edges)
    if (e.alive && e.emitted) source.push_back(e.input_index != kNoIndex ? at(ElementType::Edge, e.input_index) : kNoIndex);
  for (const SurfaceTriangle& t : triangles)
    if (t.alive && t.emitted)
      source.push_back(t.input_index != kNoIndex ? at(ElementType::Triangle, t.input_index) : kNoIndex);
  for (std::size_t q = 0; q < input.block(ElementType::Quadrilateral).size(); ++q)
    source.push_back(at(ElementType::Quadrilateral, static_cast<Index>(q)));
  for (Index t = 0; t < tet_slots(); ++t)
    if (alive(t)) source.push_back(t < input_tets ? at(ElementType::Tetrahedron, t) : kNoIndex);
  for (std::size_t h = 0; h < input.block(ElementType::Hexahedron).size(); ++h)
    source.push_back(at(ElementType::Hexahedron, static_cast<Index>(h)));
  return source;
}

Mesh TetComplex::mesh_in_complex_ids(const Mesh& input) const {
  Mesh m = input;
  const std::size_t added = static_cast<std::size_t>(node_count()) - input.node_count();
  m.coords = coords;
  m.node_refs.resize(static_cast<std::size_t>(node_count()), 0);
  for (DataArray& a : m.point_data) a.values.resize(a.values.size() + added * a.components, 0.0);
  m.cell_data.clear();

  ElementBlock& tb = m.block(ElementType::Tetrahedron);
  tb.clear();
  for (Index t = 0; t < tet_slots(); ++t)
    if (alive(t)) tb.add(tet(t), tet_refs[t]);

  ElementBlock& fb = m.block(ElementType::Triangle);
  fb.clear();
  for (const SurfaceTriangle& s : triangles)
    if (s.alive && s.emitted) fb.add(s.nodes.data(), s.ref);

  // Ridges point into the edge block; they follow their edge when it
  // survives and pass to both halves when it was split.
  std::vector<std::uint8_t> ridge(input.block(ElementType::Edge).size(), 0);
  for (Index r : input.ridges)
    if (r >= 0 && static_cast<std::size_t>(r) < ridge.size()) ridge[r] = 1;
  ElementBlock& eb = m.block(ElementType::Edge);
  eb.clear();
  m.ridges.clear();
  for (const ConstrainedEdge& e : edges) {
    if (!e.alive || !e.emitted) continue;
    bool is_ridge = false;
    if (e.input_index != kNoIndex) {
      is_ridge = ridge[e.input_index] != 0;
    } else {
      // A split piece: it is a ridge when the input edge it came from was.
      const ElementBlock& ie = input.block(ElementType::Edge);
      for (std::size_t k = 0; k < ie.size() && !is_ridge; ++k) {
        const Index* v = ie.element(k);
        is_ridge = ridge[k] && edge_key(v[0], v[1]) == edge_key(e.origin[0], e.origin[1]);
      }
    }
    if (is_ridge) m.ridges.push_back(static_cast<Index>(eb.size()));
    eb.add(e.nodes.data(), e.ref);
  }
  return m;
}

}  // namespace pam::simplex
