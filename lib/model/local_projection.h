#pragma once
// Projection by walking from a known piece of an entity's discrete geometry
// instead of searching a tree: smoothing projects every trial position of a
// node, each a small step from where the node was last projected, and on a
// fine geometry mesh a tree descent (a few thousand instructions) costs far
// more than checking the start triangle and, rarely, a neighbour or two.
//
// The walk stops where the closest point lies inside a triangle (or segment)
// or on an edge that no neighbour improves: a local minimum of the distance.
// It is the global closest point whenever the query lies on the plane of
// the triangle it ends in (a tangent step that stays on its triangle), and
// otherwise close to it for queries near the surface; callers that cannot
// accept a local answer use the tree (DesignModel::project without `near`).

#include <array>
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "model/design_model.h"

namespace pam {

// Where the closest point of a triangle lies: its interior, the edge
// opposite corner k (EdgeOpposite0 + k), or corner k (Corner0 + k).
enum class TriangleRegion { Inside, EdgeOpposite0, EdgeOpposite1, EdgeOpposite2, Corner0, Corner1, Corner2 };

// Closest point of triangle (a, b, c) to p, and the region it falls in.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, TriangleRegion* region);

// Closest point of segment (a, b) to p; *end is -1 when it is a, +1 when
// it is b, 0 between (a degenerate segment gives a).
Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b, int* end);

// For each triangle, the triangle across the edge opposite each corner
// (kNoIndex on the border, or where an edge is shared by more than two).
std::vector<std::array<Index, 3>> triangle_neighbours(std::span<const std::array<Index, 3>> triangles);

struct WalkResult {
  bool found = false;  // false: the walk gave up (it reached the border or ran out of steps)
  Vec3 point{0, 0, 0};
  Index piece = kNoIndex;  // the triangle or segment the point is on
};

// Walks from triangle `start` over `triangles` (node indices into `coords`, three per node)
// to a local minimum of the distance to p, at most max_steps triangles.
// When the walk reaches the border, it gives up: the closest point may be
// on another part of the border, which only a global search can tell.
WalkResult walk_to_closest_on_triangles(std::span<const double> coords, std::span<const std::array<Index, 3>> triangles,
                                        std::span<const std::array<Index, 3>> neighbours, Index start,
                                        const Vec3& p, int max_steps = 8);

// The same along a polyline (node indices into `coords`, segment i joining
// polyline[i] and polyline[i + 1]); a closed polyline repeats its first node
// at the end and wraps around.
WalkResult walk_to_closest_on_polyline(std::span<const double> coords, const std::vector<Index>& polyline, Index start,
                                       const Vec3& p, int max_steps = 8);

}  // namespace pam
