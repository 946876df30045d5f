#include "smooth/node_entities.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/parallel_chunks.h"
#include "mesh/topology.h"

namespace pam::smooth {

namespace {
// Below these a second worker costs more than it saves.
constexpr std::size_t kMinElementsPerWorker = 20000;
constexpr std::size_t kMinNodesPerWorker = 5000;
}  // namespace

// Only a flag per node is wanted, so the side uses are not numbered as
// unique_faces() numbers them: each use is filed under its lowest node by a
// counting sort, and the uses of one side meet in that node's small bucket.
// That costs two passes over the elements instead of node-to-element
// adjacency, and the result does not depend on any order.
std::vector<std::uint8_t> boundary_nodes(const Mesh& mesh, int threads) {
  const std::size_t node_count = mesh.node_count();
  std::vector<std::uint8_t> on(node_count, 0);
  const ElementSet top = top_elements(mesh);
  if (top.empty() || top.dimension() < 2) return on;

  // A side's nodes after its lowest one, sorted and padded with kNoIndex,
  // and the ref of the element it is a side of.
  struct SideUse {
    std::array<Index, 3> rest;
    Ref ref;
  };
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
          visit(key[0], SideUse{{key[1], key[2], key[3]}, ref});
        }
      }
    }
  };

  for (const ElementSpan& s : top.spans()) {
    const std::size_t n = static_cast<std::size_t>(s.count) * nodes_per_element(s.type);
    for (std::size_t i = 0; i < n; ++i)
      if (s.nodes[i] < 0 || static_cast<std::size_t>(s.nodes[i]) >= node_count)
        throw_bad_input("bad mesh", "", 0,
                        std::string(element_type_name(s.type)) + " " +
                            std::to_string(i / nodes_per_element(s.type)) + " has node index " +
                            std::to_string(s.nodes[i]) + " outside [0, " + std::to_string(node_count) + ")");
  }
  // The uses are filed by a counting sort, each worker counting and then
  // filling the uses of its own run of elements: worker w's uses of a node
  // follow those of workers before it, so the buckets hold what one worker
  // would have put there, in the same order.
  const int workers = static_cast<int>(
      std::max<std::size_t>(1, std::min<std::size_t>(std::max(threads, 1), top.size() / kMinElementsPerWorker)));
  const auto run_of = [&](int w) {
    return std::pair<Index, Index>(static_cast<Index>(static_cast<std::int64_t>(top.size()) * w / workers),
                                   static_cast<Index>(static_cast<std::int64_t>(top.size()) * (w + 1) / workers));
  };
  std::vector<std::vector<Index>> at(static_cast<std::size_t>(workers), std::vector<Index>(node_count, 0));
  parallel_chunks(static_cast<std::size_t>(workers), workers, 1, [&](std::size_t, std::size_t, int w) {
    std::vector<Index>& count = at[static_cast<std::size_t>(w)];
    const auto [begin, end] = run_of(w);
    for_each_side(begin, end, [&](Index low, const SideUse&) { ++count[static_cast<std::size_t>(low)]; });
  });
  std::vector<Index> offsets(node_count + 1, 0);
  for (std::size_t n = 0; n < node_count; ++n) {
    Index next = offsets[n];
    for (std::vector<Index>& count : at) {
      const Index c = count[n];
      count[n] = next;  // where this worker's first use of node n goes
      next += c;
    }
    offsets[n + 1] = next;
  }
  // Default-initialised: every slot is written by the fill below, and
  // zeroing tens of megabytes first would cost as much as the fill.
  const std::unique_ptr<SideUse[]> uses(new SideUse[static_cast<std::size_t>(offsets.back())]);
  parallel_chunks(static_cast<std::size_t>(workers), workers, 1, [&](std::size_t, std::size_t, int w) {
    std::vector<Index>& fill = at[static_cast<std::size_t>(w)];
    const auto [begin, end] = run_of(w);
    for_each_side(begin, end, [&](Index low, const SideUse& u) { uses[static_cast<std::size_t>(fill[low]++)] = u; });
  });

  // Each bucket on its own; a side's other nodes may be any node, so
  // their flags are set through atomic references (all set the same 1).
  parallel_chunks(node_count, workers, kMinNodesPerWorker, [&](std::size_t first, std::size_t last, int) {
    for (std::size_t low = first; low < last; ++low) {
      SideUse* const begin = uses.get() + offsets[low];
      SideUse* const end = uses.get() + offsets[low + 1];
      std::sort(begin, end, [](const SideUse& a, const SideUse& b) {
        if (a.rest[0] != b.rest[0]) return a.rest[0] < b.rest[0];
        if (a.rest[1] != b.rest[1]) return a.rest[1] < b.rest[1];
        return a.rest[2] < b.rest[2];
      });
      auto same_side = [](const SideUse& a, const SideUse& b) {
        return a.rest[0] == b.rest[0] && a.rest[1] == b.rest[1] && a.rest[2] == b.rest[2];
      };
      for (SideUse* it = begin; it != end;) {
        SideUse* next = it + 1;
        while (next != end && same_side(*next, *it)) ++next;
        const bool boundary = next - it != 2 || it->ref != (it + 1)->ref;
        if (boundary) {
          std::atomic_ref<std::uint8_t>(on[low]).store(1, std::memory_order_relaxed);
          for (Index r : it->rest)
            if (r != kNoIndex) std::atomic_ref<std::uint8_t>(on[static_cast<std::size_t>(r)]).store(1, std::memory_order_relaxed);
        }
        it = next;
      }
    }
  });
  return on;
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
