#pragma once
// The mesh: flat arrays, one block per element type, 0-based node indices.
// Node order inside an element follows VTK/MEDIT (they agree for these types).
// Per-format ordering and 1-based indices live only inside lib/io.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pam {

// 32-bit local indices (node and element positions in their arrays).
using Index = std::int32_t;
constexpr Index kNoIndex = -1;

// Refs as MEDIT/MMG use them: an element's ref is the model entity it lies in
// or on; a node's ref is its model vertex id when it is a corner.
using Ref = std::int32_t;

enum class ElementType : int { Edge = 0, Triangle = 1, Quadrilateral = 2, Tetrahedron = 3, Hexahedron = 4 };
constexpr int kElementTypeCount = 5;
constexpr std::array<ElementType, kElementTypeCount> kAllElementTypes = {
    ElementType::Edge, ElementType::Triangle, ElementType::Quadrilateral, ElementType::Tetrahedron,
    ElementType::Hexahedron};

constexpr int nodes_per_element(ElementType t) {
  switch (t) {
    case ElementType::Edge: return 2;
    case ElementType::Triangle: return 3;
    case ElementType::Quadrilateral: return 4;
    case ElementType::Tetrahedron: return 4;
    case ElementType::Hexahedron: return 8;
  }
  return 0;
}

// Topological dimension of the element itself.
constexpr int element_dimension(ElementType t) {
  switch (t) {
    case ElementType::Edge: return 1;
    case ElementType::Triangle:
    case ElementType::Quadrilateral: return 2;
    case ElementType::Tetrahedron:
    case ElementType::Hexahedron: return 3;
  }
  return 0;
}

// "edge", "triangle", "quadrilateral", "tetrahedron", "hexahedron".
const char* element_type_name(ElementType t);
// Plural keys used in reports: "edges", "triangles", ...
const char* element_type_plural(ElementType t);
std::optional<ElementType> element_type_from_name(const std::string& name);

// One block of elements of a single type.
// nodes: #elements * nodes_per_element(type) node indices
// refs:  #elements refs
struct ElementBlock {
  ElementType type = ElementType::Edge;
  std::vector<Index> nodes;
  std::vector<Ref> refs;

  std::size_t size() const { return refs.size(); }
  bool empty() const { return refs.empty(); }
  int stride() const { return nodes_per_element(type); }
  const Index* element(std::size_t e) const { return nodes.data() + e * stride(); }
  Index* element(std::size_t e) { return nodes.data() + e * stride(); }
  void add(const Index* element_nodes, Ref ref);
  void clear() { nodes.clear(); refs.clear(); }
};

// A named array of values carried through the tools (VTK point or cell data,
// quality metrics, lineage). Cell arrays are laid out over all elements in
// block order: edges, triangles, quadrilaterals, tetrahedra, hexahedra.
struct DataArray {
  std::string name;
  int components = 1;
  bool integer = false;  // written as int in VTK when true
  std::vector<double> values;
};

// A gmsh model entity as MSH 4.1 $Entities gives it.
struct MshEntity {
  int dim = 0;
  int tag = 0;
  std::array<double, 6> bbox{};  // min xyz, max xyz (a point for dim 0)
  std::vector<int> physical_tags;
  std::vector<int> bounding;  // signed tags of dim-1 entities (empty for points)
};

// What MSH 4.1 input adds: the entity hierarchy and node classification.
struct MshModel {
  std::vector<MshEntity> entities;          // all dims, in file order
  std::vector<std::int8_t> node_entity_dim;  // per node; -1 when unknown
  std::vector<std::int32_t> node_entity_tag; // per node; 0 when unknown
  // per node (u, v); NaN where the file gave none (volume nodes, or no
  // Mesh.SaveParametric). Edge nodes have u only (v NaN).
  std::vector<double> node_param;
  bool has_parametric = false;
};

// Node n's (u, v) on MSH entity `face` from an MshModel's node arrays (or
// views of them): when the file put n on that face and gave both values.
std::optional<std::array<double, 2>> msh_face_parameter(std::span<const std::int8_t> node_entity_dim,
                                                        std::span<const std::int32_t> node_entity_tag,
                                                        std::span<const double> node_param, Index n, int face);

struct Mesh {
  // Spatial dimension as the file stated it (2 or 3). Coordinates are always
  // stored with three components; z is 0 for 2D meshes.
  int dimension = 3;
  std::vector<double> coords;  // #nodes * 3
  std::vector<Ref> node_refs;  // #nodes

  std::array<ElementBlock, kElementTypeCount> blocks{
      ElementBlock{ElementType::Edge, {}, {}}, ElementBlock{ElementType::Triangle, {}, {}},
      ElementBlock{ElementType::Quadrilateral, {}, {}}, ElementBlock{ElementType::Tetrahedron, {}, {}},
      ElementBlock{ElementType::Hexahedron, {}, {}}};

  std::vector<Index> corners;             // nodes that are model vertices (MEDIT Corners, VTK_VERTEX)
  std::vector<Index> required_vertices;   // MEDIT RequiredVertices
  std::vector<Index> ridges;              // MEDIT Ridges: indices into the edge block

  std::vector<DataArray> point_data;  // extra per-node arrays (not medit:ref)
  std::vector<DataArray> cell_data;   // extra per-element arrays (not medit:ref)

  std::optional<MshModel> msh;  // present only for MSH input

  std::size_t node_count() const { return node_refs.size(); }
  std::size_t element_count() const;
  ElementBlock& block(ElementType t) { return blocks[static_cast<int>(t)]; }
  const ElementBlock& block(ElementType t) const { return blocks[static_cast<int>(t)]; }
  // Offset of a block's first element in the all-elements (cell data) order.
  std::size_t cell_offset(ElementType t) const;

  const double* point(Index n) const { return coords.data() + 3 * static_cast<std::size_t>(n); }
  double* point(Index n) { return coords.data() + 3 * static_cast<std::size_t>(n); }
  Index add_node(double x, double y, double z, Ref ref = 0);

  // Highest-dimensional element type present (tets/hexes: 3, tris/quads: 2).
  int top_dimension() const;

  const DataArray* find_point_data(const std::string& name) const;
  const DataArray* find_cell_data(const std::string& name) const;
  // Adds or replaces an array by name.
  void set_point_data(DataArray a);
  void set_cell_data(DataArray a);
};

}  // namespace pam
