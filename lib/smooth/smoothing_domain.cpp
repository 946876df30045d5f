#include "smooth/smoothing_domain.h"

#include <algorithm>
#include <map>
#include <utility>

#include "core/error.h"

namespace pam::smooth {
namespace {

// Element edges as local node pairs, VTK order.
const std::vector<std::pair<int, int>>& local_edges(ElementType t) {
  static const std::vector<std::pair<int, int>> tri = {{0, 1}, {1, 2}, {2, 0}};
  static const std::vector<std::pair<int, int>> quad = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  static const std::vector<std::pair<int, int>> tet = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  static const std::vector<std::pair<int, int>> hex = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                                       {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  static const std::vector<std::pair<int, int>> none;
  switch (t) {
    case ElementType::Triangle: return tri;
    case ElementType::Quadrilateral: return quad;
    case ElementType::Tetrahedron: return tet;
    case ElementType::Hexahedron: return hex;
    case ElementType::Edge: break;
  }
  return none;
}

// The element's own normal: Newell's formula, robust for warped quads.
Vec3 geometric_normal(const Mesh& mesh, const DomainElement& de) {
  const ElementBlock& b = mesh.block(de.type);
  const Index* v = b.element(de.index);
  const int n = b.stride();
  Vec3 s{0, 0, 0};
  for (int i = 0; i < n; ++i) s = s + cross(to_vec3(mesh.point(v[i])), to_vec3(mesh.point(v[(i + 1) % n])));
  return normalized(s);
}

}  // namespace

SmoothingDomain::SmoothingDomain(const Mesh& mesh, const NodeConstraints& constraints) {
  build_elements(mesh, constraints);
  build_adjacency(mesh, nullptr);
}

SmoothingDomain::SmoothingDomain(const Mesh& mesh, const NodeConstraints& constraints,
                                 const std::vector<std::uint8_t>& adjacent) {
  build_elements(mesh, constraints);
  restrict_adjacency(mesh, adjacent);
}

void SmoothingDomain::restrict_adjacency(const Mesh& mesh, const std::vector<std::uint8_t>& adjacent) {
  if (adjacent.size() != mesh.node_count()) throw_internal("adjacency node flags do not match the mesh");
  build_adjacency(mesh, &adjacent);
}

void SmoothingDomain::build_elements(const Mesh& mesh, const NodeConstraints& constraints) {
  const int top = mesh.top_dimension();
  if (top < 2)
    throw_bad_input("cannot smooth mesh", "", 0,
                    "it has no triangles, quadrilaterals, tetrahedra or hexahedra");
  frame_ = top == 3 ? OrientationFrame::Volume
                    : (mesh.dimension == 2 ? OrientationFrame::Plane : OrientationFrame::Surface);
  std::size_t element_total = 0;
  for (ElementType t : kAllElementTypes)
    if (element_dimension(t) == top) element_total += mesh.block(t).size();
  elements_.reserve(element_total);
  for (ElementType t : kAllElementTypes) {
    if (element_dimension(t) != top) continue;
    const ElementBlock& b = mesh.block(t);
    for (std::size_t i = 0; i < b.size(); ++i) elements_.push_back({t, static_cast<Index>(i)});
  }

  if (frame_ != OrientationFrame::Surface) return;
  // Reference normals: the surface's normal where the element has Surface
  // nodes, aligned with the first one so that an unoriented normal field
  // does not cancel itself out.
  normals_.resize(elements_.size());
  std::vector<std::uint8_t> from_surface(elements_.size(), 0);
  std::map<Ref, double> agreement_by_ref;  // sum of sign(geometric . surface) per face ref
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementBlock& b = mesh.block(elements_[e].type);
    const Index* v = b.element(elements_[e].index);
    Vec3 sum{0, 0, 0};
    bool any = false;
    for (int k = 0; k < b.stride(); ++k) {
      if (constraints.motion(v[k]) != NodeMotion::Surface) continue;
      Vec3 n = normalized(constraints.direction(v[k], to_vec3(mesh.point(v[k]))));
      if (any && dot(n, sum) < 0) n = -1.0 * n;
      sum = sum + n;
      any = true;
    }
    const Vec3 own = geometric_normal(mesh, elements_[e]);
    if (any && norm(sum) > 0) {
      normals_[e] = normalized(sum);
      from_surface[e] = 1;
      agreement_by_ref[b.refs[elements_[e].index]] += dot(own, normals_[e]) >= 0 ? 1.0 : -1.0;
    } else {
      normals_[e] = own;
    }
  }
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    if (!from_surface[e]) continue;
    const Ref r = mesh.block(elements_[e].type).refs[elements_[e].index];
    if (agreement_by_ref[r] < 0) normals_[e] = -1.0 * normals_[e];
  }
}

