#include "simplex/tri_complex.h"

#include <algorithm>

#include "core/error.h"
#include "geom/predicates.h"
#include "mesh/compact_nodes.h"

namespace pam::simplex {

namespace {

std::pair<Index, Index> key(Index a, Index b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }

}  // namespace

TriComplex TriComplex::from_mesh(const Mesh& mesh, bool planar) {
  const char* what = "not a valid triangle mesh";
  if (!mesh.block(ElementType::Tetrahedron).empty() || !mesh.block(ElementType::Hexahedron).empty())
    throw_bad_input(what, "", 0, "the mesh has volume elements; a triangle complex is a 2D or surface mesh");
  if (!mesh.block(ElementType::Quadrilateral).empty())
    throw_bad_input(what, "", 0, "the mesh has quadrilaterals; a triangle complex holds triangles only");
  const ElementBlock& tb = mesh.block(ElementType::Triangle);
  if (tb.empty()) throw_bad_input(what, "", 0, "the mesh has no triangles");

  TriComplex c;
  c.planar_ = planar;
  c.coords_ = mesh.coords;
  const Index n_nodes = static_cast<Index>(mesh.node_count());
  c.node_tri_.assign(n_nodes, kNoIndex);
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const Index* v = tb.element(e);
    for (int k = 0; k < 3; ++k)
      if (v[k] < 0 || v[k] >= n_nodes)
        throw_bad_input(what, "", 0, "triangle " + std::to_string(e + 1) + " has a node index out of range");
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      throw_bad_input(what, "", 0, "triangle " + std::to_string(e + 1) + " repeats a node");
    if (planar && orient2d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])) != Sign::Positive)
      throw_bad_input(what, "", 0,
                      "triangle " + std::to_string(e + 1) + " is inverted or flat (editing needs a valid mesh: smooth or untangle it first)");
    const Index t = c.append({v[0], v[1], v[2]}, tb.refs[e], static_cast<Index>(e));
    c.tris_[t].input_index = static_cast<Index>(e);
  }
  c.input_count_ = c.slots();
  c.created_.clear();

  // Side uses, sorted by node pair: pairs with two uses are linked; one use
  // is the boundary, three or more a non-manifold edge.
  struct Use {
    std::pair<Index, Index> key;
    Index tri;
    int side;
  };
  std::vector<Use> uses;
  uses.reserve(3 * tb.size());
  for (Index t = 0; t < c.slots(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto s = c.side(t, k);
      uses.push_back({key(s[0], s[1]), t, k});
    }
  std::sort(uses.begin(), uses.end(), [](const Use& a, const Use& b) {
    return a.key != b.key ? a.key < b.key : a.tri != b.tri ? a.tri < b.tri : a.side < b.side;
  });

  // Constraints from edge elements first (they carry refs), then derived ones.
  const ElementBlock& eb = mesh.block(ElementType::Edge);
  std::vector<bool> edge_is_ridge(eb.size(), false);
  for (Index r : mesh.ridges)
    if (r >= 0 && static_cast<std::size_t>(r) < eb.size()) edge_is_ridge[r] = true;
  for (std::size_t e = 0; e < eb.size(); ++e) {
    const Index* v = eb.element(e);
    const auto k = key(v[0], v[1]);
    const auto it = std::lower_bound(uses.begin(), uses.end(), k,
                                     [](const Use& u, const std::pair<Index, Index>& q) { return u.key < q; });
    if (it == uses.end() || it->key != k)
      throw_bad_input(what, "", 0, "edge " + std::to_string(e + 1) + " is no side of any triangle");
    if (c.segment_of_.count(k)) continue;  // a repeated edge element adds nothing
    TriSegment s;
    s.nodes = {v[0], v[1]};
    s.ref = eb.refs[e];
    s.emitted = true;
    s.ridge = edge_is_ridge[e];
    s.input_index = static_cast<Index>(e);
    s.origin = {v[0], v[1]};
    c.segment_of_[k] = static_cast<Index>(c.segments_.size());
    c.segments_.push_back(s);
  }
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const std::size_t count = j - i;
    if (count == 2) {
      c.tris_[uses[i].tri].neighbours[uses[i].side] = uses[i + 1].tri;
      c.tris_[uses[i + 1].tri].neighbours[uses[i + 1].side] = uses[i].tri;
    }
    const bool derived = count != 2 || c.tris_[uses[i].tri].ref != c.tris_[uses[i + 1].tri].ref;
    if (derived && !c.segment_of_.count(uses[i].key)) {
      TriSegment s;
      s.nodes = {uses[i].key.first, uses[i].key.second};
      s.origin = s.nodes;
      c.segment_of_[uses[i].key] = static_cast<Index>(c.segments_.size());
      c.segments_.push_back(s);
    }
    if (count > 2) c.segments_[c.segment_of_[uses[i].key]].manifold = false;
    i = j;
  }
  return c;
}

