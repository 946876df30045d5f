#pragma once
// The MEDIT keywords pam reads and writes, shared by the ASCII (.mesh) and
// binary (.meshb) readers and writers so both agree on names, libMeshb codes
// and element types. Codes are libMeshb's GmfKwdCod values.

#include <array>
#include <optional>
#include <string_view>

#include "mesh/mesh.h"

namespace pam::medit {

enum Code : int {
  kVersionFormatted = 1,
  kDimension = 3,
  kVertices = 4,
  kEdges = 5,
  kTriangles = 6,
  kQuadrilaterals = 7,
  kTetrahedra = 8,
  kHexahedra = 10,
  kCorners = 13,
  kRidges = 14,
  kRequiredVertices = 15,
  kEnd = 54,
};

struct ElementKeyword {
  ElementType type;
  std::string_view name;  // as MEDIT writes it (keywords are case-sensitive)
  int code;
};

// In the block order of Mesh::blocks.
constexpr std::array<ElementKeyword, kElementTypeCount> kElementKeywords = {{
    {ElementType::Edge, "Edges", kEdges},
    {ElementType::Triangle, "Triangles", kTriangles},
    {ElementType::Quadrilateral, "Quadrilaterals", kQuadrilaterals},
    {ElementType::Tetrahedron, "Tetrahedra", kTetrahedra},
    {ElementType::Hexahedron, "Hexahedra", kHexahedra},
}};

constexpr const ElementKeyword& element_keyword(ElementType t) { return kElementKeywords[static_cast<int>(t)]; }

constexpr std::optional<ElementType> element_type_from_keyword(std::string_view name) {
  for (const auto& k : kElementKeywords)
    if (k.name == name) return k.type;
  return std::nullopt;
}

constexpr std::optional<ElementType> element_type_from_code(int code) {
  for (const auto& k : kElementKeywords)
    if (k.code == code) return k.type;
  return std::nullopt;
}

}  // namespace pam::medit
