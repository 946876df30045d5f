#include "smooth/node_entities.h"

#include <algorithm>
#include <limits>

#include "mesh/topology.h"

namespace pam::smooth {
namespace {

// Nodes of the sides of the top-dimensional elements that lie on the mesh's
// boundary (one element) or between elements of different refs.
std::vector<std::uint8_t> boundary_nodes(const Mesh& mesh) {
  std::vector<std::uint8_t> on(mesh.node_count(), 0);
  const ElementSet top = top_elements(mesh);
  if (top.empty() || top.dimension() < 2) return on;
  const Faces faces = unique_faces(top, static_cast<Index>(mesh.node_count()));
  for (Index f = 0; f < faces.size(); ++f) {
    const auto row = faces.faces2elems.row(f);
    bool boundary = row.size() != 2;
    if (!boundary) boundary = top.ref(row[0]) != top.ref(row[1]);
    if (!boundary) continue;
    const Index* v = faces.nodes(f);
    for (int k = 0; k < faces.node_count(f); ++k) on[v[k]] = 1;
  }
  return on;
}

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
  NodeEntities out;
  const std::size_t nodes = mesh.node_count();
  out.entities.resize(nodes, EntityKey{-1, 0});
  const int top = mesh.top_dimension();
  const std::vector<std::uint8_t> on_boundary = boundary_nodes(mesh);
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
