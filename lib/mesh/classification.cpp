#include "mesh/classification.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>

#include "core/error.h"
#include "mesh/topology.h"

namespace pam {

namespace {

constexpr Ref kNoRef = std::numeric_limits<Ref>::max();

// The curve network the vertices are derived from: two nodes per edge and a
// group per edge (the file's ref, or the signature of a derived edge).
struct EdgeGraph {
  std::vector<Index> nodes;
  std::vector<Ref> groups;
  Index size() const { return static_cast<Index>(groups.size()); }
};

Index find_root(std::vector<Index>& parent, Index i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

void unite(std::vector<Index>& parent, Index a, Index b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  // The lower index stays the root, so roots do not depend on call order.
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

struct Vec3 {
  double x, y, z;
};
Vec3 sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Area-weighted normal of a triangle, or a quad's diagonal cross product.
Vec3 element_normal(const Mesh& mesh, ElementType t, const Index* v) {
  if (t == ElementType::Triangle) return cross(sub(mesh.point(v[1]), mesh.point(v[0])), sub(mesh.point(v[2]), mesh.point(v[0])));
  return cross(sub(mesh.point(v[2]), mesh.point(v[0])), sub(mesh.point(v[3]), mesh.point(v[1])));
}

// Angle in degrees between the normals of the two surface elements beside
// side f, with the second normal flipped when the two elements run the side
// the same way (inconsistently oriented neighbours).
double normal_angle(const Mesh& mesh, const ElementSet& surface, const Faces& sides, Index f) {
  const Index o = sides.faces2elems.offsets[f];
  const Index e0 = sides.faces2elems.values[o], e1 = sides.faces2elems.values[o + 1];
  const auto& s1 = local_side(surface.type(e1), sides.faces2elem_sides[o + 1]);
  const Index* v1 = surface.nodes(e1);
  const bool same_direction = v1[s1[0]] == sides.nodes(f)[0];
  const Vec3 n0 = element_normal(mesh, surface.type(e0), surface.nodes(e0));
  Vec3 n1 = element_normal(mesh, surface.type(e1), v1);
  if (same_direction) n1 = {-n1.x, -n1.y, -n1.z};
  const double dot = n0.x * n1.x + n0.y * n1.y + n0.z * n1.z;
  const Vec3 c = cross(n0, n1);
  const double sine = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
  return std::atan2(sine, dot) * 180.0 / std::numbers::pi;
}

// Model edges from the surface elements: sides where refs differ, borders,
// branches, and (optionally) ridges. Groups are signature ids: sides with
// the same element count (1, 2, 3+) and the same set of refs beside them.
EdgeGraph derived_edges(const Mesh& mesh, const ClassificationOptions& options) {
  EdgeGraph g;
  const ElementSet surface = surface_elements(mesh);
  if (surface.empty()) return g;
  const Faces sides = unique_faces(surface, static_cast<Index>(mesh.node_count()));
  const bool ridges = options.ridge_angle_degrees > 0 && mesh.dimension == 3;

  std::vector<std::vector<Ref>> signatures;
  std::vector<Ref> refs;
  for (Index f = 0; f < sides.size(); ++f) {
    refs.clear();
    for (Index e : sides.faces2elems.row(f)) refs.push_back(surface.ref(e));
    std::sort(refs.begin(), refs.end());
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    const Index uses = sides.faces2elems.row_size(f);
    const bool feature = uses != 2 || refs.size() > 1 ||
                         (ridges && normal_angle(mesh, surface, sides, f) > options.ridge_angle_degrees);
    if (!feature) continue;
    std::vector<Ref> signature{std::min<Ref>(uses, 3)};
    signature.insert(signature.end(), refs.begin(), refs.end());
    signatures.push_back(std::move(signature));
    g.nodes.push_back(sides.nodes(f)[0]);
    g.nodes.push_back(sides.nodes(f)[1]);
  }
  std::vector<std::vector<Ref>> distinct = signatures;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  for (const auto& s : signatures)
    g.groups.push_back(static_cast<Ref>(std::lower_bound(distinct.begin(), distinct.end(), s) - distinct.begin()));
  return g;
}

// Lowest two distinct refs seen per node, for one entity dimension.
struct LowestRefs {
  std::vector<Ref> first, second;
  explicit LowestRefs(std::size_t n) : first(n, kNoRef), second(n, kNoRef) {}
  void add(Index v, Ref r) {
    if (r == first[v] || r == second[v]) return;
    if (r < first[v]) {
      second[v] = first[v];
      first[v] = r;
    } else if (r < second[v]) {
      second[v] = r;
    }
  }
};

void add_block(LowestRefs& lowest, const ElementBlock& b) {
  for (std::size_t e = 0; e < b.size(); ++e)
    for (int k = 0; k < b.stride(); ++k) lowest.add(b.element(e)[k], b.refs[e]);
}

}  // namespace

Classification node_classification(const Mesh& mesh, const ClassificationOptions& options) {
  const Index n = static_cast<Index>(mesh.node_count());
  // Bad indices are bad input; nodes2elements names the element.
  nodes2elements(ElementSet(mesh, {ElementType::Edge, ElementType::Triangle, ElementType::Quadrilateral,
                                   ElementType::Tetrahedron, ElementType::Hexahedron}),
                 n);
  for (Index c : mesh.corners)
    if (c < 0 || c >= n)
      throw_bad_input("bad mesh", "", 0,
                      "corner node index " + std::to_string(c) + " outside [0, " + std::to_string(n) + ")");

  Classification out;
  const ElementBlock& file_edges = mesh.block(ElementType::Edge);
  EdgeGraph graph;
  if (!file_edges.empty()) {
    graph.nodes = file_edges.nodes;
    graph.groups = file_edges.refs;
  } else {
    graph = derived_edges(mesh, options);
    out.edges_derived = true;
  }

  // Model vertices: the file's, then every node the curve network needs.
  std::vector<char> is_corner(static_cast<std::size_t>(n), 0), is_file_corner(static_cast<std::size_t>(n), 0);
  for (Index c : mesh.corners) is_corner[c] = is_file_corner[c] = 1;
  const Csr n2edges = invert_adjacency(graph.nodes, 2, n);
  for (Index v = 0; v < n; ++v) {
    const auto around = n2edges.row(v);
    if (around.empty()) continue;
    const bool one_group = std::all_of(around.begin(), around.end(),
                                       [&](Index e) { return graph.groups[e] == graph.groups[around[0]]; });
    if (around.size() != 2 || !one_group) is_corner[v] = 1;
  }
  // Chains: edges joined through nodes that are not vertices. A chain with
  // no vertex at all is a closed edge; its lowest node becomes one.
  std::vector<Index> parent(static_cast<std::size_t>(graph.size()));
  std::iota(parent.begin(), parent.end(), 0);
  for (Index v = 0; v < n; ++v)
    if (!is_corner[v] && n2edges.row_size(v) == 2) unite(parent, n2edges.row(v)[0], n2edges.row(v)[1]);
  std::vector<Index> chain_lowest(static_cast<std::size_t>(graph.size()), n);
  std::vector<char> chain_has_corner(static_cast<std::size_t>(graph.size()), 0);
  for (Index e = 0; e < graph.size(); ++e) {
    const Index r = find_root(parent, e);
    for (int j = 0; j < 2; ++j) {
      const Index v = graph.nodes[2 * static_cast<std::size_t>(e) + j];
      chain_lowest[r] = std::min(chain_lowest[r], v);
      if (is_corner[v]) chain_has_corner[r] = 1;
    }
  }
  for (Index e = 0; e < graph.size(); ++e)
    if (find_root(parent, e) == e && !chain_has_corner[e]) {
      is_corner[chain_lowest[e]] = 1;
      out.loop_corners.push_back(chain_lowest[e]);
    }
  std::sort(out.loop_corners.begin(), out.loop_corners.end());

  Ref next_vertex_id = 1;
  for (Index c : mesh.corners) next_vertex_id = std::max(next_vertex_id, mesh.node_refs[c] + 1);
  for (Index v = 0; v < n; ++v)
    if (is_corner[v] && !is_file_corner[v]) {
      out.derived_corners.push_back(v);
      out.derived_corner_ids.push_back(next_vertex_id++);
    }

  // Derived edges: one model edge per chain, numbered by first edge.
  if (out.edges_derived) {
    std::vector<Ref> chain_ids(static_cast<std::size_t>(graph.size()), 0);
    Ref next_edge_id = 1;
    for (Index e = 0; e < graph.size(); ++e) {
      const Index r = find_root(parent, e);
      if (chain_ids[r] == 0) chain_ids[r] = next_edge_id++;
      out.derived_edges.add(graph.nodes.data() + 2 * static_cast<std::size_t>(e), chain_ids[r]);
    }
  }

  // Lowest entity per node: volumes, faces, edges, then vertices.
  LowestRefs volumes(n), faces(n), edges(n);
  add_block(volumes, mesh.block(ElementType::Tetrahedron));
  add_block(volumes, mesh.block(ElementType::Hexahedron));
  add_block(faces, mesh.block(ElementType::Triangle));
  add_block(faces, mesh.block(ElementType::Quadrilateral));
  add_block(edges, out.edges_derived ? out.derived_edges : file_edges);
  out.node_dims.assign(static_cast<std::size_t>(n), -1);
  out.node_ids.assign(static_cast<std::size_t>(n), 0);
  for (Index c : mesh.corners) {
    out.node_dims[c] = 0;
    out.node_ids[c] = mesh.node_refs[c];
  }
  for (std::size_t i = 0; i < out.derived_corners.size(); ++i) {
    out.node_dims[out.derived_corners[i]] = 0;
    out.node_ids[out.derived_corners[i]] = out.derived_corner_ids[i];
  }
  const LowestRefs* by_dim[] = {&edges, &faces, &volumes};
  for (Index v = 0; v < n; ++v) {
    if (out.node_dims[v] == 0) continue;
    for (int d = 1; d <= 3; ++d) {
      const LowestRefs& lowest = *by_dim[d - 1];
      if (lowest.first[v] == kNoRef) continue;
      out.node_dims[v] = static_cast<std::int8_t>(d);
      out.node_ids[v] = lowest.first[v];
      if (lowest.second[v] != kNoRef) out.conflicts.push_back(NodeConflict{v, d, lowest.first[v], lowest.second[v]});
      break;
    }
  }
  return out;
}

}  // namespace pam
