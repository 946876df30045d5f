// Face nodes (§4.1, §4.1.1, Figure 5). The face's boundary nodes (on its
// edges and vertices) are placed already. The background method needs the
// old face in a plane: the face's mesh is projected onto its best-fit plane,
// which is a parameterisation only when no element folds over (every
// element keeps its orientation, exact orient2d). Then the boundary nodes
// are Delaunay-triangulated in that plane, each face node is located with
// its barycentric weights, the same weights over the boundary nodes' new
// positions place it, and it is projected onto the new face. A face that
// folds in every plane (a cylinder around a hole, a closed surface) is placed
// by a harmonic map over its own mesh, then projected likewise: of the
// change of (u, v) at its boundary nodes where both models parameterise it
// (face_harmonic_uv.h), else of their 3D displacement. So is a face whose
// old patch projects but whose new face does not (it wraps past that
// plane: bench/external's revolve swept from 90 to 300 degrees, whose
// collar the plane's interpolation folded), where both models parameterise
// it; with FaceMethod::Background the plane is kept there, as §4.1.1.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <map>

#include "core/parallel_chunks.h"
#include "geom/predicates.h"
#include "geom/vec3.h"
#include "mesh/topology.h"
#include "model/closest_point_tree.h"
#include "model/design_model.h"
#include "reassign/background_mesh.h"
#include "reassign/change_reach.h"
#include "reassign/face_harmonic_uv.h"
#include "reassign/harmonic_interior.h"
#include "reassign/placement_context.h"

namespace pam::reassign_detail {

namespace {

// The triangles and quads of one face.
struct FacePatch {
  std::vector<ElementType> types;
  std::vector<const Index*> elements;
};

// Unit axes of the best-fit plane of the points (the two largest principal
// directions of their covariance).
std::array<Vec3, 2> best_fit_axes(const std::vector<Vec3>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Vec3& p : points) mean += Eigen::Vector3d(p[0], p[1], p[2]);
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
  const Eigen::Vector3d a = eig.eigenvectors().col(2), b = eig.eigenvectors().col(1);
  return {Vec3{a[0], a[1], a[2]}, Vec3{b[0], b[1], b[2]}};
}

// Keeps the orientation of planar triangles seen one after the other:
// false from the first that is flat or turned against the first one.
class OneOrientation {
 public:
  bool keeps(const double* a, const double* b, const double* c) {
    const Sign s = orient2d(a, b, c);
    if (s == Sign::Zero) return false;
    const int si = s == Sign::Positive ? 1 : -1;
    if (sign_ == 0) sign_ = si;
    return si == sign_;
  }

