#include "coarsen/collapse_topology.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>

#include "coarsen/node_marks.h"
#include "core/sort_unique.h"

namespace pam::coarsen {

using simplex::ConstrainedEdge;
using simplex::NewTet;
using simplex::SurfaceTriangle;
using simplex::TetComplex;
using simplex::TriComplex;
using simplex::TriSegment;
using simplex::edge_key;

namespace {

using Triple = std::array<Index, 3>;

Triple sorted3(Index a, Index b, Index c) {
  Triple t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

// True when every element of sorted `a` that is in sorted `b` is in sorted `allowed`.
template <class T>
bool common_within(const std::vector<T>& a, const std::vector<T>& b, const std::vector<T>& allowed) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i] < b[j]) {
      ++i;
    } else if (b[j] < a[i]) {
      ++j;
    } else {
      if (!std::binary_search(allowed.begin(), allowed.end(), a[i])) return false;
      ++i;
      ++j;
    }
  }
  return true;
}

// The link of node x in a tet complex closed by the ghost node g.
void tet_link(const TetComplex& c, Index x, std::span<const Index> star, Index g, TetLink& l) {
  l.vertices.clear();
  l.edges.clear();
  l.triangles.clear();
  for (Index t : star) {
    const int sx = c.slot_of(t, x);
    const auto f = c.face_nodes(t, sx);
    for (Index v : f) l.vertices.push_back(v);
    l.edges.push_back(edge_key(f[0], f[1]));
    l.edges.push_back(edge_key(f[1], f[2]));
    l.edges.push_back(edge_key(f[0], f[2]));
    l.triangles.push_back(sorted3(f[0], f[1], f[2]));
    for (int k = 0; k < 4; ++k) {
      if (k == sx || c.neighbor(t, k) != kNoIndex) continue;
      // A boundary face (x, a, b): the ghost tet (x, a, b, g) adds g, (a, g),
      // (b, g) and (a, b, g) to x's link.
      const auto b = c.face_nodes(t, k);
      Index other[2], n = 0;
      for (Index v : b)
        if (v != x) other[n++] = v;
      l.vertices.push_back(g);
      l.edges.push_back(edge_key(other[0], g));
      l.edges.push_back(edge_key(other[1], g));
      l.triangles.push_back(sorted3(other[0], other[1], g));
    }
  }
  sort_unique(l.vertices);
  sort_unique(l.edges);
  sort_unique(l.triangles);
}

// Nodes joined to x by a constrained segment, among the nodes of x's star.
void segment_neighbours(const TetComplex& c, Index x, std::span<const Index> star, std::vector<Index>& out) {
  out.clear();
  for (Index t : star)
    for (int k = 0; k < 4; ++k) {
      const Index u = c.tet(t)[k];
      if (u != x && c.edge_constrained(x, u)) out.push_back(u);
    }
  sort_unique(out);
}

// Calls side(a, b) for the side opposite `centre` of each triangle of `ref`
// on a face of the star's tets, until side returns false (then false): the
// centre's surface link on that ref, side by side.
template <class Star, class Side>
bool link_sides(const TetComplex& c, const Star& star, Index centre, Ref ref, Side&& side) {
  for (Index t : star) {
    const int sx = c.slot_of(t, centre);
    for (int k = 0; k < 4; ++k) {
      if (k == sx) continue;
      const Index tri = c.face_triangle(t, k);
      if (tri == kNoIndex || c.triangles[tri].ref != ref) continue;
      Index other[2], n = 0;
      for (Index v : c.triangles[tri].nodes)
        if (v != centre) other[n++] = v;
      if (!side(other[0], other[1])) return false;
    }
  }
  return true;
}

bool disjoint(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
  return common_within(a, b, std::vector<std::uint64_t>{});
}

}  // namespace

namespace {

bool collapse_edge_tets(const TetComplex& c, Index removed, Index kept, TetCollapse& out) {
  out.removed = removed;
  out.kept = kept;
  out.edge_tets.clear();
  out.filling.clear();
  out.old_triangles.clear();
  out.new_triangles.clear();
  out.new_edges.clear();
  for (Index t : out.star)
    if (c.slot_of(t, kept) >= 0) out.edge_tets.push_back(t);
  return !out.edge_tets.empty();
}

}  // namespace

bool tet_collapse_star(const TetComplex& c, Index removed, Index kept, TetCollapse& out) {
  c.node_star(removed, out.star);
  return collapse_edge_tets(c, removed, kept, out);
}

bool tet_collapse_star(const TetComplex& c, Index removed, Index kept, std::span<const Index> star, TetCollapse& out) {
  out.star.assign(star.begin(), star.end());
  return collapse_edge_tets(c, removed, kept, out);
}

