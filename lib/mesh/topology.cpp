#include "mesh/topology.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"

namespace pam {

namespace {

using Edge2 = std::array<std::int8_t, 2>;
using Side4 = std::array<std::int8_t, 4>;

constexpr Edge2 kEdgeEdges[] = {{0, 1}};
constexpr Edge2 kTriangleEdges[] = {{0, 1}, {1, 2}, {2, 0}};
constexpr Edge2 kQuadEdges[] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
constexpr Edge2 kTetEdges[] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
constexpr Edge2 kHexEdges[] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}, {4, 5}, {5, 6},
                               {7, 6}, {4, 7}, {0, 4}, {1, 5}, {3, 7}, {2, 6}};

constexpr Side4 kTriangleSides[] = {{0, 1, -1, -1}, {1, 2, -1, -1}, {2, 0, -1, -1}};
constexpr Side4 kQuadSides[] = {{0, 1, -1, -1}, {1, 2, -1, -1}, {2, 3, -1, -1}, {3, 0, -1, -1}};
// vtkTetra's faces; each is outward for det[p1-p0, p2-p0, p3-p0] > 0.
constexpr Side4 kTetSides[] = {{0, 1, 3, -1}, {1, 2, 3, -1}, {2, 0, 3, -1}, {0, 2, 1, -1}};
// vtkHexahedron's faces (x-, x+, y-, y+, z-, z+ on the unit cube), outward.
constexpr Side4 kHexSides[] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                               {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};

std::string element_label(const ElementSet& set, Index e) {
  const ElementSpan& s = set.span_of(e);
  return std::string(element_type_name(s.type)) + " " + std::to_string(e - s.first);
}

// Every node of every element in [0, node_count).
void check_node_range(const ElementSet& set, Index node_count) {
  for (const ElementSpan& s : set.spans()) {
    const std::size_t n = static_cast<std::size_t>(s.count) * nodes_per_element(s.type);
    for (std::size_t i = 0; i < n; ++i) {
      if (s.nodes[i] < 0 || s.nodes[i] >= node_count) {
        const Index e = s.first + static_cast<Index>(i / nodes_per_element(s.type));
        throw_bad_input("bad mesh", "", 0,
                        element_label(set, e) + " has node index " + std::to_string(s.nodes[i]) +
                            " outside [0, " + std::to_string(node_count) + ")");
      }
    }
  }
}

// Offsets of a downward adjacency with `per_type(type)` entries per element.
template <class PerType>
std::vector<Index> downward_offsets(const ElementSet& set, PerType per_type) {
  std::vector<Index> offsets(static_cast<std::size_t>(set.size()) + 1, 0);
  for (const ElementSpan& s : set.spans()) {
    const Index d = per_type(s.type);
    for (Index i = 0; i < s.count; ++i) offsets[s.first + i + 1] = d;
  }
  for (std::size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
  return offsets;
}

// Two 32-bit values in one 64-bit key that sorts by (high, low); kNoIndex
// sorts after every node.
std::uint64_t pack(Index high, Index low) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(high)) << 32) | static_cast<std::uint32_t>(low);
}
Index high_half(std::uint64_t k) { return static_cast<Index>(static_cast<std::uint32_t>(k >> 32)); }
Index low_half(std::uint64_t k) { return static_cast<Index>(static_cast<std::uint32_t>(k)); }

// The element of a downward slot (use) id, from the set's spans: each span
// has a fixed number of slots per element.
class UseOwner {
 public:
  UseOwner(const ElementSet& set, const std::vector<Index>& offsets, int (*per_type)(ElementType)) {
    for (const ElementSpan& s : set.spans())
      spans_.push_back({offsets[s.first], offsets[s.first + s.count], s.first, per_type(s.type)});
  }
  Index operator()(Index u) const {
    for (const Span& s : spans_)
      if (u < s.last_use) return s.first_element + (u - s.first_use) / s.per_element;
    return kNoIndex;
  }
  // Which local slot of its element use u is.
  int local(Index u) const {
    for (const Span& s : spans_)
      if (u < s.last_use) return (u - s.first_use) % s.per_element;
    return -1;
  }
  // First use of element e of span number `span`: computed, not looked up,
  // to save a random read per visit when the element order is scattered.
  Index first_use(std::size_t span, Index e) const {
    const Span& s = spans_[span];
    return s.first_use + (e - s.first_element) * s.per_element;
  }