 private:
  int sign_ = 0;
};

// True when the patch projected onto the plane keeps every element's
// orientation the same (all counter-clockwise or all clockwise, none flat).
// plane[local[n]]: node n in the plane.
bool projects_injectively(const FacePatch& patch, const std::vector<Index>& local,
                          const std::vector<std::array<double, 3>>& plane) {
  const auto at = [&](Index n) { return plane[static_cast<std::size_t>(local[static_cast<std::size_t>(n)])].data(); };
  OneOrientation orientation;
  for (std::size_t e = 0; e < patch.elements.size(); ++e) {
    const Index* v = patch.elements[e];
    const int corners = nodes_per_element(patch.types[e]);
    for (int k = 1; k + 1 < corners; ++k)
      if (!orientation.keeps(at(v[0]), at(v[k]), at(v[k + 1]))) return false;
  }
  return true;
}

// Whether the new face's geometry triangles, projected onto the old face's
// best-fit plane (axes), keep one orientation, none flat: then the plane is
// a parameterisation of the new face too. A face whose old patch projects
// one to one but whose new one wraps past it (a collar swept from 90 to 300
// degrees) does not, and displacements interpolated in that plane fold it
// when projected onto the new face. A composite face (several design faces,
// each triangulated its own way) is taken as projecting.
bool new_face_projects_injectively(const MeshModel& model, EntityKey face, const std::array<Vec3, 2>& axes) {
  const std::vector<int>& members = model.members(face);
  if (members.size() != 1) return true;
  const DesignModel& design = model.design();
  const Mesh& geometry = design.mesh();
  const auto at = [&](Index n) {
    const double* p = geometry.point(n);
    const Vec3 v{p[0], p[1], p[2]};
    return std::array<double, 2>{dot(v, axes[0]), dot(v, axes[1])};
  };
  OneOrientation orientation;
  for (const std::array<Index, 3>& t : design.face_triangles(members.front())) {
    const std::array<double, 2> a = at(t[0]), b = at(t[1]), d = at(t[2]);
    if (!orientation.keeps(a.data(), b.data(), d.data())) return false;
  }
  return true;
}

// Fewer face nodes than this per thread are not worth starting a thread for.
constexpr std::size_t kMinNodesPerThread = 256;

// The order to place `count` nodes (node_of(i)) in: along the Z-order curve
// of their old positions, so that their projections onto the old and new
// faces, each a search of a tree over the face's triangles, follow each
// other through the trees (on large meshes reassign spent much of its time
// waiting on those trees' memory: docs/reassign.md). Each node is placed
// from already placed nodes only, so the order does not change the result.
template <class NodeOf>
std::vector<Index> in_curve_order(const PlacementContext& c, std::size_t count, NodeOf node_of) {
  std::vector<Vec3> at(count);
  for (std::size_t i = 0; i < count; ++i) at[i] = c.old_point(node_of(i));
  return curve_order(at);
}

// Each local node's neighbours along `edges` (pairs of local indices),
// an edge listed as often as it appears.
Csr patch_adjacency(const std::vector<Index>& edges, std::size_t count) {
  Csr a;
  a.offsets.assign(count + 1, 0);
  for (Index n : edges) ++a.offsets[static_cast<std::size_t>(n) + 1];
  for (std::size_t k = 0; k < count; ++k) a.offsets[k + 1] += a.offsets[k];
  a.values.resize(edges.size());
  std::vector<Index> fill(a.offsets.begin(), a.offsets.end() - 1);
  for (std::size_t e = 0; e + 1 < edges.size(); e += 2) {
    a.values[static_cast<std::size_t>(fill[static_cast<std::size_t>(edges[e])]++)] = edges[e + 1];
    a.values[static_cast<std::size_t>(fill[static_cast<std::size_t>(edges[e + 1])]++)] = edges[e];
  }
  return a;
}

// True when three of the nodes are not collinear in the face's plane
// (at(n): its point there): the first, the farthest from it, and any off
// their line (exact orient2d).
template <class At>
bool spans_plane(const std::vector<Index>& nodes, At at) {
  if (nodes.size() < 3) return false;
  const double* a = at(nodes[0]);
  std::size_t far = 0;
  double far_d = 0;
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    const double* p = at(nodes[k]);
    const double d = (p[0] - a[0]) * (p[0] - a[0]) + (p[1] - a[1]) * (p[1] - a[1]);
    if (d > far_d) far_d = d, far = k;
  }
  if (far_d == 0) return false;
  for (std::size_t k = 1; k < nodes.size(); ++k)
    if (orient2d(a, at(nodes[far]), at(nodes[k])) != Sign::Zero) return true;
  return false;
}

}  // namespace

