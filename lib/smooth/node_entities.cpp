#include "smooth/node_entities.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <string>

#include "core/bucket_sort.h"
#include "core/error.h"
#include "core/parallel_chunks.h"
#include "mesh/topology.h"

namespace pam::smooth {

namespace {
// Below these a second worker costs more than it saves.
constexpr std::size_t kMinElementsPerWorker = 20000;
constexpr std::size_t kMinNodesPerWorker = 5000;

// A side's nodes after its lowest one, sorted and padded with kNoIndex,
// and the ref of the element it is a side of: any top elements.
struct SideUse {
  std::array<Index, 3> rest;
  Ref ref;

  static SideUse of(const Index* rest_nodes, Ref ref) { return {{rest_nodes[0], rest_nodes[1], rest_nodes[2]}, ref}; }
  bool operator<(const SideUse& o) const {
    if (rest[0] != o.rest[0]) return rest[0] < o.rest[0];
    if (rest[1] != o.rest[1]) return rest[1] < o.rest[1];
    return rest[2] < o.rest[2];
  }
  bool same_side(const SideUse& o) const { return rest == o.rest; }
  bool same_ref(const SideUse& o) const { return ref == o.ref; }
  template <class Flag>
  void flag_rest(Flag&& flag) const {
    for (Index r : rest)
      if (r != kNoIndex) flag(r);
  }
};

// The same for a mesh of tets (or of triangles) of one ref: a triangle's
// (an edge's) two (one) other nodes in one 64-bit key, half the bytes to
// file and a plain integer sort. The ref is left out: it is the same for all.
struct SimplexSideUse {
  std::uint64_t rest;  // rest[0] << 32 | rest[1], kNoIndex as all ones