void tet_collapse_rest(const TetComplex& c, TetCollapse& out) {
  tet_collapse_filling(c, out);
  tet_collapse_pieces(c, out);
}

void tet_collapse_filling(const TetComplex& c, TetCollapse& out) {
  const Index removed = out.removed, kept = out.kept;
  out.filling.clear();
  for (Index t : out.star) {
    if (c.slot_of(t, kept) >= 0) continue;
    NewTet n;
    const Index* v = c.tet(t);
    for (int k = 0; k < 4; ++k) n.nodes[k] = v[k] == removed ? kept : v[k];
    n.ref = c.tet_refs[t];
    n.origin = c.tet_origin[static_cast<std::size_t>(t)];
    out.filling.push_back(n);
  }
}

void tet_collapse_pieces(const TetComplex& c, TetCollapse& out, bool without_segments) {
  const Index removed = out.removed, kept = out.kept;
  out.old_triangles.clear();
  out.new_triangles.clear();
  out.new_edges.clear();
  for (Index t : out.star) {
    const int sr = c.slot_of(t, removed);
    for (int k = 0; k < 4; ++k) {
      if (k == sr) continue;
      const Index tri = c.face_triangle(t, k);
      if (tri != kNoIndex) out.old_triangles.push_back(tri);
    }
  }
  sort_unique(out.old_triangles);
  for (Index tri : out.old_triangles) {
    const SurfaceTriangle& s = c.triangles[tri];
    if (std::find(s.nodes.begin(), s.nodes.end(), kept) != s.nodes.end()) continue;
    SurfaceTriangle n = s;
    for (Index& v : n.nodes)
      if (v == removed) v = kept;
    n.alive = true;
    n.input_index = kNoIndex;
    n.tet = kNoIndex;
    out.new_triangles.push_back(n);
  }
  // The segments at removed: only where it lies on a constrained curve.
  if (c.edges.empty() || without_segments) return;
  std::vector<Index> seen;
  for (Index t : out.star)
    for (int k = 0; k < 4; ++k) seen.push_back(c.tet(t)[k]);
  sort_unique(seen);
  for (Index u : seen) {
    if (u == removed || u == kept) continue;
    const auto it = c.edge_index.find(edge_key(removed, u));
    if (it == c.edge_index.end()) continue;
    ConstrainedEdge e = c.edges[it->second];
    e.nodes = {e.nodes[0] == removed ? kept : e.nodes[0], e.nodes[1] == removed ? kept : e.nodes[1]};
    e.alive = true;
    e.input_index = kNoIndex;
    out.new_edges.push_back(e);
  }
}

bool tet_collapse(const TetComplex& c, Index removed, Index kept, TetCollapse& out) {
  if (!tet_collapse_star(c, removed, kept, out)) return false;
  tet_collapse_rest(c, out);
  return true;
}

bool tet_link_condition(const TetComplex& c, const TetCollapse& col, std::vector<Index>& kept_star) {
  c.node_star(col.kept, kept_star);
  return tet_link_condition_tets(c, col, kept_star) && tet_link_condition_constrained(c, col, kept_star);
}

void tet_link(const TetComplex& c, Index x, std::span<const Index> star, TetLink& out) {
  tet_link(c, x, star, c.node_count(), out);
}

bool tet_link_condition_tets(const TetComplex& c, const TetCollapse& col, std::span<const Index> kept_star) {
  TetLink lr, lk;
  tet_link(c, col.removed, col.star, lr);
  tet_link(c, col.kept, kept_star, lk);
  return tet_link_condition_tets(c, col, lr, lk);
}

bool tet_link_condition_tets(const TetComplex& c, const TetCollapse& col, const TetLink& lr, const TetLink& lk) {
  const Index g = c.node_count();  // the ghost node
  // The link of the edge: the other nodes of its tets and their opposite
  // edges, and g with (a, g) for each boundary face (removed, kept, a).
  std::vector<Index> edge_vertices;
  std::vector<std::uint64_t> edge_edges;
  for (Index t : col.edge_tets) {
    Index other[2], n = 0;
    for (int k = 0; k < 4; ++k) {
      const Index u = c.tet(t)[k];
      if (u != col.removed && u != col.kept) other[n++] = u;
    }
    edge_vertices.push_back(other[0]);
    edge_vertices.push_back(other[1]);
    edge_edges.push_back(edge_key(other[0], other[1]));
    for (int k = 0; k < 4; ++k) {
      const Index u = c.tet(t)[k];
      if (u == col.removed || u == col.kept || c.neighbor(t, k) != kNoIndex) continue;
      // Face k is opposite u; it is a boundary face with the edge when it lacks u.
      const Index a = other[0] == u ? other[1] : other[0];
      edge_vertices.push_back(g);
      edge_edges.push_back(edge_key(a, g));
    }
  }
  sort_unique(edge_vertices);
  sort_unique(edge_edges);
  if (!common_within(lr.vertices, lk.vertices, edge_vertices)) return false;
  if (!common_within(lr.edges, lk.edges, edge_edges)) return false;
  return common_within(lr.triangles, lk.triangles, std::vector<Triple>{});
}