Index TriComplex::add_node(const Vec3& p) {
  coords_.insert(coords_.end(), p.begin(), p.end());
  node_tri_.push_back(kNoIndex);
  if (!node_dead_.empty()) node_dead_.push_back(0);
  return node_count() - 1;
}

void TriComplex::pop_node() {
  if (node_count() == 0 || node_tri_.back() != kNoIndex) throw_internal("triangle complex: removing a node in use");
  coords_.resize(coords_.size() - 3);
  node_tri_.pop_back();
  if (!node_dead_.empty()) node_dead_.pop_back();
}

int TriComplex::side_of(Index t, Index a, Index b) const {
  for (int k = 0; k < 3; ++k) {
    const auto s = side(t, k);
    if ((s[0] == a && s[1] == b) || (s[0] == b && s[1] == a)) return k;
  }
  return -1;
}

std::vector<Index> TriComplex::triangles_around(Index n) const {
  std::vector<Index> out;
  const Index start = node_tri_[n];
  if (start == kNoIndex || !tris_[start].alive) {
    for (Index t = 0; t < slots(); ++t)
      if (tris_[t].alive && std::find(tris_[t].nodes.begin(), tris_[t].nodes.end(), n) != tris_[t].nodes.end())
        out.push_back(t);
    return out;
  }
  std::vector<Index> stack{start};
  out.push_back(start);
  while (!stack.empty()) {
    const Index t = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      if (tris_[t].nodes[k] == n) continue;  // the side opposite n does not touch it
      const Index u = tris_[t].neighbours[k];
      if (u == kNoIndex || std::find(out.begin(), out.end(), u) != out.end()) continue;
      out.push_back(u);
      stack.push_back(u);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Index> TriComplex::triangles_on(Index a, Index b) const {
  std::vector<Index> out;
  const Index s = segment(a, b);
  if (s != kNoIndex && !segments_[s].manifold) {
    // No neighbour links across a non-manifold side: search (such sides are few).
    for (Index t = 0; t < slots(); ++t)
      if (tris_[t].alive && side_of(t, a, b) >= 0) out.push_back(t);
    return out;
  }
  for (Index t : triangles_around(a))
    if (side_of(t, a, b) >= 0) out.push_back(t);
  return out;
}

Index TriComplex::segment(Index a, Index b) const {
  const auto it = segment_of_.find(key(a, b));
  return it == segment_of_.end() ? kNoIndex : it->second;
}

Index TriComplex::append(const std::array<Index, 3>& nodes, Ref ref, Index origin) {
  TriFace f;
  f.nodes = nodes;
  f.ref = ref;
  f.origin = origin;
  tris_.push_back(f);
  const Index t = slots() - 1;
  for (Index n : nodes) node_tri_[n] = t;
  created_.push_back(t);
  return t;
}

void TriComplex::link(Index t, int k, Index u) {
  tris_[t].neighbours[k] = u;
  if (u == kNoIndex) return;
  const auto s = side(t, k);
  const int j = side_of(u, s[0], s[1]);
  if (j < 0) throw_internal("triangle complex: linking triangles that share no side");
  tris_[u].neighbours[j] = t;
}

void TriComplex::kill(Index t) { tris_[t].alive = false; }

std::array<Index, 2> TriComplex::flip(Index t, int k) {
  const Index u = tris_[t].neighbours[k];
  if (u == kNoIndex || constrained(t, k)) throw_internal("triangle complex: flipping a boundary or constrained side");
  const Index c = tris_[t].nodes[k];
  const auto [p, q] = side(t, k);
  const int j = side_of(u, p, q);
  const Index d = tris_[u].nodes[j];
  // Outer neighbours before the old triangles die.
  const Index n_cp = tris_[t].neighbours[side_of(t, c, p)];
  const Index n_qc = tris_[t].neighbours[side_of(t, q, c)];
  const Index n_pd = tris_[u].neighbours[side_of(u, p, d)];
  const Index n_dq = tris_[u].neighbours[side_of(u, d, q)];
  const Ref ref = tris_[t].ref;
  const Index origin = tris_[t].origin;
  kill(t);
  kill(u);
  // (c, p, d) and (c, d, q): the new side is c-d.
  const Index a = append({c, p, d}, ref, origin);
  const Index b = append({c, d, q}, ref, origin);
  link(a, 0, n_pd);  // side 0 of (c,p,d) is p-d
  link(a, 1, b);     // side 1 is d-c
  link(a, 2, n_cp);  // side 2 is c-p
  link(b, 0, n_dq);  // d-q
  link(b, 1, n_qc);  // q-c
  return {a, b};
}

std::array<Index, 3> TriComplex::split_triangle(Index t, Index p) {
  const auto v = tris_[t].nodes;
  const auto nb = tris_[t].neighbours;
  const Ref ref = tris_[t].ref;
  const Index origin = tris_[t].origin;
  kill(t);
  // Child k replaces node k by p and keeps side k.
  std::array<Index, 3> child{};
  for (int k = 0; k < 3; ++k) {
    std::array<Index, 3> w = v;
    w[k] = p;
    child[k] = append(w, ref, origin);
  }
  for (int k = 0; k < 3; ++k) {
    link(child[k], k, nb[k]);
    // Side k+1 of child k runs from node k+2 to p, which child k+1 also has.
    link(child[k], (k + 1) % 3, child[(k + 1) % 3]);
  }
  return child;
}

std::vector<Index> TriComplex::split_side(Index t, int k, Index p, double parameter) {
  const auto [a, b] = side(t, k);
  const Index u = tris_[t].neighbours[k];
  const Index seg = segment(a, b);

  // Replaces the triangle s having side (x, y) opposite node z by two:
  // triangle (z, x, p): side 0 = x-p, side 1 = p-z, side 2 = z-x.
  // triangle (z, p, y): side 0 = p-y, side 1 = y-z, side 2 = z-p.
  auto halve = [&](Index s, int side_k) {
    if (side_k < 0) throw_internal("triangle complex: splitting a side the triangle does not have");
    const Index z = tris_[s].nodes[side_k];
    const auto [x, y] = side(s, side_k);
    const int zx = side_of(s, z, x), yz = side_of(s, y, z);
    if (zx < 0 || yz < 0) throw_internal("triangle complex: a triangle without its own sides");
    const Index n_zx = tris_[s].neighbours[zx];
    const Index n_yz = tris_[s].neighbours[yz];
    const Ref ref = tris_[s].ref;
    const Index origin = tris_[s].origin;
    kill(s);
    const Index first = append({z, x, p}, ref, origin);
    const Index second = append({z, p, y}, ref, origin);
    link(first, 2, n_zx);
    link(second, 1, n_yz);
    link(first, 1, second);
    return std::array<Index, 4>{first, second, x, y};
  };

  std::vector<Index> out;
  const bool manifold = seg == kNoIndex || segments_[seg].manifold;
  std::vector<Index> others;
  if (!manifold)
    for (Index s : triangles_on(a, b))
      if (s != t) others.push_back(s);
  const auto mine = halve(t, k);
  out.push_back(mine[0]);
  out.push_back(mine[1]);
  if (!manifold) {
    // Sides across a non-manifold segment have no neighbour links to keep.
    for (Index s : others) {
      const auto theirs = halve(s, side_of(s, a, b));
      out.push_back(theirs[0]);
      out.push_back(theirs[1]);
    }
  } else if (u != kNoIndex) {
    const int j = side_of(u, a, b);
    const auto theirs = halve(u, j);
    out.push_back(theirs[0]);
    out.push_back(theirs[1]);
    // Link the halves that share x-p / p-y sides (side 0 of each). u has
    // the side reversed when both face the same way, but across a model
    // edge two faces' triangles need not (gmsh orients each surface on its
    // own): matched in one direction only, the dodecahedron's refinement
    // left half of every split face edge without its neighbour, a hanging
    // node (docs/refine_triangles.md).
    for (int i = 0; i < 2; ++i)
      for (int m = 0; m < 2; ++m) {
        const auto si = side(mine[i], 0);
        const auto sm = side(theirs[m], 0);
        if ((si[0] == sm[1] && si[1] == sm[0]) || (si[0] == sm[0] && si[1] == sm[1])) {
          tris_[mine[i]].neighbours[0] = theirs[m];
          tris_[theirs[m]].neighbours[0] = mine[i];
        }
      }
  }
  if (seg != kNoIndex) {
    TriSegment old = segments_[seg];
    segments_[seg].alive = false;
    segment_of_.erase(key(a, b));
    const double ta = old.nodes[0] == a ? old.origin_parameter[0] : old.origin_parameter[1];
    const double tb = old.nodes[0] == a ? old.origin_parameter[1] : old.origin_parameter[0];
    for (int half = 0; half < 2; ++half) {
      TriSegment s = old;
      s.alive = true;
      s.input_index = kNoIndex;
      s.nodes = half == 0 ? std::array<Index, 2>{a, p} : std::array<Index, 2>{p, b};
      s.origin_parameter = half == 0 ? std::array<double, 2>{ta, parameter} : std::array<double, 2>{parameter, tb};
      segment_of_[key(s.nodes[0], s.nodes[1])] = static_cast<Index>(segments_.size());
      segments_.push_back(s);
    }
  }
  return out;
}

bool TriComplex::remove_node(Index v, std::span<const NewTri> filling, std::span<const TriSegment> new_segments) {
  if (v < 0 || v >= node_count() || !node_alive(v) || node_tri_[v] == kNoIndex) return false;
  const std::vector<Index> old = triangles_around(v);
  if (old.empty()) return false;
  // The rim: sides of the old triangles away from v, with what lies across.
  struct RimSide {
    std::pair<Index, Index> key;
    Index across;
    bool used = false;
  };
  std::vector<RimSide> rim;
  std::vector<Index> segments_at_v;
  for (Index t : old)
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = side(t, k);
      if (a == v || b == v) {
        const Index u = a == v ? b : a;
        const Index seg = segment(v, u);
        if (seg != kNoIndex) {
          if (!segments_[seg].manifold) return false;
          if (std::find(segments_at_v.begin(), segments_at_v.end(), seg) == segments_at_v.end())
            segments_at_v.push_back(seg);
        }
        continue;
      }
      const Index across = tris_[t].neighbours[k];
      if (across != kNoIndex && std::find(old.begin(), old.end(), across) != old.end()) return false;
      rim.push_back({key(a, b), across});
    }
  // Every side of a new triangle is shared with another new one or is a rim side.
  struct Link {
    std::size_t tri;
    int side;
    std::size_t other_tri;  // filling.size(): across the rim
    int other_side;
    Index across;
  };
  std::vector<Link> links;
  for (std::size_t i = 0; i < filling.size(); ++i) {
    const auto& f = filling[i].nodes;
    if (std::find(f.begin(), f.end(), v) != f.end()) return false;
    for (int k = 0; k < 3; ++k) {
      const auto sk = key(f[(k + 1) % 3], f[(k + 2) % 3]);
      std::size_t matches = 0;
      for (std::size_t j = 0; j < filling.size(); ++j)
        for (int m = 0; m < 3 && j != i; ++m)
          if (key(filling[j].nodes[(m + 1) % 3], filling[j].nodes[(m + 2) % 3]) == sk) {
            ++matches;
            links.push_back({i, k, j, m, kNoIndex});
          }
      if (matches > 1) return false;
      if (matches == 1) continue;
      auto r = std::find_if(rim.begin(), rim.end(), [&](const RimSide& s) { return s.key == sk && !s.used; });
      if (r == rim.end()) {
        // A side of the border that moved (an edge collapse on it): one of
        // the new segments, with nothing across.
        const bool border = std::any_of(new_segments.begin(), new_segments.end(),
                                        [&](const TriSegment& s) { return key(s.nodes[0], s.nodes[1]) == sk; });
        if (!border) return false;
        links.push_back({i, k, filling.size(), 0, kNoIndex});
        continue;
      }
      r->used = true;
      links.push_back({i, k, filling.size(), 0, r->across});
    }
  }
  for (const RimSide& r : rim)
    if (!r.used) return false;

  for (Index t : old) kill(t);
  const Index first = slots();
  for (const NewTri& f : filling) append(f.nodes, f.ref, f.origin);
  for (const Link& l : links) {
    const Index t = first + static_cast<Index>(l.tri);
    if (l.other_tri < filling.size()) {
      tris_[t].neighbours[l.side] = first + static_cast<Index>(l.other_tri);
    } else {
      tris_[t].neighbours[l.side] = l.across;
      if (l.across != kNoIndex) {
        const auto s = side(t, l.side);
        const int j = side_of(l.across, s[0], s[1]);
        if (j < 0) throw_internal("triangle complex: a rim side lost its neighbour");
        tris_[l.across].neighbours[j] = t;
      }
    }
  }
  for (Index seg : segments_at_v) {
    segments_[seg].alive = false;
    segment_of_.erase(key(segments_[seg].nodes[0], segments_[seg].nodes[1]));
  }
  for (const TriSegment& seg : new_segments) {
    segment_of_[key(seg.nodes[0], seg.nodes[1])] = static_cast<Index>(segments_.size());
    segments_.push_back(seg);
  }
  if (node_dead_.empty()) node_dead_.assign(static_cast<std::size_t>(node_count()), 0);
  node_dead_[static_cast<std::size_t>(v)] = 1;
  node_tri_[v] = kNoIndex;
  ++removed_nodes_;
  return true;
}

std::vector<Index> TriComplex::emitted_segments() const {
  std::vector<Index> order;
  for (Index s = 0; s < static_cast<Index>(segments_.size()); ++s)
    if (segments_[s].alive && segments_[s].emitted && segments_[s].input_index != kNoIndex) order.push_back(s);
  std::sort(order.begin(), order.end(),
            [&](Index x, Index y) { return segments_[x].input_index < segments_[y].input_index; });
  for (Index s = 0; s < static_cast<Index>(segments_.size()); ++s)
    if (segments_[s].alive && segments_[s].emitted && segments_[s].input_index == kNoIndex) order.push_back(s);
  return order;
}

std::vector<Index> TriComplex::output_element_sources(const Mesh& input) const {
  // The order mesh_in_complex_ids writes (from_mesh takes no other blocks
  // but points): edges, then triangles.
  std::vector<Index> source;
  const Index edges = static_cast<Index>(input.cell_offset(ElementType::Edge));
  const Index triangles = static_cast<Index>(input.cell_offset(ElementType::Triangle));
  for (Index s : emitted_segments()) {
    const Index i = segments_[s].input_index;
    source.push_back(i != kNoIndex ? edges + i : kNoIndex);
  }
  for (const TriFace& f : tris_)
    if (f.alive) source.push_back(f.input_index != kNoIndex ? triangles + f.input_index : kNoIndex);
  return source;
}

Mesh TriComplex::to_mesh(const Mesh& input, std::vector<Index>* element_source, std::vector<Index>* old_to_new) const {
  if (element_source) *element_source = output_element_sources(input);
  if (has_removed_nodes()) {
    std::vector<std::uint8_t> keep(static_cast<std::size_t>(node_count()));
    for (Index n = 0; n < node_count(); ++n) keep[static_cast<std::size_t>(n)] = node_alive(n) ? 1 : 0;
    const std::vector<Index> ids = compacted_node_ids(keep);
    if (old_to_new) *old_to_new = ids;
    return compact_nodes(mesh_in_complex_ids(input), ids);
  }
  if (old_to_new) {
    old_to_new->resize(static_cast<std::size_t>(node_count()));
    for (Index n = 0; n < node_count(); ++n) (*old_to_new)[static_cast<std::size_t>(n)] = n;
  }
  return mesh_in_complex_ids(input);
}

Mesh TriComplex::mesh_in_complex_ids(const Mesh& input) const {
  Mesh m = input;
  m.coords = coords_;
  m.node_refs.resize(node_count(), 0);
  for (DataArray& a : m.point_data) a.values.resize(static_cast<std::size_t>(node_count()) * a.components, 0.0);
  m.cell_data.clear();
  ElementBlock& tb = m.block(ElementType::Triangle);
  tb.clear();
  for (const TriFace& f : tris_)
    if (f.alive) tb.add(f.nodes.data(), f.ref);
  ElementBlock& eb = m.block(ElementType::Edge);
  eb.clear();
  m.ridges.clear();
  // Survivors of the input edge block first (in their order), then new pieces.
  for (Index s : emitted_segments()) {
    if (segments_[s].ridge) m.ridges.push_back(static_cast<Index>(eb.size()));
    eb.add(segments_[s].nodes.data(), segments_[s].ref);
  }
  return m;
}

}  // namespace pam::simplex