 private:
  struct Span {
    Index first_use, last_use, first_element;
    int per_element;
  };
  std::vector<Span> spans_;
};

// Insertion sort of at most four keys: cheaper than std::sort at this size.
void sort_small(Index* key, int n) {
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && key[j - 1] > key[j]; --j) std::swap(key[j - 1], key[j]);
}

}  // namespace

// ---------------------------------------------------------------------------

int local_edge_count(ElementType t) {
  switch (t) {
    case ElementType::Edge: return 1;
    case ElementType::Triangle: return 3;
    case ElementType::Quadrilateral: return 4;
    case ElementType::Tetrahedron: return 6;
    case ElementType::Hexahedron: return 12;
  }
  return 0;
}

const std::array<std::int8_t, 2>& local_edge(ElementType t, int k) {
  switch (t) {
    case ElementType::Edge: return kEdgeEdges[k];
    case ElementType::Triangle: return kTriangleEdges[k];
    case ElementType::Quadrilateral: return kQuadEdges[k];
    case ElementType::Tetrahedron: return kTetEdges[k];
    case ElementType::Hexahedron: return kHexEdges[k];
  }
  return kEdgeEdges[0];
}

int local_side_count(ElementType t) {
  switch (t) {
    case ElementType::Edge: return 0;
    case ElementType::Triangle: return 3;
    case ElementType::Quadrilateral: return 4;
    case ElementType::Tetrahedron: return 4;
    case ElementType::Hexahedron: return 6;
  }
  return 0;
}

ElementType local_side_type(ElementType t, int k) {
  switch (t) {
    case ElementType::Tetrahedron: return ElementType::Triangle;
    case ElementType::Hexahedron: return ElementType::Quadrilateral;
    default: return ElementType::Edge;
  }
}

const std::array<std::int8_t, 4>& local_side(ElementType t, int k) {
  switch (t) {
    case ElementType::Triangle: return kTriangleSides[k];
    case ElementType::Quadrilateral: return kQuadSides[k];
    case ElementType::Tetrahedron: return kTetSides[k];
    case ElementType::Hexahedron: return kHexSides[k];
    case ElementType::Edge: break;
  }
  throw_internal("local_side: edge elements have no sides");
}

// ---------------------------------------------------------------------------

Csr invert_adjacency(std::span<const Index> a2b, int degree, Index b_count) {
  Csr b2a;
  b2a.offsets.assign(static_cast<std::size_t>(b_count) + 1, 0);
  const std::size_t a_count = degree > 0 ? a2b.size() / degree : 0;
  // An a that lists the same b twice (a degenerate element) counts once.
  auto first_occurrence = [&](std::size_t a, int k) {
    const Index b = a2b[a * degree + k];
    if (b == kNoIndex) return false;
    for (int j = 0; j < k; ++j)
      if (a2b[a * degree + j] == b) return false;
    return true;
  };
  for (std::size_t a = 0; a < a_count; ++a)
    for (int k = 0; k < degree; ++k)
      if (first_occurrence(a, k)) ++b2a.offsets[a2b[a * degree + k] + 1];
  for (std::size_t i = 1; i < b2a.offsets.size(); ++i) b2a.offsets[i] += b2a.offsets[i - 1];
  b2a.values.resize(static_cast<std::size_t>(b2a.offsets.back()));
  std::vector<Index> cursor(b2a.offsets.begin(), b2a.offsets.end() - 1);
  for (std::size_t a = 0; a < a_count; ++a)
    for (int k = 0; k < degree; ++k)
      if (first_occurrence(a, k)) b2a.values[cursor[a2b[a * degree + k]]++] = static_cast<Index>(a);
  return b2a;
}