namespace {

constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};

std::size_t hash_slot(std::uint64_t key, std::size_t mask) {
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 40) & mask;
}

void insert_key(std::vector<std::uint64_t>& table, std::uint64_t key) {
  const std::size_t mask = table.size() - 1;
  for (std::size_t i = hash_slot(key, mask);; i = (i + 1) & mask) {
    if (table[i] == key) return;
    if (table[i] == kEmptyKey) {
      table[i] = key;
      return;
    }
  }
}

bool has_key(const std::vector<std::uint64_t>& table, std::uint64_t key) {
  const std::size_t mask = table.size() - 1;
  for (std::size_t i = hash_slot(key, mask);; i = (i + 1) & mask) {
    if (table[i] == key) return true;
    if (table[i] == kEmptyKey) return false;
  }
}

// An empty table of at least twice `entries` slots, a power of two.
void reset_table(std::vector<std::uint64_t>& table, std::size_t entries) {
  std::size_t size = 16;
  while (size < 2 * entries) size *= 2;
  table.assign(size, kEmptyKey);
}

}  // namespace

bool TetLinkCheck::holds(const TetComplex& c, Index a, Index b, std::span<const Index> star_a,
                         std::span<const Index> star_b) {
  const Index g = c.node_count();  // the ghost node
  const std::size_t nodes = static_cast<std::size_t>(g) + 1;
  if (in_link_b_.size() < nodes) {
    in_link_b_.resize(nodes, 0);
    in_link_ab_.resize(nodes, 0);
  }
  if (++stamp_ == 0) {  // wrapped: every old mark must read as unset
    std::fill(in_link_b_.begin(), in_link_b_.end(), 0);
    std::fill(in_link_ab_.begin(), in_link_ab_.end(), 0);
    stamp_ = 1;
  }
  const std::uint32_t s = stamp_;
  // b's link: its star's other nodes, its faces' opposite edges, and the
  // ghost with (u, g) and (u, v, g) for each boundary face (b, u, v).
  boundary_b_.clear();
  boundary_faces_b_.clear();
  reset_table(edges_b_, 3 * star_b.size());
  for (Index t : star_b) {
    const int sb = c.slot_of(t, b);
    const auto f = c.face_nodes(t, sb);
    for (Index v : f) in_link_b_[static_cast<std::size_t>(v)] = s;
    insert_key(edges_b_, edge_key(f[0], f[1]));
    insert_key(edges_b_, edge_key(f[1], f[2]));
    insert_key(edges_b_, edge_key(f[0], f[2]));
    for (int k = 0; k < 4; ++k) {
      if (k == sb || c.neighbor(t, k) != kNoIndex) continue;
      Index other[2], n = 0;
      for (Index v : c.face_nodes(t, k))
        if (v != b) other[n++] = v;
      in_link_b_[static_cast<std::size_t>(g)] = s;
      boundary_b_.push_back(other[0]);
      boundary_b_.push_back(other[1]);
      boundary_faces_b_.push_back({std::min(other[0], other[1]), std::max(other[0], other[1])});
    }
  }
  // The edge's link: the other two nodes of each tet having a and b and
  // their edge, and the ghost with (u, g) for each boundary face (a, b, u).
  boundary_ab_.clear();
  edges_ab_.clear();
  for (Index t : star_a) {
    if (c.slot_of(t, b) < 0) continue;
    Index other[2], n = 0;
    for (int k = 0; k < 4; ++k) {
      const Index u = c.tet(t)[k];
      if (u != a && u != b) other[n++] = u;
    }
    in_link_ab_[static_cast<std::size_t>(other[0])] = s;
    in_link_ab_[static_cast<std::size_t>(other[1])] = s;
    edges_ab_.push_back(edge_key(other[0], other[1]));
    for (int k = 0; k < 4; ++k) {
      const Index u = c.tet(t)[k];
      if (u == a || u == b || c.neighbor(t, k) != kNoIndex) continue;
      in_link_ab_[static_cast<std::size_t>(g)] = s;
      boundary_ab_.push_back(other[0] == u ? other[1] : other[0]);
    }
  }
  const auto in_b = [&](Index v) { return in_link_b_[static_cast<std::size_t>(v)] == s; };
  const auto in_ab = [&](Index v) { return in_link_ab_[static_cast<std::size_t>(v)] == s; };
  const auto contains = [](const auto& list, const auto& x) { return std::find(list.begin(), list.end(), x) != list.end(); };
  // a's link, walked against those.
  for (Index t : star_a) {
    const int sa = c.slot_of(t, a);
    const auto f = c.face_nodes(t, sa);
    // Vertices common to both links are the edge's.
    for (Index v : f)
      if (in_b(v) && !in_ab(v)) return false;
    // Edges common to both links are the edge's.
    const std::uint64_t e[3] = {edge_key(f[0], f[1]), edge_key(f[1], f[2]), edge_key(f[0], f[2])};
    const Index ends[3][2] = {{f[0], f[1]}, {f[1], f[2]}, {f[0], f[2]}};
    for (int k = 0; k < 3; ++k)
      if (in_b(ends[k][0]) && in_b(ends[k][1]) && has_key(edges_b_, e[k]) && !contains(edges_ab_, e[k])) return false;
    // No triangle in both links: a face f without b, with b across it
    // (then f's nodes are all in b's link: only then is the tet across read).
    const Index n = in_b(f[0]) && in_b(f[1]) && in_b(f[2]) ? c.neighbor(t, sa) : kNoIndex;
    if (n != kNoIndex && c.slot_of(t, b) < 0) {
      const Index* w = c.tet(n);
      for (int k = 0; k < 4; ++k)
        if (w[k] == b) return false;
    }
    for (int k = 0; k < 4; ++k) {
      if (k == sa || c.neighbor(t, k) != kNoIndex) continue;
      // A boundary face (a, u, v): the ghost, (u, g), (v, g) and (u, v, g)
      // in a's link.
      Index other[2], m = 0;
      for (Index v : c.face_nodes(t, k))
        if (v != a) other[m++] = v;
      if (in_b(g) && !in_ab(g)) return false;
      for (Index u : other)
        if (contains(boundary_b_, u) && !contains(boundary_ab_, u)) return false;
      if (contains(boundary_faces_b_, std::array<Index, 2>{std::min(other[0], other[1]), std::max(other[0], other[1])}))
        return false;
    }
  }
  return true;
}

