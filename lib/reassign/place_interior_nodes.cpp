// Interior nodes (§4.1.1), and nodes on entities without design geometry (a
// split face between two sweeps), which are placed the same way and keep
// their classification: by the tetrahedral background mesh of every placed
// node, by the harmonic extension of the placed nodes' displacement over the
// mesh edges, or left where they were for the smoother (the paper's second
// alternative).
#include <algorithm>
#include <future>

#include "core/error.h"
#include "geom/predicates.h"
#include "geom/vec3.h"
#include "mesh/topology.h"
#include "reassign/change_reach.h"
#include "reassign/harmonic_interior.h"
#include "reassign/placement_context.h"

namespace pam::reassign_detail {

namespace {

void place_harmonic(PlacementContext& c, const std::vector<Index>& boundary, const std::vector<Index>& interior) {
  const std::size_t node_count = c.old_mesh.node_count();
  std::vector<NodeRole> roles(node_count, NodeRole::Ignored);
  std::vector<double> displacement(3 * node_count, 0.0);
  for (Index n : boundary) {
    const std::size_t i = static_cast<std::size_t>(n);
    roles[i] = NodeRole::Known;
    for (std::size_t k = 0; k < 3; ++k) displacement[3 * i + k] = c.coords[3 * i + k] - c.old_mesh.coords[3 * i + k];
  }
  for (Index n : interior) roles[static_cast<std::size_t>(n)] = NodeRole::Free;
  const ElementSet elements = top_elements(c.old_mesh);
  const Edges edges = unique_edges(elements, static_cast<Index>(node_count));
  harmonic_displacement(roles, edges.ev2v, displacement);
  for (Index n : interior) {
    const std::size_t i = 3 * static_cast<std::size_t>(n);
    c.set(n, c.old_point(n) + Vec3{displacement[i], displacement[i + 1], displacement[i + 2]},
          PlacementMethod::VolumeHarmonic);
  }
}

std::vector<std::uint8_t> on_element_flags(const Mesh& mesh) {
  std::vector<std::uint8_t> on_element(mesh.node_count(), 0);
  for (const ElementBlock& b : mesh.blocks)
    for (Index n : b.nodes) on_element[static_cast<std::size_t>(n)] = 1;
  return on_element;
}

// The split for a `placed` flag per node; a node neither placed nor on an
// element goes to neither list.
template <class IsPlaced>
InteriorSplit split_nodes(std::size_t node_count, const std::vector<std::uint8_t>& on_element, IsPlaced is_placed) {
  InteriorSplit split;
  for (std::size_t i = 0; i < node_count; ++i) {
    if (is_placed(i))
      split.boundary.push_back(static_cast<Index>(i));
    else if (on_element[i])
      split.interior.push_back(static_cast<Index>(i));
  }
  return split;
}

bool needs_built_background(const Mesh& old_mesh, const ReassignOptions& options) {
  return options.interior == InteriorMethod::Background && old_mesh.top_dimension() >= 3 && !options.background;
}

// Of the nodes on model edges and vertices, the share that moved at or
// above which a change with a reach is taken for one that reaches every
// interior node, so the whole-volume background is worth building ahead.
constexpr double kGlobalChangeShare = 0.9;

// True when some four of the nodes are not coplanar: the first node, the
// one farthest from it, the one farthest from their line, and any fourth
// off their plane (exact orient3d). A false answer only sends the caller
// to the whole-volume placement, which is always possible.
bool spans_space(const Mesh& mesh, const std::vector<Index>& nodes) {
  if (nodes.size() < 4) return false;
  const Vec3 a = to_vec3(mesh.point(nodes[0]));
  std::size_t far = 0, off = 0;
  double far_d = 0, off_d = 0;
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    const double d = squared_norm(to_vec3(mesh.point(nodes[k])) - a);
    if (d > far_d) far_d = d, far = k;
  }
  if (far_d == 0) return false;
  const Vec3 u = to_vec3(mesh.point(nodes[far])) - a;
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    const double d = squared_norm(cross(u, to_vec3(mesh.point(nodes[k])) - a));
    if (d > off_d) off_d = d, off = k;
  }
  if (off_d == 0) return false;
  for (std::size_t k = 1; k < nodes.size(); ++k)
    if (orient3d(mesh.point(nodes[0]), mesh.point(nodes[far]), mesh.point(nodes[off]), mesh.point(nodes[k])) != Sign::Zero)
      return true;
  return false;
}