// ---------------------------------------------------------------------------

ElementSet::ElementSet(const Mesh& mesh, std::initializer_list<ElementType> types) {
  for (ElementType t : kAllElementTypes) {
    if (std::find(types.begin(), types.end(), t) == types.end()) continue;
    const ElementBlock& b = mesh.block(t);
    if (!b.empty()) add(t, b.nodes, b.refs.data());
  }
}

void ElementSet::add(ElementType type, std::span<const Index> nodes, const Ref* refs) {
  const Index count = static_cast<Index>(nodes.size() / nodes_per_element(type));
  if (count == 0) return;
  spans_.push_back(ElementSpan{type, nodes.data(), refs, count, size_});
  size_ += count;
}

const ElementSpan& ElementSet::span_of(Index e) const {
  for (const ElementSpan& s : spans_)
    if (e < s.first + s.count) return s;
  throw_internal("element id " + std::to_string(e) + " outside its element set");
}

const Index* ElementSet::nodes(Index e) const {
  const ElementSpan& s = span_of(e);
  return s.nodes + static_cast<std::size_t>(e - s.first) * nodes_per_element(s.type);
}

Ref ElementSet::ref(Index e) const {
  const ElementSpan& s = span_of(e);
  return s.refs ? s.refs[e - s.first] : 0;
}

int ElementSet::dimension() const {
  int d = 0;
  for (const ElementSpan& s : spans_) d = std::max(d, element_dimension(s.type));
  return d;
}

ElementSet volume_elements(const Mesh& mesh) {
  return ElementSet(mesh, {ElementType::Tetrahedron, ElementType::Hexahedron});
}

ElementSet surface_elements(const Mesh& mesh) {
  return ElementSet(mesh, {ElementType::Triangle, ElementType::Quadrilateral});
}

ElementSet top_elements(const Mesh& mesh) {
  switch (mesh.top_dimension()) {
    case 3: return volume_elements(mesh);
    case 2: return surface_elements(mesh);
    case 1: return ElementSet(mesh, {ElementType::Edge});
    default: return ElementSet();
  }
}

// ---------------------------------------------------------------------------

Csr nodes2elements(const ElementSet& elements, Index node_count) {
  check_node_range(elements, node_count);
  Csr n2e;
  n2e.offsets.assign(static_cast<std::size_t>(node_count) + 1, 0);
  // A node repeated inside one (degenerate) element is listed once.
  auto repeated = [](const Index* v, int k) {
    for (int j = 0; j < k; ++j)
      if (v[j] == v[k]) return true;
    return false;
  };
  for (const ElementSpan& s : elements.spans()) {
    const int m = nodes_per_element(s.type);
    for (Index i = 0; i < s.count; ++i) {
      const Index* v = s.nodes + static_cast<std::size_t>(i) * m;
      for (int k = 0; k < m; ++k)
        if (!repeated(v, k)) ++n2e.offsets[v[k] + 1];
    }
  }
  for (std::size_t i = 1; i < n2e.offsets.size(); ++i) n2e.offsets[i] += n2e.offsets[i - 1];
  n2e.values.resize(static_cast<std::size_t>(n2e.offsets.back()));
  std::vector<Index> cursor(n2e.offsets.begin(), n2e.offsets.end() - 1);
  for (const ElementSpan& s : elements.spans()) {
    const int m = nodes_per_element(s.type);
    for (Index i = 0; i < s.count; ++i) {
      const Index* v = s.nodes + static_cast<std::size_t>(i) * m;
      for (int k = 0; k < m; ++k)
        if (!repeated(v, k)) n2e.values[cursor[v[k]]++] = s.first + i;
    }
  }
  return n2e;
}

// ---------------------------------------------------------------------------

