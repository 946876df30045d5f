#include "remesh/region.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

namespace pam::remesh {

namespace {

using Edge = std::pair<Index, Index>;

Edge edge_of(Index a, Index b) { return a < b ? Edge{a, b} : Edge{b, a}; }

// The parts of the region and their surfaces.
std::vector<RegionPart> region_parts(const TetFaces& faces, const Mesh& mesh, const std::vector<std::uint8_t>& in_region) {
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  std::vector<Index> part_of(tets.size(), kNoIndex);
  std::vector<RegionPart> parts;
  std::vector<Index> stack;
  for (std::size_t t0 = 0; t0 < tets.size(); ++t0) {
    if (!in_region[t0] || part_of[t0] != kNoIndex) continue;
    const Index p = static_cast<Index>(parts.size());
    RegionPart part;
    part.ref = tets.refs[t0];
    part_of[t0] = p;
    stack.assign(1, static_cast<Index>(t0));
    while (!stack.empty()) {
      const Index t = stack.back();
      stack.pop_back();
      part.tets.push_back(t);
      for (int k = 0; k < 4; ++k) {
        const Index nb = faces.across(t, k);
        if (nb == kNoIndex || faces.is_wall(t, k) || !in_region[static_cast<std::size_t>(nb)]) continue;
        if (part_of[static_cast<std::size_t>(nb)] != kNoIndex) continue;
        part_of[static_cast<std::size_t>(nb)] = p;
        stack.push_back(nb);
      }
    }
    std::sort(part.tets.begin(), part.tets.end());
    parts.push_back(std::move(part));
  }
  for (std::size_t p = 0; p < parts.size(); ++p) {
    RegionPart& part = parts[p];
    for (Index t : part.tets) {
      for (int k = 0; k < 4; ++k) {
        const Index nb = faces.across(t, k);
        const auto face = tet_face(tets.element(static_cast<std::size_t>(t)), k);
        if (nb != kNoIndex && part_of[static_cast<std::size_t>(nb)] == static_cast<Index>(p)) {
          // A wall inside the part: listed once, from its lower tet.
          if (faces.is_wall(t, k) && t < nb) part.embedded.push_back(face);
          continue;
        }
        part.surface.push_back(face);
      }
    }
  }
  return parts;
}

// The edges of `surface` used other than twice, and its nodes whose
// triangles do not make one fan.
void pinches(const std::vector<std::array<Index, 3>>& surface, std::vector<Edge>& bad_edges, std::vector<Index>& bad_nodes) {
  std::vector<Edge> edges;
  edges.reserve(3 * surface.size());
  for (const auto& f : surface)
    for (int i = 0; i < 3; ++i) edges.push_back(edge_of(f[i], f[(i + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) bad_edges.push_back(edges[i]);
    i = j;
  }
  // Per node, its link: the opposite edge of each triangle at it. One fan
  // is one connected link.
  struct Corner {
    Index node, a, b;
  };
  std::vector<Corner> corners;
  corners.reserve(3 * surface.size());
  for (const auto& f : surface)
    for (int i = 0; i < 3; ++i) corners.push_back({f[i], f[(i + 1) % 3], f[(i + 2) % 3]});
  std::sort(corners.begin(), corners.end(), [](const Corner& x, const Corner& y) {
    return x.node != y.node ? x.node < y.node : (x.a != y.a ? x.a < y.a : x.b < y.b);
  });
  std::vector<Index> link, root;
  for (std::size_t i = 0; i < corners.size();) {
    std::size_t j = i;
    while (j < corners.size() && corners[j].node == corners[i].node) ++j;
    link.clear();
    for (std::size_t c = i; c < j; ++c) {
      link.push_back(corners[c].a);
      link.push_back(corners[c].b);
    }
    std::sort(link.begin(), link.end());
    link.erase(std::unique(link.begin(), link.end()), link.end());
    root.resize(link.size());
    std::iota(root.begin(), root.end(), Index{0});
    const auto find = [&root](Index x) {
      while (root[static_cast<std::size_t>(x)] != x) x = root[static_cast<std::size_t>(x)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(x)])];
      return x;
    };
    const auto position = [&link](Index v) {
      return static_cast<Index>(std::lower_bound(link.begin(), link.end(), v) - link.begin());
    };
    std::size_t components = link.size();
    for (std::size_t c = i; c < j; ++c) {
      const Index x = find(position(corners[c].a)), y = find(position(corners[c].b));
      if (x != y) {
        root[static_cast<std::size_t>(x)] = y;
        --components;
      }
    }
    if (components != 1) bad_nodes.push_back(corners[i].node);
    i = j;
  }
}

// Adds every component of kept tets (connected through faces) that has no
// face on the domain boundary: the region surrounds it, and TetGen would
// fill it as part of the hole (a hole point is what it needs to leave one).
std::int64_t absorb_enclosed(const TetFaces& faces, std::vector<std::uint8_t>& in_region) {
  const std::size_t n = in_region.size();
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<Index> component, work;
  std::int64_t added = 0;
  for (std::size_t start = 0; start < n; ++start) {
    if (in_region[start] || seen[start]) continue;
    component.clear();
    work.assign(1, static_cast<Index>(start));
    seen[start] = 1;
    bool open = false;
    while (!work.empty()) {
      const Index t = work.back();
      work.pop_back();
      component.push_back(t);
      for (int k = 0; k < 4; ++k) {
        const Index u = faces.across(t, k);
        if (u == kNoIndex) {
          open = true;
          continue;
        }
        if (in_region[static_cast<std::size_t>(u)] || seen[static_cast<std::size_t>(u)]) continue;
        seen[static_cast<std::size_t>(u)] = 1;
        work.push_back(u);
      }
    }
    if (open) continue;
    for (Index t : component) in_region[static_cast<std::size_t>(t)] = 1;
    added += static_cast<std::int64_t>(component.size());
  }
  return added;
}

}  // namespace

std::int64_t Region::tets() const {
  return std::count(in_region.begin(), in_region.end(), std::uint8_t{1});
}

void add_node_rings(const TetFaces& faces, const Mesh& mesh, std::vector<std::uint8_t>& in_region, int rings) {
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  std::vector<std::uint8_t> node_in(mesh.node_count());
  for (int r = 0; r < rings; ++r) {
    std::fill(node_in.begin(), node_in.end(), std::uint8_t{0});
    for (std::size_t t = 0; t < tets.size(); ++t)
      if (in_region[t])
        for (int k = 0; k < 4; ++k) node_in[static_cast<std::size_t>(tets.element(t)[k])] = 1;
    for (std::size_t v = 0; v < node_in.size(); ++v)
      if (node_in[v])
        for (Index i = faces.node_tet_offsets[v]; i < faces.node_tet_offsets[v + 1]; ++i)
          in_region[static_cast<std::size_t>(faces.node_tets[static_cast<std::size_t>(i)])] = 1;
  }
}

Region manifold_region(const TetFaces& faces, const Mesh& mesh, std::vector<std::uint8_t> in_region) {
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  Region region;
  std::vector<Edge> bad_edges;
  std::vector<Index> bad_nodes;
  while (true) {
    region.enclosed_tets += absorb_enclosed(faces, in_region);
    region.parts = region_parts(faces, mesh, in_region);
    bad_edges.clear();
    bad_nodes.clear();
    // The parts of one volume together: two of them touching at a node or
    // an edge (not through a face, or they would be one) pinch there too,
    // and each alone would be a sliver of a hole, too thin to mesh well.
    std::map<Ref, std::vector<std::array<Index, 3>>> surface_of;
    for (const RegionPart& p : region.parts) {
      auto& s = surface_of[p.ref];
      s.insert(s.end(), p.surface.begin(), p.surface.end());
    }
    for (const auto& entry : surface_of) pinches(entry.second, bad_edges, bad_nodes);
    if (bad_edges.empty() && bad_nodes.empty()) break;
    region.pinched_edges += static_cast<std::int64_t>(bad_edges.size());
    region.pinched_vertices += static_cast<std::int64_t>(bad_nodes.size());
    // Every tet at a pinched node or edge joins: the pinch moves inside.
    // Where they all are in already, the mesh itself is pinched there (it
    // is no manifold): the fill is left to say whether it can take it.
    const std::int64_t before = std::count(in_region.begin(), in_region.end(), std::uint8_t{1});
    for (Index v : bad_nodes)
      for (Index i = faces.node_tet_offsets[static_cast<std::size_t>(v)]; i < faces.node_tet_offsets[static_cast<std::size_t>(v) + 1]; ++i)
        in_region[static_cast<std::size_t>(faces.node_tets[static_cast<std::size_t>(i)])] = 1;
    for (const Edge& e : bad_edges) {
      for (Index i = faces.node_tet_offsets[static_cast<std::size_t>(e.first)]; i < faces.node_tet_offsets[static_cast<std::size_t>(e.first) + 1]; ++i) {
        const Index t = faces.node_tets[static_cast<std::size_t>(i)];
        const Index* v = tets.element(static_cast<std::size_t>(t));
        if (std::find(v, v + 4, e.second) != v + 4) in_region[static_cast<std::size_t>(t)] = 1;
      }
    }
    if (std::count(in_region.begin(), in_region.end(), std::uint8_t{1}) == before) break;
  }
  region.in_region = std::move(in_region);
  return region;
}

}  // namespace pam::remesh