// The interior nodes within the change's reach (change_reach.h), placed by
// `options.interior` from the moved nodes and the anchors at the reach's
// edge; the others kept. False, with nothing placed, when the reach takes in
// every interior node: the whole-volume placement is then the same thing.
bool place_within_reach(PlacementContext& c, const ReassignOptions& options, const InteriorSplit& split) {
  const std::size_t node_count = c.old_mesh.node_count();
  std::vector<std::uint8_t> to_place(node_count, 0);
  for (Index n : split.interior) to_place[static_cast<std::size_t>(n)] = 1;
  const ElementSet elements = top_elements(c.old_mesh);
  const Csr n2e = nodes2elements(elements, static_cast<Index>(node_count));
  const auto for_neighbours = [&](std::size_t k, auto visit) {
    for (Index e : n2e.row(static_cast<Index>(k))) {
      const ElementType t = elements.type(e);
      const Index* v = elements.nodes(e);
      for (int l = 0; l < local_edge_count(t); ++l) {
        const auto& le = local_edge(t, l);
        const std::size_t a = static_cast<std::size_t>(v[le[0]]), b = static_cast<std::size_t>(v[le[1]]);
        if (a == k) visit(b);
        else if (b == k) visit(a);
      }
    }
  };
  const auto moved = [&](std::size_t k) { return c.displacement_length(static_cast<Index>(k)); };
  const ChangeReach reach = change_reach(
      node_count, options.reach, [&](std::size_t k) { return to_place[k] != 0; }, moved,
      [&](std::size_t k) { return c.old_point(static_cast<Index>(k)); }, for_neighbours);
  if (reach.everything()) return false;
  const std::vector<std::size_t> from = reach_interpolants(reach, moved, for_neighbours);
  InteriorSplit local;
  for (std::size_t k : from) local.boundary.push_back(static_cast<Index>(k));
  for (Index n : split.interior)
    if (reach.within(static_cast<std::size_t>(n))) local.interior.push_back(n);
  // Interpolants in one plane span no tetrahedron (it should not happen:
  // anchors surround what the reach got to); the whole volume's do.
  if (!local.interior.empty() && options.interior == InteriorMethod::Background && c.old_mesh.top_dimension() >= 3 &&
      !spans_space(c.old_mesh, local.boundary))
    return false;
  for (Index n : split.interior)
    if (!reach.within(static_cast<std::size_t>(n))) {
      c.set(n, c.old_point(n), PlacementMethod::Kept);
      ++c.interior_nodes_beyond_reach;
    }
  if (local.interior.empty()) return true;
  // The anchors among the interior nodes are set above, at zero
  // displacement, before anything reads them.
  if (options.interior == InteriorMethod::Harmonic || c.old_mesh.top_dimension() < 3) {
    place_harmonic(c, local.boundary, local.interior);
    return true;
  }
  const VolumeBackground background = volume_background(c.old_mesh.coords, local.boundary, local.interior);
  for (const BarycentricPlacement& p : background.placements)
    c.set(p.node, c.displaced(p.node, p), PlacementMethod::VolumeBackground);
  return true;
}

// The thread reads the old coordinates and its own copy of the split only.
std::optional<BackgroundAhead> build_ahead(const Mesh& old_mesh, InteriorSplit split) {
  if (split.interior.empty()) return std::nullopt;
  BackgroundAhead ahead;
  ahead.split = std::move(split);
  ahead.built = std::async(std::launch::async, [&coords = old_mesh.coords, split = ahead.split] {
    return volume_background(coords, split.boundary, split.interior);
  });
  return ahead;
}

// The background for the split the classification predicts: the vertex,
// edge and face steps place exactly the nodes on entities with geometry.
std::optional<BackgroundAhead> ahead_for_classification(const PlacementContext& c) {
  return build_ahead(c.old_mesh, split_nodes(c.old_mesh.node_count(), on_element_flags(c.old_mesh), [&](std::size_t i) {
                       const EntityKey& e = c.new_entities[i];
                       return e.dim >= 0 && e.dim <= 2 && c.new_model.has_geometry(e);
                     }));
}

}  // namespace

std::optional<BackgroundAhead> start_background_ahead(const PlacementContext& c, const ReassignOptions& options) {
  if (options.threads < 2 || options.reach > 0 || !needs_built_background(c.old_mesh, options)) return std::nullopt;
  return ahead_for_classification(c);
}

