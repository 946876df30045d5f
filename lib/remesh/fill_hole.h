#pragma once
// One part of the region filled again: its boundary surface given to
// TetGen 1.5 as a piecewise linear complex and meshed by constrained
// Delaunay refinement (`-pYq`): -Y keeps every boundary triangle as it is
// (no Steiner point on the surface), so the filling conforms to the kept
// mesh and to the model's boundary triangles; -q the gate's radius-edge
// bound (and its dihedral bound as TetGen's); -m the sizes at the surface
// nodes, from the kept elements around, interpolated inside by TetGen. It
// runs through refine's child process (refine/tetgen_child.h), so TetGen
// dying on an input is a failure to report, not the tool's crash.
//
// A surface of several closed shells bounds cavities (a box's volume
// around a sphere's, filled whole): every shell but the outer one (its
// enclosed volume negative, the part being on the faces' positive side) is
// given to TetGen as a hole, a point a thousandth of its largest
// triangle's inradius behind it, so that TetGen does not fill it.
// A surface that crosses itself (surface_crossings.h) is refused before
// TetGen sees it. The filling is checked before it is used: every new tet positive
// (exact orient3d), every surface triangle a face of exactly one new tet,
// every other face of two, and the new tets' volume the part's (the
// signed volume its old tets enclose, which holds for inverted ones too,
// plus the part's volume_change where its surface was meshed again).

#include <array>
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "remesh/region.h"

namespace pam::remesh {

struct FillOptions {
  double radius_edge = 2.5;  // TetGen's -q bound
  double min_dihedral = 0;   // TetGen's -q /D bound when > 0
  // The crossing check looks at the pairs with a triangle that has a node
  // at or above this one (the surface remesh's new nodes): 0 checks every
  // pair; the old surface's own crossings are the region's to find
  // (remesh_region.h).
  Index check_from_node = 0;
};

struct HoleFilling {
  // Nodes are the mesh's (below first_new_node) or new ones, numbered from
  // first_new_node in the order of `new_points`.
  std::vector<double> new_points;  // 3 per new node
  std::vector<std::array<Index, 4>> tets;
  std::string switches;  // as given to TetGen
  std::string failure;   // empty when the filling is good
};

// `node_size`: one size per mesh node (read at the part's surface nodes).
HoleFilling fill_hole(const Mesh& mesh, const RegionPart& part, std::span<const double> node_size,
                      const FillOptions& options, Index first_new_node);

}  // namespace pam::remesh