Index Edges::find(Index a, Index b) const {
  if (a > b) std::swap(a, b);
  Index lo = 0, hi = size();
  while (lo < hi) {
    const Index mid = lo + (hi - lo) / 2;
    const Index ma = ev2v[2 * static_cast<std::size_t>(mid)];
    const Index mb = ev2v[2 * static_cast<std::size_t>(mid) + 1];
    if (ma < a || (ma == a && mb < b))
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo < size() && ev2v[2 * static_cast<std::size_t>(lo)] == a &&
      ev2v[2 * static_cast<std::size_t>(lo) + 1] == b)
    return lo;
  return kNoIndex;
}

Edges unique_edges(const ElementSet& elements, Index node_count) {
  Edges out;
  out.elems2edges.offsets =
      downward_offsets(elements, [](ElementType t) { return static_cast<Index>(local_edge_count(t)); });
  const std::size_t use_count = static_cast<std::size_t>(out.elems2edges.offsets.back());
  const UseOwner owner(elements, out.elems2edges.offsets, local_edge_count);

  // The uses (element, local edge) of each edge are found from its lower
  // node through node-to-element adjacency, so every bucket is gathered,
  // sorted by (higher node, use id) and emitted in one place: no scatter over
  // all uses, which costs more in cache misses than the small sorts do.
  const Csr n2e = nodes2elements(elements, node_count);
  out.elems2edges.values.resize(use_count);
  out.edges2elems.offsets.push_back(0);
  out.edges2elems.values.reserve(use_count);
  out.ev2v.reserve(use_count / 2);
  std::vector<std::uint64_t> bucket;
  for (Index low = 0; low < node_count; ++low) {
    bucket.clear();
    for (Index e : n2e.row(low)) {
      const ElementSpan& s = elements.span_of(e);
      const Index* v = s.nodes + static_cast<std::size_t>(e - s.first) * nodes_per_element(s.type);
      const Index u0 = owner.first_use(static_cast<std::size_t>(&s - elements.spans().data()), e);
      for (int k = 0, ne = local_edge_count(s.type); k < ne; ++k) {
        const Index a = v[local_edge(s.type, k)[0]], b = v[local_edge(s.type, k)[1]];
        if (std::min(a, b) == low) bucket.push_back(pack(std::max(a, b), u0 + k));
      }
    }
    std::sort(bucket.begin(), bucket.end());
    for (auto it = bucket.begin(); it != bucket.end();) {
      const Index high = high_half(*it);
      const Index edge = static_cast<Index>(out.ev2v.size() / 2);
      out.ev2v.push_back(low);
      out.ev2v.push_back(high);
      const std::size_t row_start = out.edges2elems.values.size();
      for (; it != bucket.end() && high_half(*it) == high; ++it) {
        const Index u = low_half(*it);
        out.elems2edges.values[u] = edge;
        const Index e = owner(u);
        // A degenerate element may hold one edge twice; list it once.
        if (out.edges2elems.values.size() == row_start || out.edges2elems.values.back() != e)
          out.edges2elems.values.push_back(e);
      }
      out.edges2elems.offsets.push_back(static_cast<Index>(out.edges2elems.values.size()));
    }
  }
  return out;
}