std::optional<BackgroundAhead> start_background_ahead_if_global(const PlacementContext& c, const ReassignOptions& options) {
  if (options.threads < 2 || options.reach == 0 || !needs_built_background(c.old_mesh, options)) return std::nullopt;
  std::size_t on_edges = 0, moved = 0;
  for (std::size_t i = 0; i < c.old_entities.size(); ++i) {
    if (c.old_entities[i].dim < 0 || c.old_entities[i].dim > 1 || !c.placed[i]) continue;
    ++on_edges;
    if (c.displacement_length(static_cast<Index>(i)) > 0) ++moved;
  }
  if (on_edges == 0 || static_cast<double>(moved) < kGlobalChangeShare * static_cast<double>(on_edges))
    return std::nullopt;
  return ahead_for_classification(c);
}

}  // namespace pam::reassign_detail

namespace pam {

std::optional<BackgroundAhead> start_background_ahead(const Mesh& old_mesh, const ReassignOptions& options) {
  // With a reach, whether the change takes in every interior node is known
  // only once its edges are placed (start_background_ahead_if_global).
  if (options.threads < 2 || options.reach > 0 || !reassign_detail::needs_built_background(old_mesh, options))
    return std::nullopt;
  std::vector<std::uint8_t> on_boundary_element(old_mesh.node_count(), 0);
  const int top = old_mesh.top_dimension();
  for (const ElementBlock& b : old_mesh.blocks)
    if (element_dimension(b.type) < top)
      for (Index n : b.nodes) on_boundary_element[static_cast<std::size_t>(n)] = 1;
  for (Index n : old_mesh.corners) on_boundary_element[static_cast<std::size_t>(n)] = 1;
  return reassign_detail::build_ahead(
      old_mesh, reassign_detail::split_nodes(old_mesh.node_count(), reassign_detail::on_element_flags(old_mesh),
                                             [&](std::size_t i) { return on_boundary_element[i] != 0; }));
}

}  // namespace pam

namespace pam::reassign_detail {

std::optional<VolumeBackground> place_interior_nodes(PlacementContext& c, const ReassignOptions& options,
                                                     std::optional<BackgroundAhead> ahead) {
  const std::size_t node_count = c.old_mesh.node_count();
  const std::vector<std::uint8_t> on_element = on_element_flags(c.old_mesh);
  InteriorSplit split = split_nodes(node_count, on_element, [&](std::size_t i) { return c.placed[i] != 0; });
  for (std::size_t i = 0; i < node_count; ++i)
    if (!c.placed[i] && !on_element[i]) c.set(static_cast<Index>(i), c.old_point(static_cast<Index>(i)), PlacementMethod::Kept);
  const std::vector<Index>& boundary = split.boundary;
  const std::vector<Index>& interior = split.interior;
  if (interior.empty()) return std::nullopt;

  if (options.interior == InteriorMethod::Keep) {
    for (Index n : interior) c.set(n, c.old_point(n), PlacementMethod::Kept);
    return std::nullopt;
  }
  if (options.reach > 0 && !options.background && place_within_reach(c, options, split)) return std::nullopt;
  switch (options.interior) {
    case InteriorMethod::Keep: break;
    case InteriorMethod::Harmonic:
      place_harmonic(c, boundary, interior);
      return std::nullopt;
    case InteriorMethod::Background: break;
  }

  // A planar or surface mesh has no volume to triangulate: its few interior
  // nodes (on entities without geometry) follow the harmonic extension.
  if (c.old_mesh.top_dimension() < 3) {
    place_harmonic(c, boundary, interior);
    return std::nullopt;
  }
  std::optional<VolumeBackground> built;
  const VolumeBackground* background = options.background;
  if (background) {
    bool same = background->placements.size() == interior.size();
    for (std::size_t k = 0; same && k < interior.size(); ++k) {
      const BarycentricPlacement& p = background->placements[k];
      same = p.node == interior[k];
      for (Index o : p.of) same = same && (o == kNoIndex || c.placed[static_cast<std::size_t>(o)]);
    }
    if (!same)
      throw_bad_input("background mesh does not fit", "", 0,
                      "it places other interior nodes than this mesh has (built with another mesh model?); delete "
                      "it to rebuild it");
  } else {
    // A background built ahead for another split (a prediction that missed)
    // is dropped; its error, if any, with it: the split found now decides.
    if (ahead && ahead->split == split)
      built = ahead->built.get();
    else
      built = volume_background(c.old_mesh.coords, boundary, interior);
    background = &*built;
  }
  for (const BarycentricPlacement& p : background->placements)
    c.set(p.node, c.displaced(p.node, p), PlacementMethod::VolumeBackground);
  return built;
}

}  // namespace pam::reassign_detail
