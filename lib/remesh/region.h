#pragma once
// The region remesh-region cuts out (paper §5.2.1, first paragraph): the
// failing tets grown by node rings, then grown again wherever a part of it
// would have a boundary TetGen cannot take as a hole to fill: an edge of
// its boundary surface used by more than two of its triangles (a pinched
// edge), or a boundary node whose triangles around it do not form one fan
// (a pinched vertex, two pieces of the region touching at a point, on the
// model's boundary as well as inside).
//
// The region is split into parts: its tets connected through faces that
// are no wall (tet_faces.h: no triangle element, the same ref on both
// sides). Each part is filled on its own, so interfaces between volumes and
// every boundary triangle stay exactly as they are, and the parts on the
// two sides of an interface conform through it by construction.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "remesh/tet_faces.h"

namespace pam::remesh {

struct RegionPart {
  Ref ref = 0;
  std::vector<Index> tets;  // ascending
  // The faces bounding the part, each as the part's tet there has it
  // (tet_face order: the part lies on its positive side).
  std::vector<std::array<Index, 3>> surface;
  // Wall faces with the part on both sides (a triangle element inside one
  // volume): kept inside the filling as well.
  std::vector<std::array<Index, 3>> embedded;
  // How much the volume the surface encloses grew when its model-face
  // triangles were meshed again (surface_remesh.h); 0 for the old surface,
  // which encloses the old tets' volume.
  double volume_change = 0;
};

struct Region {
  std::vector<std::uint8_t> in_region;  // per tet
  std::vector<RegionPart> parts;        // by their smallest tet
  std::int64_t pinched_edges = 0;       // pinches found (and grown over) on the way
  std::int64_t pinched_vertices = 0;
  std::int64_t enclosed_tets = 0;       // kept tets the region surrounded, taken in
  std::int64_t tets() const;
};

// Adds every tet with a node of the region, `rings` times.
void add_node_rings(const TetFaces& faces, const Mesh& mesh, std::vector<std::uint8_t>& in_region, int rings);

// The parts of `in_region` with their surfaces, grown until no kept tets
// are enclosed by the region (a component of them with no face on the
// domain boundary is taken in: TetGen would fill it) and the boundary of
// every part, and of the parts of one volume taken together, is a closed
// manifold surface (a whole mesh always is one where the mesh is a
// manifold; where growing changes nothing, the mesh itself is pinched and
// the region is left as it is).
Region manifold_region(const TetFaces& faces, const Mesh& mesh, std::vector<std::uint8_t> in_region);

}  // namespace pam::remesh
