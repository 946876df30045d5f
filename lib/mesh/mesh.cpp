#include "mesh/mesh.h"

#include <algorithm>
#include <cmath>

namespace pam {

const char* element_type_name(ElementType t) {
  switch (t) {
    case ElementType::Edge: return "edge";
    case ElementType::Triangle: return "triangle";
    case ElementType::Quadrilateral: return "quadrilateral";
    case ElementType::Tetrahedron: return "tetrahedron";
    case ElementType::Hexahedron: return "hexahedron";
  }
  return "?";
}

const char* element_type_plural(ElementType t) {
  switch (t) {
    case ElementType::Edge: return "edges";
    case ElementType::Triangle: return "triangles";
    case ElementType::Quadrilateral: return "quadrilaterals";
    case ElementType::Tetrahedron: return "tetrahedra";
    case ElementType::Hexahedron: return "hexahedra";
  }
  return "?";
}

std::optional<ElementType> element_type_from_name(const std::string& name) {
  for (ElementType t : kAllElementTypes)
    if (name == element_type_name(t) || name == element_type_plural(t)) return t;
  return std::nullopt;
}

void ElementBlock::add(const Index* element_nodes, Ref ref) {
  nodes.insert(nodes.end(), element_nodes, element_nodes + stride());
  refs.push_back(ref);
}

std::size_t Mesh::element_count() const {
  std::size_t n = 0;
  for (const auto& b : blocks) n += b.size();
  return n;
}

std::size_t Mesh::cell_offset(ElementType t) const {
  std::size_t off = 0;
  for (ElementType u : kAllElementTypes) {
    if (u == t) return off;
    off += block(u).size();
  }
  return off;
}

Index Mesh::add_node(double x, double y, double z, Ref ref) {
  coords.push_back(x);
  coords.push_back(y);
  coords.push_back(z);
  node_refs.push_back(ref);
  return static_cast<Index>(node_refs.size() - 1);
}

int Mesh::top_dimension() const {
  int d = 0;
  for (const auto& b : blocks)
    if (!b.empty()) d = std::max(d, element_dimension(b.type));
  return d;
}

const DataArray* Mesh::find_point_data(const std::string& name) const {
  for (const auto& a : point_data)
    if (a.name == name) return &a;
  return nullptr;
}

const DataArray* Mesh::find_cell_data(const std::string& name) const {
  for (const auto& a : cell_data)
    if (a.name == name) return &a;
  return nullptr;
}

static void set_array(std::vector<DataArray>& arrays, DataArray a) {
  for (auto& b : arrays)
    if (b.name == a.name) {
      b = std::move(a);
      return;
    }
  arrays.push_back(std::move(a));
}

void Mesh::set_point_data(DataArray a) { set_array(point_data, std::move(a)); }
void Mesh::set_cell_data(DataArray a) { set_array(cell_data, std::move(a)); }

std::optional<std::array<double, 2>> msh_face_parameter(std::span<const std::int8_t> node_entity_dim,
                                                        std::span<const std::int32_t> node_entity_tag,
                                                        std::span<const double> node_param, Index n, int face) {
  const auto i = static_cast<std::size_t>(n);
  if (n < 0 || i >= node_entity_dim.size() || i >= node_entity_tag.size() || 2 * i + 1 >= node_param.size())
    return std::nullopt;
  if (node_entity_dim[i] != 2 || node_entity_tag[i] != face) return std::nullopt;
  const double u = node_param[2 * i], v = node_param[2 * i + 1];
  if (!std::isfinite(u) || !std::isfinite(v)) return std::nullopt;
  return std::array<double, 2>{u, v};
}

}  // namespace pam