std::vector<Index> unique_edge_nodes(const ElementSet& elements, Index node_count) {
  check_node_range(elements, node_count);
  // Every element's edges bucketed by their lower node (a counting sort),
  // then each bucket's higher nodes sorted and made unique: the pairs of
  // unique_edges in its order (by lower node, then higher), without the
  // node-to-element map it walks.
  std::vector<std::size_t> first(static_cast<std::size_t>(node_count) + 1, 0);
  const auto for_each_edge = [&](auto&& f) {
    for_each_element_edge(elements, [&](Index a, Index b) { f(std::min(a, b), std::max(a, b)); });
  };
  for_each_edge([&](Index low, Index) { ++first[static_cast<std::size_t>(low) + 1]; });
  for (std::size_t n = 0; n + 1 < first.size(); ++n) first[n + 1] += first[n];
  std::vector<Index> high(first.back());
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for_each_edge([&](Index low, Index h) { high[fill[static_cast<std::size_t>(low)]++] = h; });
  }
  // Each bucket lists an edge once per element around it (five or six
  // times in a tet mesh): repeats are dropped by a mark per higher node
  // before the sort, which then orders only the distinct ones, and the
  // pairs are counted before they are written, into one allocation.
  std::vector<Index> last_low(static_cast<std::size_t>(node_count), kNoIndex);
  std::vector<Index> distinct(static_cast<std::size_t>(node_count), 0);
  std::size_t pairs = 0;
  for (Index low = 0; low < node_count; ++low) {
    const auto begin = high.begin() + static_cast<std::ptrdiff_t>(first[static_cast<std::size_t>(low)]);
    const auto end = high.begin() + static_cast<std::ptrdiff_t>(first[static_cast<std::size_t>(low) + 1]);
    auto kept = begin;
    for (auto it = begin; it != end; ++it)
      if (Index& mark = last_low[static_cast<std::size_t>(*it)]; mark != low) {
        mark = low;
        *kept++ = *it;
      }
    std::sort(begin, kept);
    distinct[static_cast<std::size_t>(low)] = static_cast<Index>(kept - begin);
    pairs += static_cast<std::size_t>(kept - begin);
  }
  std::vector<Index> ev2v(2 * pairs);
  Index* out = ev2v.data();
  for (Index low = 0; low < node_count; ++low) {
    const Index* h = high.data() + first[static_cast<std::size_t>(low)];
    for (Index k = 0; k < distinct[static_cast<std::size_t>(low)]; ++k) {
      *out++ = low;
      *out++ = h[k];
    }
  }
  return ev2v;
}

// ---------------------------------------------------------------------------

Index Faces::opposite(Index f, Index e) const {
  if (faces2elems.row_size(f) != 2) return kNoIndex;
  const auto r = faces2elems.row(f);
  return r[0] == e ? r[1] : (r[1] == e ? r[0] : kNoIndex);
}

std::vector<Index> Faces::boundary_faces() const {
  std::vector<Index> out;
  for (Index f = 0; f < size(); ++f)
    if (is_boundary(f)) out.push_back(f);
  return out;
}

