#pragma once
// What the smoother works on: the mesh's elements of top dimension (tets
// and hexes of a volume mesh; triangles and quads of a surface or planar
// mesh), their orientation frame and reference normals, and the adjacency
// the kernels walk (node -> elements, node -> edge neighbours), as CSR: of
// every node, or of the nodes of a region only.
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
  // The same element list, frame and normals, with the adjacency of the
  // flagged nodes only (#nodes flags): elements_of() and neighbours_of()
  // give empty lists for the others. Smoothing a region needs the
  // adjacency of the nodes that may move, so a region's domain costs in
  // proportion to the region, beside one pass over the elements (smooth.h).
  SmoothingDomain(const Mesh& mesh, const NodeConstraints& constraints, const std::vector<std::uint8_t>& adjacent);

  // Replaces the adjacency by that of the flagged nodes only, as the
  // constructor above builds it; the element list, frame and normals stay.
  // A node's elements are listed in domain order and its neighbours
  // ascending, whichever nodes are flagged, so a flagged node's lists are
  // the ones the whole-mesh domain gives it.
  void restrict_adjacency(const Mesh& mesh, const std::vector<std::uint8_t>& adjacent);

  OrientationFrame frame() const { return frame_; }
  std::size_t element_count() const { return elements_.size(); }
  const DomainElement& element(std::size_t e) const { return elements_[e]; }
  ElementView view(const Mesh& mesh, std::size_t e) const;

  // Elements around a node: node2elems_[node2elems_offsets_[n] .. [n+1]);
  // none for a node whose adjacency was not built.
  const Index* elements_of(Index node, std::size_t* count) const;
  // Nodes sharing an element edge with `node`, ascending.
  const Index* neighbours_of(Index node, std::size_t* count) const;

  // The mesh's node count when the domain was built.
  std::size_t node_count() const { return node2elems_offsets_.size() - 1; }

 private:
  // The element list, frame and normals.
  void build_elements(const Mesh& mesh, const NodeConstraints& constraints);
  // The adjacency of the flagged nodes (nullptr: of every node).
  void build_adjacency(const Mesh& mesh, const std::vector<std::uint8_t>* adjacent);

  OrientationFrame frame_ = OrientationFrame::Volume;
  std::vector<DomainElement> elements_;
  std::vector<Vec3> normals_;  // per element; Surface frame only
  std::vector<Index> node2elems_offsets_, node2elems_;
  std::vector<Index> node2neighbours_offsets_, node2neighbours_;
};

}  // namespace pam::smooth
