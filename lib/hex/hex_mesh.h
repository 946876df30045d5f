#pragma once
// An editable hexahedral mesh (paper §5.2.2): hexes, the boundary quads and
// model-edge elements on them, model vertices, and each node's entity
// (ARCHITECTURE §2.2), in arrays that sheet removal and sheet split edit in
// place. Node ids stay stable while it is edited: a split appends nodes, a
// removal marks the merged ones dead; to_mesh() numbers the survivors
// densely (only a tool that removes nodes compacts, §2.6).
//
// Each node carries its origin, the mix of input nodes it stands for (an
// input node: itself with weight 1; a split node: the mix of its edge's two
// ends), and each element the input element it is (cell order) or none,
// so that the lineage of any sequence of edits is read off at the end.

#include <array>
#include <cstdint>
#include <vector>

#include "geom/vec3.h"
#include "mesh/mesh.h"

namespace pam::hex {

// A node's model entity: dimension 0..3 and the mesh-model id.
struct NodeEntity {
  int dim = 3;
  Ref id = 0;
  friend bool operator==(const NodeEntity&, const NodeEntity&) = default;
  friend auto operator<=>(const NodeEntity&, const NodeEntity&) = default;
};

// What an output node is made of in the input: nodes and weights summing to 1.
struct NodeOrigin {
  std::vector<Index> nodes;
  std::vector<double> weights;
  Index element = kNoIndex;  // input element (cell order) a split node was placed in; kNoIndex otherwise
};

struct HexMesh {
  std::vector<Vec3> points;
  std::vector<Ref> node_refs;
  std::vector<NodeEntity> entities;
  std::vector<std::uint8_t> alive;  // 0: merged away by a removal
  std::vector<NodeOrigin> origins;
  // A removed input node: the node it was merged into (followed through
  // later merges by representative()).
  std::vector<Index> merged_into;  // per node; kNoIndex for a node not merged

  std::vector<std::array<Index, 8>> hexes;  // VTK order
  std::vector<Ref> hex_refs;
  std::vector<Index> hex_source;  // input cell index, kNoIndex when created
  std::vector<std::array<Index, 4>> quads;
  std::vector<Ref> quad_refs;
  std::vector<Index> quad_source;
  std::vector<std::array<Index, 2>> edges;
  std::vector<Ref> edge_refs;
  std::vector<Index> edge_source;
  // False when the input had no edge elements and the model edges above
  // were derived: they guide the edits but are not written.
  bool edges_written = true;
  std::vector<Index> corners;  // nodes that are model vertices (node ref = vertex id)

  Index input_nodes = 0;
  Index input_elements = 0;

  std::size_t node_count() const { return points.size(); }
  // A new node at p on entity e, made of `origin`; returns its id.
  Index add_node(const Vec3& p, NodeEntity e, NodeOrigin origin);
  // The live node that `n` was merged into, through every merge.
  Index representative(Index n) const;
};

// The hex mesh of `mesh`: hexes, quadrilaterals, edges and corners; node
// entities from node_classification. Throws BadInput naming `source` for a
// mesh with tetrahedra or triangles, or with no hexahedra: the sheet
// operations are defined on all-hex meshes only.
HexMesh hex_mesh_from(const Mesh& mesh, const std::string& source);

// The mesh, compacted: live nodes in id order, then hexes, quads and edges
// as they are. old_to_new (optional) gets each node's new id (kNoIndex for
// a dead one). Point and cell data are not carried (the elements changed).
Mesh to_mesh(const HexMesh& h, std::vector<Index>* old_to_new = nullptr);

}  // namespace pam::hex