void SmoothingDomain::build_adjacency(const Mesh& mesh, const std::vector<std::uint8_t>* adjacent) {
  const int top = mesh.top_dimension();
  auto wanted = [&](Index n) { return !adjacent || (*adjacent)[static_cast<std::size_t>(n)] != 0; };
  const std::size_t nodes = mesh.node_count();
  node2elems_offsets_.assign(nodes + 1, 0);
  for (ElementType t : kAllElementTypes) {
    if (element_dimension(t) != top) continue;
    const ElementBlock& b = mesh.block(t);
    const std::size_t n = b.size() * static_cast<std::size_t>(b.stride());
    for (std::size_t i = 0; i < n; ++i)
      if (wanted(b.nodes[i])) ++node2elems_offsets_[static_cast<std::size_t>(b.nodes[i]) + 1];
  }
  for (std::size_t n = 0; n < nodes; ++n) node2elems_offsets_[n + 1] += node2elems_offsets_[n];
  node2elems_.resize(node2elems_offsets_.back());
  {
    std::vector<Index> fill(node2elems_offsets_.begin(), node2elems_offsets_.end() - 1);
    Index e = 0;
    for (ElementType t : kAllElementTypes) {
      if (element_dimension(t) != top) continue;
      const ElementBlock& b = mesh.block(t);
      const int stride = b.stride();
      for (std::size_t i = 0; i < b.size(); ++i, ++e) {
        const Index* v = b.element(i);
        for (int k = 0; k < stride; ++k)
          if (wanted(v[k])) node2elems_[fill[v[k]]++] = e;
      }
    }
  }

  // Edge neighbours, sorted and unique per node, so that every sweep visits
  // them in the same order. Gathered node by node from the elements around
  // it into one scratch list: one CSR, no list per node.
  node2neighbours_offsets_.assign(nodes + 1, 0);
  node2neighbours_.clear();
  node2neighbours_.reserve(node2elems_.size() * 2);  // an upper bound for tets; untouched pages cost nothing
  // listed_by[m] == n: m is in n's list already (a tet's neighbour is met
  // again in most of the node's other tets), so only distinct ones are sorted.
  std::vector<Index> list, listed_by(nodes, kNoIndex);
  // The top-dimensional blocks in domain order: an element id is found in
  // them by arithmetic rather than a read of elements_, one cache miss less
  // per visit on a mesh whose elements are not ordered like its nodes.
  struct TopBlock {
    ElementType type;
    const Index* nodes;
    int stride;
    Index first, end;
  };
  std::vector<TopBlock> blocks;
  {
    Index first = 0;
    for (ElementType t : kAllElementTypes) {
      const ElementBlock& b = mesh.block(t);
      if (element_dimension(t) != top || b.empty()) continue;
      blocks.push_back({t, b.nodes.data(), b.stride(), first, first + static_cast<Index>(b.size())});
      first = blocks.back().end;
    }
  }
  auto block_of = [&](Index e) -> const TopBlock& {
    std::size_t i = 0;
    while (e >= blocks[i].end) ++i;
    return blocks[i];
  };
  auto element_nodes = [&](const TopBlock& b, Index e) {
    return b.nodes + static_cast<std::size_t>(e - b.first) * b.stride;
  };
  // Fetches the nodes of the elements of node n + kAhead while node n is
  // gathered: the visits are random reads, and independent.
  constexpr std::size_t kAhead = 2;
  for (std::size_t n = 0; n < nodes; ++n) {
    if (n + kAhead < nodes)
      for (Index k = node2elems_offsets_[n + kAhead]; k < node2elems_offsets_[n + kAhead + 1]; ++k) {
        const Index e = node2elems_[k];
        __builtin_prefetch(element_nodes(block_of(e), e));
      }
    list.clear();
    const Index node = static_cast<Index>(n);
    auto add = [&](Index m) {
      if (listed_by[static_cast<std::size_t>(m)] == node) return;
      listed_by[static_cast<std::size_t>(m)] = node;
      list.push_back(m);
    };
    for (Index k = node2elems_offsets_[n]; k < node2elems_offsets_[n + 1]; ++k) {
      const Index e = node2elems_[k];
      const TopBlock& b = block_of(e);
      const Index* v = element_nodes(b, e);
      if (b.type == ElementType::Triangle || b.type == ElementType::Tetrahedron) {
        // Every pair of a simplex's nodes is an edge: all its other nodes
        // are neighbours, and the node itself is when it appears twice.
        int seen = 0;
        for (int i = 0; i < b.stride; ++i) {
          if (v[i] != node)
            add(v[i]);
          else if (++seen == 2)
            add(node);
        }
        continue;
      }
      for (const auto& [i, j] : local_edges(b.type)) {
        if (v[i] == node) add(v[j]);
        if (v[j] == node) add(v[i]);
      }
    }
    std::sort(list.begin(), list.end());
    node2neighbours_.insert(node2neighbours_.end(), list.begin(), list.end());
    node2neighbours_offsets_[n + 1] = static_cast<Index>(node2neighbours_.size());
  }

}

ElementView SmoothingDomain::view(const Mesh& mesh, std::size_t e) const {
  ElementView v;
  v.type = elements_[e].type;
  v.nodes = mesh.block(v.type).element(elements_[e].index);
  if (!normals_.empty()) v.normal = normals_[e];
  return v;
}

const Index* SmoothingDomain::elements_of(Index node, std::size_t* count) const {
  const Index b = node2elems_offsets_[node], e = node2elems_offsets_[node + 1];
  *count = static_cast<std::size_t>(e - b);
  return node2elems_.data() + b;
}

const Index* SmoothingDomain::neighbours_of(Index node, std::size_t* count) const {
  const Index b = node2neighbours_offsets_[node], e = node2neighbours_offsets_[node + 1];
  *count = static_cast<std::size_t>(e - b);
  return node2neighbours_.data() + b;
}

}  // namespace pam::smooth
