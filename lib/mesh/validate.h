#pragma once
// Validation of a mesh against the invariants of ARCHITECTURE §5: node
// indices in range, no repeated node in an element, no inverted or
// degenerate element (exact predicates), conformity (each interior face shared
// by exactly two elements), and a manifold boundary. The report counts each
// problem and keeps the first few offenders so a tool can name them; it never
// throws for a bad mesh (that is what it is for).

#include <array>
#include <cstddef>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

// An element by its block and its index in that block.
struct ElementId {
  ElementType type = ElementType::Edge;
  Index index = kNoIndex;
  bool operator==(const ElementId&) const = default;
};

// How many offenders each finding keeps.
constexpr std::size_t kFindingsListed = 8;

template <class Id>
struct Findings {
  std::size_t count = 0;
  std::vector<Id> first;  // the first kFindingsListed offenders, in mesh order

  void add(const Id& id) {
    ++count;
    if (first.size() < kFindingsListed) first.push_back(id);
  }
  bool empty() const { return count == 0; }
};

// The nodes of a face (triangle: the fourth is kNoIndex; an edge of a 2D
// element: the last two are), in the orientation of its first element.
using FaceNodes = std::array<Index, 4>;
using EdgeNodes = std::array<Index, 2>;

struct Validation {
  // True when triangles and quads were checked as planar (Mesh::dimension
  // == 2: orient2d, so clockwise is inverted); false: as surface elements
  // in 3D (only degeneracy is defined).
  bool planar = false;

  // Element checks, every block.
  Findings<ElementId> out_of_range;    // a node index outside [0, #nodes)
  Findings<ElementId> repeated_nodes;  // one node twice in an element
  // Tets: orient3d < 0. Hexes: one of the eight corner tets (a corner and
  // its three neighbours, as Verdict's hex Jacobian takes them) < 0. Planar
  // triangles: orient2d < 0; planar quads: a corner with orient2d < 0.
  Findings<ElementId> inverted;
  // Zero instead of negative above (and nothing negative); surface
  // triangles and quads in 3D: three corners collinear; edges: both ends at
  // one point.
  Findings<ElementId> degenerate;

  // Conformity of the top-dimension elements (volumes; 2D elements of a
  // planar mesh). Skipped when any index is out of range.
  Findings<FaceNodes> nonmanifold_faces;  // a face (side) of three or more elements
  // A hex face split into two tet faces (a tet-hex interface without
  // pyramids): each piece looks like boundary, so it is checked for here.
  Findings<FaceNodes> nonconforming_faces;
  // Boundary faces with no boundary element on them (a triangle/quad for a
  // volume mesh, an edge element for a planar mesh). Allowed in a file, so
  // not counted by valid(), but tools that keep refs need to know.
  Findings<FaceNodes> unreferenced_boundary_faces;
  // Boundary elements (triangles/quads of a volume mesh, edges of a planar
  // mesh) that are no face of any top-dimension element.
  Findings<ElementId> detached_boundary_elements;

  // The boundary surface: the boundary faces of a volume mesh, or the
  // triangles and quads themselves of a surface mesh in 3D. An edge of more
  // than two of its faces (a volume boundary edge in other than two), and a
  // node whose faces form more than one fan (two cones touching at a tip).
  // For a planar mesh the boundary is curves: a node on more than two
  // boundary sides is a non-manifold vertex.
  Findings<EdgeNodes> nonmanifold_edges;
  Findings<Index> nonmanifold_vertices;

  // No finding except unreferenced_boundary_faces.
  bool valid() const;
};

Validation validate(const Mesh& mesh);
// The element checks alone (index range, repeats, inversion, degeneracy),
// for a mesh that only moved the nodes of another: conformity and the
// boundary depend on the connectivity alone, so they are the other's. On
// up to `threads` threads; the same findings for any count.
Validation validate_elements(const Mesh& mesh, int threads = 1);

}  // namespace pam