Faces unique_faces(const ElementSet& elements, Index node_count) {
  Faces out;
  const int dim = elements.dimension();
  bool has_quads = false;
  for (const ElementSpan& s : elements.spans()) {
    if (element_dimension(s.type) != dim || dim < 2)
      throw_internal("unique_faces needs elements of one dimension, 2 or 3");
    has_quads = has_quads || s.type == ElementType::Hexahedron;
  }
  out.stride = dim == 2 ? 2 : (has_quads ? 4 : 3);
  out.elems2faces.offsets =
      downward_offsets(elements, [](ElementType t) { return static_cast<Index>(local_side_count(t)); });
  const std::size_t use_count = static_cast<std::size_t>(out.elems2faces.offsets.back());
  const UseOwner owner(elements, out.elems2faces.offsets, local_side_count);

  // As for edges: each bucket (faces whose lowest node is `low`) is gathered
  // through node-to-element adjacency, sorted by the rest of the sorted node
  // key (kNoIndex-padded) and the use id, and emitted.
  struct FaceKey {
    std::uint64_t second_third;  // nodes 1 and 2 of the sorted key
    std::uint64_t fourth_use;    // node 3 (kNoIndex for triangles and 2D sides) and the use id
    bool operator<(const FaceKey& o) const {
      return second_third != o.second_third ? second_third < o.second_third : fourth_use < o.fourth_use;
    }
  };
  const Csr n2e = nodes2elements(elements, node_count);
  out.elems2faces.values.resize(use_count);
  out.faces2elems.offsets.push_back(0);
  out.faces2elems.values.reserve(use_count);
  out.faces2elem_sides.reserve(use_count);
  out.face2verts.reserve(use_count / 2 * out.stride + out.stride);
  std::vector<FaceKey> bucket;
  for (Index low = 0; low < node_count; ++low) {
    bucket.clear();
    for (Index e : n2e.row(low)) {
      const ElementSpan& s = elements.span_of(e);
      const Index* v = s.nodes + static_cast<std::size_t>(e - s.first) * nodes_per_element(s.type);
      const Index u0 = owner.first_use(static_cast<std::size_t>(&s - elements.spans().data()), e);
      for (int k = 0, ns = local_side_count(s.type); k < ns; ++k) {
        const auto& side = local_side(s.type, k);
        const int sn = nodes_per_element(local_side_type(s.type, k));
        bool has_lower = false;
        for (int j = 0; j < sn; ++j) has_lower = has_lower || v[side[j]] < low;
        if (has_lower) continue;  // the side belongs to a lower node's bucket
        Index key[4] = {kNoIndex, kNoIndex, kNoIndex, kNoIndex};
        for (int j = 0; j < sn; ++j) key[j] = v[side[j]];
        sort_small(key, sn);
        if (key[0] == low) bucket.push_back(FaceKey{pack(key[1], key[2]), pack(key[3], u0 + k)});
      }
    }
    std::sort(bucket.begin(), bucket.end());
    for (auto it = bucket.begin(); it != bucket.end();) {
      const std::uint64_t second_third = it->second_third;
      const Index fourth = high_half(it->fourth_use);
      const Index face = out.faces2elems.rows();
      {
        // The face as its first (lowest id) element sees it: outward from it.
        const Index u = low_half(it->fourth_use);
        const Index e = owner(u);
        const int k = owner.local(u);
        const ElementType t = elements.type(e);
        const Index* v = elements.nodes(e);
        const int sn = nodes_per_element(local_side_type(t, k));
        for (int j = 0; j < out.stride; ++j) out.face2verts.push_back(j < sn ? v[local_side(t, k)[j]] : kNoIndex);
      }
      for (; it != bucket.end() && it->second_third == second_third && high_half(it->fourth_use) == fourth; ++it) {
        const Index u = low_half(it->fourth_use);
        const Index e = owner(u);
        out.elems2faces.values[u] = face;
        out.faces2elems.values.push_back(e);
        out.faces2elem_sides.push_back(static_cast<std::int8_t>(owner.local(u)));
      }
      out.faces2elems.offsets.push_back(static_cast<Index>(out.faces2elems.values.size()));
    }
  }
  return out;
}

// ---------------------------------------------------------------------------

Csr nodes2nodes(const Edges& edges, Index node_count) {
  // Edges come sorted by (low, high), so filling rows in edge order leaves
  // every row sorted: a row receives its lower neighbours (from earlier
  // buckets) before its higher ones (from its own bucket).
  Csr n2n;
  n2n.offsets.assign(static_cast<std::size_t>(node_count) + 1, 0);
  for (Index e = 0; e < edges.size(); ++e) {
    const Index a = edges.ev2v[2 * static_cast<std::size_t>(e)], b = edges.ev2v[2 * static_cast<std::size_t>(e) + 1];
    if (a == b) continue;
    ++n2n.offsets[a + 1];
    ++n2n.offsets[b + 1];
  }
  for (std::size_t i = 1; i < n2n.offsets.size(); ++i) n2n.offsets[i] += n2n.offsets[i - 1];
  n2n.values.resize(static_cast<std::size_t>(n2n.offsets.back()));
  std::vector<Index> cursor(n2n.offsets.begin(), n2n.offsets.end() - 1);
  for (Index e = 0; e < edges.size(); ++e) {
    const Index a = edges.ev2v[2 * static_cast<std::size_t>(e)], b = edges.ev2v[2 * static_cast<std::size_t>(e) + 1];
    if (a == b) continue;
    n2n.values[cursor[a]++] = b;
    n2n.values[cursor[b]++] = a;
  }
  return n2n;
}

}  // namespace pam
