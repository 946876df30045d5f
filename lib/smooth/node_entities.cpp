#include "smooth/node_entities.h"

#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <string>

#include "core/error.h"
#include "mesh/topology.h"

namespace pam::smooth {

// Only a flag per node is wanted, so the side uses are not numbered as
// unique_faces() numbers them: each use is filed under its lowest node by a
// counting sort, and the uses of one side meet in that node's small bucket.
// That costs two passes over the elements instead of node-to-element
// adjacency, and the result does not depend on any order.
std::vector<std::uint8_t> boundary_nodes(const Mesh& mesh) {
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
  // Calls visit(lowest node, use) for every side of every element.
  auto for_each_side = [&](auto&& visit) {
    for (const ElementSpan& s : top.spans()) {
      const int m = nodes_per_element(s.type);
      const int sides = local_side_count(s.type);
      for (Index i = 0; i < s.count; ++i) {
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
  std::vector<Index> offsets(node_count + 1, 0);
  for_each_side([&](Index low, const SideUse&) { ++offsets[static_cast<std::size_t>(low) + 1]; });
  for (std::size_t n = 0; n < node_count; ++n) offsets[n + 1] += offsets[n];
  // Default-initialised: every slot is written by the fill below, and
  // zeroing tens of megabytes first would cost as much as the fill.
  const std::unique_ptr<SideUse[]> uses(new SideUse[static_cast<std::size_t>(offsets.back())]);
  {
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for_each_side([&](Index low, const SideUse& u) { uses[static_cast<std::size_t>(fill[low]++)] = u; });
  }

  for (std::size_t low = 0; low < node_count; ++low) {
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
        on[low] = 1;
        for (Index r : it->rest)
          if (r != kNoIndex) on[static_cast<std::size_t>(r)] = 1;
      }
      it = next;
    }
  }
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
  return node_entities(mesh, c, model, boundary_nodes(mesh));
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
