#pragma once
// What the smoother works on: the mesh's elements of top dimension (tets
// and hexes of a volume mesh; triangles and quads of a surface or planar
// mesh), their orientation frame and reference normals, and the adjacency
// the kernels walk (node -> elements, node -> edge neighbours), as CSR.
// Lower-dimensional elements (boundary triangles of a tet mesh, edges) only
// classify nodes; they follow their nodes and are not measured.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "smooth/element_shape.h"
#include "smooth/node_constraints.h"

namespace pam::smooth {

struct DomainElement {
  ElementType type = ElementType::Tetrahedron;
  Index index = 0;  // position in mesh.block(type)
};

class SmoothingDomain {
 public:
  // Builds the element list and adjacency of `mesh`. For surface meshes the
  // reference normal of each element is the mean of its nodes' surface
  // normals (constraints.direction), signed per face ref so that most
  // elements of that face are positively oriented; an element without a
  // Surface node keeps its own normal at construction. Throws BadInput
  // when the mesh has no triangles, quadrilaterals, tetrahedra or hexahedra.
  SmoothingDomain(const Mesh& mesh, const NodeConstraints& constraints);

  OrientationFrame frame() const { return frame_; }
  std::size_t element_count() const { return elements_.size(); }
  const DomainElement& element(std::size_t e) const { return elements_[e]; }
  ElementView view(const Mesh& mesh, std::size_t e) const;

  // Elements around a node: node2elems_[node2elems_offsets_[n] .. [n+1]).
  const Index* elements_of(Index node, std::size_t* count) const;
  // Nodes sharing an element edge with `node`, ascending.
  const Index* neighbours_of(Index node, std::size_t* count) const;

  // The mesh's node count when the domain was built.
  std::size_t node_count() const { return node2elems_offsets_.size() - 1; }

 private:
  OrientationFrame frame_ = OrientationFrame::Volume;
  std::vector<DomainElement> elements_;
  std::vector<Vec3> normals_;  // per element; Surface frame only
  std::vector<Index> node2elems_offsets_, node2elems_;
  std::vector<Index> node2neighbours_offsets_, node2neighbours_;
};

}  // namespace pam::smooth
