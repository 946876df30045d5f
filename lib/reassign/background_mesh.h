#pragma once
// The background meshes of §4.1.1 (Figure 5): a Delaunay triangulation of the
// nodes already placed (a face's boundary nodes in a planar
// parameterisation of the old face; the boundary nodes of the whole volume
// mesh in space), and, for every node still to place, the triangle or tet of
// that triangulation containing it with its barycentric coordinates. The
// same weights over the boundary nodes' new positions place the node on the
// new model. The triangulations depend on the old mesh only, so they are
// built once and reused for every variant (background_file.h).
//
// CGAL's Delaunay triangulations (exact predicates) live in background_mesh.cpp only.

#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

// A node placed as a weighted sum of other nodes: a triangle's three (the
// fourth slot kNoIndex, weight 0) or a tet's four. Weights sum to 1; a node
// outside the triangulation (it should not happen for a node inside its face
// or volume, but rounding can put one there) gets the extrapolated weights of
// the nearest hull element, some of them negative.
struct BarycentricPlacement {
  Index node = kNoIndex;
  std::array<Index, 4> of{kNoIndex, kNoIndex, kNoIndex, kNoIndex};
  std::array<double, 4> weights{0, 0, 0, 0};
};

struct VolumeBackground {
  std::vector<std::array<Index, 4>> tets;         // #T Delaunay tets over boundary nodes (mesh node indices)
  std::vector<BarycentricPlacement> placements;   // one per interior node, in the order they were given
};

// coords: 3 * #nodes old positions. boundary_nodes: the triangulated nodes
// (at least four, not all coplanar, else BadInput); interior_nodes: the nodes
// to locate.
VolumeBackground volume_background(const std::vector<double>& coords, const std::vector<Index>& boundary_nodes,
                                   const std::vector<Index>& interior_nodes);

// The planar version, for one face: points in the face's parameter plane.
// boundary_points[k] is node boundary_nodes[k]; likewise for the interior.
// Needs three boundary points not all collinear (else BadInput).
std::vector<BarycentricPlacement> triangle_background(const std::vector<std::array<double, 2>>& boundary_points,
                                                      const std::vector<Index>& boundary_nodes,
                                                      const std::vector<std::array<double, 2>>& interior_points,
                                                      const std::vector<Index>& interior_nodes);

// sum_k weights[k] * coords[of[k]]: where a placement puts its node.
std::array<double, 3> placed_point(const BarycentricPlacement& p, const std::vector<double>& coords);

}  // namespace pam