bool tet_link_condition_constrained(const TetComplex& c, const TetCollapse& col, std::span<const Index> kept_star,
                                    bool without_segments) {
  // The constrained surfaces through removed (its face; interfaces
  // included): on each, the 2D condition.
  // Scratch kept between calls (this runs for most candidates).
  thread_local std::vector<Ref> refs;
  thread_local std::vector<Index> apexes, sr, sk;
  thread_local std::vector<std::uint64_t> ek;
  thread_local NodeMarks in_kept_link;
  refs.clear();
  for (Index tri : col.old_triangles) refs.push_back(c.triangles[tri].ref);
  sort_unique(refs);
  const auto contains = [](const auto& list, const auto& x) { return std::find(list.begin(), list.end(), x) != list.end(); };
  for (Ref ref : refs) {
    // The surface link of kept on `ref` (the nodes sharing one of its
    // triangles of that ref, marked, and those triangles' opposite sides),
    // then removed's walked against it: a node in both links must be an
    // apex, and no side may be in both (the answers of the sorted links
    // intersected; a unit test compares the two).
    in_kept_link.clear(static_cast<std::size_t>(c.node_count()));
    ek.clear();
    link_sides(c, kept_star, col.kept, ref, [&](Index a, Index b) {
      in_kept_link.add(a);
      in_kept_link.add(b);
      ek.push_back(edge_key(a, b));
      return true;
    });
    apexes.clear();
    for (Index tri : col.old_triangles) {
      const SurfaceTriangle& s = c.triangles[tri];
      if (s.ref != ref || std::find(s.nodes.begin(), s.nodes.end(), col.kept) == s.nodes.end()) continue;
      for (Index v : s.nodes)
        if (v != col.removed && v != col.kept) apexes.push_back(v);
    }
    // The face's border (its segments) would close the links with a ghost
    // of its own; the nodes common through it are the ends of segments,
    // which the curve check below covers, so only the apexes are allowed.
    const bool joined_only_at_apexes = link_sides(c, col.star, col.removed, ref, [&](Index a, Index b) {
      for (Index v : {a, b})
        if (in_kept_link.has(v) && !contains(apexes, v)) return false;
      return !contains(ek, edge_key(a, b));
    });
    if (!joined_only_at_apexes) return false;
  }

  // The curve through removed: its segment neighbours and kept's share none.
  if (without_segments) return true;
  segment_neighbours(c, col.removed, col.star, sr);
  if (!sr.empty()) {
    segment_neighbours(c, col.kept, kept_star, sk);
    if (!common_within(sr, sk, std::vector<Index>{})) return false;
  }
  return true;
}