void place_face_nodes(PlacementContext& c, int threads, std::size_t* faces_background, std::size_t* faces_harmonic,
                      bool uv_where_the_plane_fails) {
  std::map<int, FacePatch> patches;  // by old face id
  for (ElementType t : {ElementType::Triangle, ElementType::Quadrilateral}) {
    const ElementBlock& block = c.old_mesh.block(t);
    for (std::size_t e = 0; e < block.size(); ++e) {
      FacePatch& p = patches[block.refs[e]];
      p.types.push_back(t);
      p.elements.push_back(block.element(e));
    }
  }

  // Per face, its nodes in ascending order and each one's index among them
  // (kNoIndex off the face): arrays the size of the face, not of the mesh.
  std::vector<Index> local(c.old_mesh.node_count(), kNoIndex);
  std::vector<Index> nodes;
  for (const auto& [face_id, patch] : patches) {
    for (Index n : nodes) local[static_cast<std::size_t>(n)] = kNoIndex;
    nodes.clear();
    const EntityKey old_face{2, face_id};
    for (std::size_t e = 0; e < patch.elements.size(); ++e)
      for (int k = 0; k < nodes_per_element(patch.types[e]); ++k) {
        const Index n = patch.elements[e][k];
        if (local[static_cast<std::size_t>(n)] != kNoIndex) continue;
        local[static_cast<std::size_t>(n)] = 0;
        nodes.push_back(n);
      }
    std::sort(nodes.begin(), nodes.end());
    for (std::size_t k = 0; k < nodes.size(); ++k) local[static_cast<std::size_t>(nodes[k])] = static_cast<Index>(k);
    const auto local_of = [&](Index n) { return static_cast<std::size_t>(local[static_cast<std::size_t>(n)]); };

    // Nodes of the face: to place (on this face, with geometry) or placed.
    std::vector<Index> boundary, inner;
    for (Index n : nodes) {
      const std::size_t i = static_cast<std::size_t>(n);
      if (c.placed[i])
        boundary.push_back(n);
      else if (c.old_entities[i] == old_face && c.new_model.has_geometry(c.new_entities[i]))
        inner.push_back(n);
    }
    if (inner.empty()) continue;
    const EntityKey new_face = c.new_entities[static_cast<std::size_t>(inner.front())];

    std::vector<Vec3> points;
    points.reserve(nodes.size());
    for (Index n : nodes) points.push_back(c.old_point(n));
    const std::array<Vec3, 2> axes = best_fit_axes(points);
    std::vector<std::array<double, 3>> plane(nodes.size());  // (x, y, 0) in the face's plane, by local index
    for (std::size_t k = 0; k < nodes.size(); ++k) plane[k] = {dot(points[k], axes[0]), dot(points[k], axes[1]), 0};

    std::vector<Index> edges;  // local index pairs, an edge once per element that has it
    for (std::size_t e = 0; e < patch.elements.size(); ++e)
      for (int k = 0; k < local_edge_count(patch.types[e]); ++k) {
        const auto& le = local_edge(patch.types[e], k);
        edges.push_back(static_cast<Index>(local_of(patch.elements[e][le[0]])));
        edges.push_back(static_cast<Index>(local_of(patch.elements[e][le[1]])));
      }

    // With a reach (change_reach.h), the face nodes it gets to are placed
    // from the moved nodes and the anchors at its edge, the rest projected
    // from their old position; `inner` keeps the former, `beyond` the latter.
    std::vector<Index> beyond, from_nodes = boundary;
    if (c.reach > 0) {
      const Csr adjacency = patch_adjacency(edges, nodes.size());
      std::vector<std::uint8_t> to_place(nodes.size(), 0);
      for (Index n : inner) to_place[local_of(n)] = 1;
      const auto for_neighbours = [&](std::size_t k, auto visit) {
        for (Index j : adjacency.row(static_cast<Index>(k))) visit(static_cast<std::size_t>(j));
      };
      const auto moved = [&](std::size_t k) { return c.displacement_length(nodes[k]); };
      const ChangeReach reach = change_reach(
          nodes.size(), c.reach, [&](std::size_t k) { return to_place[k] != 0; }, moved,
          [&](std::size_t k) { return points[k]; }, for_neighbours);
      if (!reach.everything()) {
        std::vector<Index> from, within, outside;
        for (std::size_t k : reach_interpolants(reach, moved, for_neighbours)) from.push_back(nodes[k]);
        for (Index n : inner) (reach.within(local_of(n)) ? within : outside).push_back(n);
        // Interpolants on one line span no triangle (anchors surround what
        // the reach got to, so it should not happen): the whole face's then.
        if (within.empty() || spans_plane(from, [&](Index n) { return plane[local_of(n)].data(); })) {
          from_nodes = std::move(from);
          inner = std::move(within);
          beyond = std::move(outside);
          c.face_nodes_beyond_reach += beyond.size();
        }
      }
    }
    // Nodes beyond the reach, once those within it have read their (zero)
    // displacement: their old point onto the new face.
    const auto place_beyond = [&](PlacementMethod method) {
      const std::vector<Index> order = in_curve_order(c, beyond.size(), [&](std::size_t i) { return beyond[i]; });
      parallel_chunks(beyond.size(), threads, kMinNodesPerThread, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t k = b; k < e; ++k) {
          const Index n = beyond[static_cast<std::size_t>(order[k])];
          c.set(n, c.on_new_geometry(n, c.new_model.project(new_face, c.old_point(n)).point), method);
        }
      });
    };

    std::vector<NodeRole> roles(nodes.size(), NodeRole::Ignored);
    const bool planar = from_nodes.size() >= 3 && projects_injectively(patch, local, plane);
    // The old patch is planar but the new face is not in that plane: its
    // (u, v) map where both models parameterise it (a whole face's, as
    // below), else the plane as before.
    if (planar && uv_where_the_plane_fails && beyond.empty() &&
        !new_face_projects_injectively(c.new_model, new_face, axes)) {
      for (Index n : boundary) roles[local_of(n)] = NodeRole::Known;
      for (Index n : inner) roles[local_of(n)] = NodeRole::Free;
      if (place_face_harmonic_uv(c, old_face, new_face, nodes, roles, edges, threads)) {
        ++*faces_harmonic;
        continue;
      }
      std::fill(roles.begin(), roles.end(), NodeRole::Ignored);
    }
    if (planar) {
      std::vector<std::array<double, 2>> bpts, ipts;
      for (Index n : from_nodes) bpts.push_back({plane[local_of(n)][0], plane[local_of(n)][1]});
      for (Index n : inner) ipts.push_back({plane[local_of(n)][0], plane[local_of(n)][1]});
      // Each node is placed from placed nodes only, and projection is
      // thread-safe: the nodes go in chunks on `threads` threads.
      const std::vector<BarycentricPlacement> placements =
          inner.empty() ? std::vector<BarycentricPlacement>{} : triangle_background(bpts, from_nodes, ipts, inner);
      const std::vector<Index> order = in_curve_order(c, placements.size(), [&](std::size_t i) { return placements[i].node; });
      parallel_chunks(placements.size(), threads, kMinNodesPerThread, [&](std::size_t b, std::size_t e, int) {
        for (std::size_t k = b; k < e; ++k) {
          const BarycentricPlacement& p = placements[static_cast<std::size_t>(order[k])];
          const Vec3 x = c.displaced(p.node, p);
          c.set(p.node, c.on_new_geometry(p.node, c.new_model.project(new_face, x).point),
                PlacementMethod::FaceBackground);
        }
      });
      place_beyond(PlacementMethod::FaceBackground);
      ++*faces_background;
      continue;
    }

    // In the face's (u, v) where both models give them, over the whole face
    // (the reach is not applied there); else in 3D.
    if (beyond.empty()) {
      for (Index n : boundary) roles[local_of(n)] = NodeRole::Known;
      for (Index n : inner) roles[local_of(n)] = NodeRole::Free;
      if (place_face_harmonic_uv(c, old_face, new_face, nodes, roles, edges, threads)) {
        ++*faces_harmonic;
        continue;
      }
    }
    for (Index n : boundary) roles[local_of(n)] = NodeRole::Known;
    for (Index n : beyond) roles[local_of(n)] = NodeRole::Known;
    for (Index n : inner) roles[local_of(n)] = NodeRole::Free;
    std::vector<double> displacement(3 * nodes.size(), 0.0);
    for (Index n : boundary) {
      const std::size_t l = local_of(n);
      const Vec3 d = Vec3{c.coords[3 * n], c.coords[3 * n + 1], c.coords[3 * n + 2]} - c.old_point(n);
      for (std::size_t k = 0; k < 3; ++k) displacement[3 * l + k] = d[k];
    }
    harmonic_displacement(roles, edges, displacement);
    const std::vector<Index> order = in_curve_order(c, inner.size(), [&](std::size_t i) { return inner[i]; });
    parallel_chunks(inner.size(), threads, kMinNodesPerThread, [&](std::size_t b, std::size_t e, int) {
      for (std::size_t k = b; k < e; ++k) {
        const Index n = inner[static_cast<std::size_t>(order[k])];
        const std::size_t i = 3 * local_of(n);
        const Vec3 x = c.old_point(n) + Vec3{displacement[i], displacement[i + 1], displacement[i + 2]};
        c.set(n, c.on_new_geometry(n, c.new_model.project(new_face, x).point), PlacementMethod::FaceHarmonic);
      }
    });
    place_beyond(PlacementMethod::FaceHarmonic);
    ++*faces_harmonic;
  }
}

}  // namespace pam::reassign_detail