  static SimplexSideUse of(const Index* rest_nodes, Ref) {
    return {static_cast<std::uint64_t>(static_cast<std::uint32_t>(rest_nodes[0])) << 32 |
            static_cast<std::uint32_t>(rest_nodes[1])};
  }
  bool operator<(const SimplexSideUse& o) const { return rest < o.rest; }
  bool same_side(const SimplexSideUse& o) const { return rest == o.rest; }
  bool same_ref(const SimplexSideUse&) const { return true; }
  template <class Flag>
  void flag_rest(Flag&& flag) const {
    flag(static_cast<Index>(rest >> 32));
    const auto second = static_cast<std::uint32_t>(rest);
    if (second != static_cast<std::uint32_t>(kNoIndex)) flag(static_cast<Index>(second));
  }
};

// Only a flag per node is wanted, so the side uses are not numbered as
// unique_faces() numbers them: each use is filed under its lowest node by a
// counting sort, and the uses of one side meet in that node's small bucket.
// That costs two passes over the elements instead of node-to-element
// adjacency, and the result does not depend on any order.
template <class Use>
std::vector<std::uint8_t> flag_boundary_nodes(const ElementSet& top, std::size_t node_count, int threads) {
  std::vector<std::uint8_t> on(node_count, 0);
  // Calls visit(lowest node, use) for every side of the elements of ids
  // [begin, end) of the set.
  auto for_each_side = [&](Index begin, Index end, auto&& visit) {
    for (const ElementSpan& s : top.spans()) {
      const int m = nodes_per_element(s.type);
      const int sides = local_side_count(s.type);
      const Index lo = std::max(begin, s.first), hi = std::min(end, s.first + s.count);
      for (Index i = lo - s.first; i < hi - s.first; ++i) {
        const Index* v = s.nodes + static_cast<std::size_t>(i) * m;
        const Ref ref = s.refs ? s.refs[i] : 0;
        for (int k = 0; k < sides; ++k) {
          const auto& side = local_side(s.type, k);
          const int sn = nodes_per_element(local_side_type(s.type, k));
          Index key[4] = {kNoIndex, kNoIndex, kNoIndex, kNoIndex};
          for (int j = 0; j < sn; ++j) key[j] = v[side[j]];
          for (int a = 1; a < sn; ++a)
            for (int b = a; b > 0 && key[b - 1] > key[b]; --b) std::swap(key[b - 1], key[b]);
          visit(key[0], Use::of(key + 1, ref));
        }
      }
    }
  };

  // The uses filed by their lowest node (core/bucket_sort.h: the buckets
  // hold what one pass would put there, in the same order).
  const Buckets<Use> uses = bucket_sort<Use>(
      top.size(), node_count, threads, kMinElementsPerWorker, [&](std::size_t begin, std::size_t end, auto&& emit) {
        for_each_side(static_cast<Index>(begin), static_cast<Index>(end),
                      [&](Index low, const Use& u) { emit(low, [&] { return u; }); });
      });

  // Each bucket on its own; a side's other nodes may be any node, so
  // their flags are set through atomic references (all set the same 1).
  parallel_chunks(node_count, threads, kMinNodesPerWorker, [&](std::size_t first, std::size_t last, int) {
    auto flag = [&](Index n) {
      std::atomic_ref<std::uint8_t>(on[static_cast<std::size_t>(n)]).store(1, std::memory_order_relaxed);
    };
    for (std::size_t low = first; low < last; ++low) {
      Use* const begin = uses.begin(low);
      Use* const end = uses.end(low);
      std::sort(begin, end);
      for (Use* it = begin; it != end;) {
        Use* next = it + 1;
        while (next != end && next->same_side(*it)) ++next;
        const bool boundary = next - it != 2 || !it->same_ref(*(it + 1));
        if (boundary) {
          flag(static_cast<Index>(low));
          it->flag_rest(flag);
        }
        it = next;
      }
    }
  });
  return on;
}

// Tets only, or triangles only, all of one ref (or none).
bool simplices_of_one_ref(const ElementSet& top) {
  const ElementType t = top.spans().front().type;
  if (t != ElementType::Tetrahedron && t != ElementType::Triangle) return false;
  const Ref* first_ref = nullptr;
  for (const ElementSpan& s : top.spans()) {
    if (s.type != t) return false;
    if (!s.refs) continue;
    for (Index i = 0; i < s.count; ++i) {
      if (!first_ref) first_ref = s.refs + i;
      if (s.refs[i] != *first_ref) return false;
    }
  }
  // A span without refs reads as ref 0 in the general path.
  for (const ElementSpan& s : top.spans())
    if (!s.refs && first_ref && *first_ref != 0) return false;
  return true;
}

}  // namespace

std::vector<std::uint8_t> boundary_nodes(const Mesh& mesh, int threads) {
  const std::size_t node_count = mesh.node_count();
  const ElementSet top = top_elements(mesh);
  if (top.empty() || top.dimension() < 2) return std::vector<std::uint8_t>(node_count, 0);
  for (const ElementSpan& s : top.spans()) {
    const std::size_t n = static_cast<std::size_t>(s.count) * nodes_per_element(s.type);
    for (std::size_t i = 0; i < n; ++i)
      if (s.nodes[i] < 0 || static_cast<std::size_t>(s.nodes[i]) >= node_count)
        throw_bad_input("bad mesh", "", 0,
                        std::string(element_type_name(s.type)) + " " +
                            std::to_string(i / nodes_per_element(s.type)) + " has node index " +
                            std::to_string(s.nodes[i]) + " outside [0, " + std::to_string(node_count) + ")");
  }
  return simplices_of_one_ref(top) ? flag_boundary_nodes<SimplexSideUse>(top, node_count, threads)
                                   : flag_boundary_nodes<SideUse>(top, node_count, threads);
}

namespace {

EntityKey nearest(const MeshModel& model, int dim, const Vec3& p) {
  EntityKey best{-1, 0};
  double best_distance = std::numeric_limits<double>::infinity();
  for (int id : model.ids(dim)) {
    const EntityKey e{dim, id};
    if (!model.has_geometry(e)) continue;
    const double d = model.project(e, p).distance;
    if (d < best_distance) {
      best_distance = d;
      best = e;
    }
  }
  return best;
}

}  // namespace

NodeEntities node_entities(const Mesh& mesh, const Classification& c, const MeshModel& model) {
  return node_entities(mesh, c, model, boundary_nodes(mesh, 1));
}

NodeEntities node_entities(const Mesh& mesh, const Classification& c, const MeshModel& model,
                           const std::vector<std::uint8_t>& on_boundary) {
  if (on_boundary.size() != mesh.node_count()) throw_internal("boundary node flags do not match the mesh");
  NodeEntities out;
  const std::size_t nodes = mesh.node_count();
  out.entities.resize(nodes, EntityKey{-1, 0});
  const int top = mesh.top_dimension();
  std::vector<std::uint8_t> conflicted(nodes, 0);
  for (const NodeConflict& k : c.conflicts) conflicted[k.node] = 1;

  for (std::size_t n = 0; n < nodes; ++n) {
    const int dim = c.node_dims[n];
    if (dim < 0) continue;
    const Index node = static_cast<Index>(n);
    const Vec3 p{mesh.point(node)[0], mesh.point(node)[1], mesh.point(node)[2]};
    if (conflicted[n]) {
      ++out.pinned_conflicts;
      continue;
    }
    if (dim == top && on_boundary[n]) {
      ++out.pinned_boundary;
      continue;
    }
    // A derived vertex is fixed like every vertex: it stays pinned (dim -1)
    // whatever model vertex it is near.
    if (dim == 0 && std::binary_search(c.derived_corners.begin(), c.derived_corners.end(), node)) continue;
    if (dim == 1 && c.edges_derived) {
      out.entities[n] = nearest(model, 1, p);
      ++out.matched_derived;
      continue;
    }
    out.entities[n] = EntityKey{dim, c.node_ids[n]};
  }
  return out;
}

}  // namespace pam::smooth