bool tri_collapse(const TriComplex& c, Index removed, Index kept, TriCollapse& out) {
  out.removed = removed;
  out.kept = kept;
  out.filling.clear();
  out.old_triangles.clear();
  out.new_segments.clear();
  out.star = c.triangles_around(removed);
  bool has_edge = false;
  for (Index t : out.star) {
    const auto& v = c.tri(t).nodes;
    out.old_triangles.push_back(v);
    if (std::find(v.begin(), v.end(), kept) != v.end()) {
      has_edge = true;
      continue;
    }
    TriComplex::NewTri n;
    for (int k = 0; k < 3; ++k) n.nodes[k] = v[k] == removed ? kept : v[k];
    n.ref = c.tri(t).ref;
    n.origin = c.tri(t).origin;
    out.filling.push_back(n);
  }
  if (!has_edge) return false;
  std::vector<Index> seen;
  for (Index t : out.star)
    for (Index u : c.tri(t).nodes) {
      if (u == removed || u == kept || std::find(seen.begin(), seen.end(), u) != seen.end()) continue;
      seen.push_back(u);
      const Index s = c.segment(removed, u);
      if (s == kNoIndex) continue;
      TriSegment n = c.segments()[s];
      n.nodes = {n.nodes[0] == removed ? kept : n.nodes[0], n.nodes[1] == removed ? kept : n.nodes[1]};
      n.alive = true;
      n.input_index = kNoIndex;
      n.origin = n.nodes;
      n.origin_parameter = {0, 1};
      out.new_segments.push_back(n);
    }
  return true;
}

namespace {

// The link of x in a triangle complex closed by the ghost g over the border
// (sides with one triangle): vertices and edges.
void tri_link(const TriComplex& c, Index x, const std::vector<Index>& star, Index g, std::vector<Index>& vertices,
              std::vector<std::uint64_t>& edges) {
  vertices.clear();
  edges.clear();
  for (Index t : star) {
    const auto& v = c.tri(t).nodes;
    Index other[2], n = 0;
    int sx = 0;
    for (int k = 0; k < 3; ++k) {
      if (v[k] == x) sx = k;
      else other[n++] = v[k];
    }
    vertices.push_back(other[0]);
    vertices.push_back(other[1]);
    edges.push_back(edge_key(other[0], other[1]));
    for (int k = 0; k < 3; ++k) {
      if (k == sx || c.tri(t).neighbours[k] != kNoIndex) continue;
      // Side k (opposite node k) holds x: a border side (x, a).
      const Index a = v[k] == other[0] ? other[1] : other[0];
      vertices.push_back(g);
      edges.push_back(edge_key(a, g));
    }
  }
  sort_unique(vertices);
  sort_unique(edges);
}

}  // namespace

bool tri_link_condition(const TriComplex& c, const TriCollapse& col) {
  const Index g = c.node_count();
  const std::vector<Index> kept_star = c.triangles_around(col.kept);
  std::vector<Index> vr, vk;
  std::vector<std::uint64_t> er, ek;
  tri_link(c, col.removed, col.star, g, vr, er);
  tri_link(c, col.kept, kept_star, g, vk, ek);
  std::vector<Index> edge_vertices;
  for (Index t : col.star) {
    const simplex::TriFace& f = c.tri(t);
    const int k = c.side_of(t, col.removed, col.kept);
    if (k < 0) continue;
    edge_vertices.push_back(f.nodes[k]);
    if (f.neighbours[k] == kNoIndex) edge_vertices.push_back(g);
  }
  sort_unique(edge_vertices);
  if (!common_within(vr, vk, edge_vertices)) return false;
  if (!disjoint(er, ek)) return false;
  // Segments inside the domain (edge elements between faces) are curves of
  // their own: removed's segment neighbours and kept's share none.
  std::vector<Index> sr, sk;
  for (Index v : vr)
    if (v != g && c.segment(col.removed, v) != kNoIndex) sr.push_back(v);
  if (!sr.empty()) {
    for (Index v : vk)
      if (v != g && c.segment(col.kept, v) != kNoIndex) sk.push_back(v);
    if (!common_within(sr, sk, std::vector<Index>{})) return false;
  }
  return true;
}

}  // namespace pam::coarsen
