#pragma once
// MEDIT / INRIA solution files (.sol, ASCII) holding fields to carry over
// to another mesh: "SolAtVertices" with any number of fields per vertex,
// each a scalar (type 1), a vector (type 2: `dimension` components) or a
// symmetric tensor (type 3: 3 components in 2D, 6 in 3D, in the file's
// order xx, xy, yy[, xz, yz, zz]). Values on elements (SolAtTetrahedra...)
// and full tensors (type 4) are refused with a message saying which.
// medit_sol.h reads the one-scalar size maps; this is the general reader.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

enum class SolFieldType : int { Scalar = 1, Vector = 2, SymmetricTensor = 3 };

// Components of a field of that type in that dimension (2 or 3).
int sol_components(SolFieldType type, int dimension);

struct SolFields {
  int dimension = 3;
  std::int64_t vertices = 0;
  std::vector<SolFieldType> types;
  // One array per field, named "sol:1", "sol:2", ... (the file has no names),
  // vertices * components values, vertex-major.
  std::vector<DataArray> fields;
};

// Throws pam::Error (BadInput) naming the file and line for anything
// malformed or not read (see above); Io when the file cannot be read.
// expected_vertices >= 0: a file with another vertex count is refused at
// the line of its count.
SolFields read_medit_sol_fields(const std::string& path, std::int64_t expected_vertices = -1);
SolFields parse_medit_sol_fields(std::string_view bytes, const std::string& path, std::int64_t expected_vertices = -1);

// The field type a point array is written as: 1 component a scalar,
// `dimension` a vector, 3 (2D) or 6 (3D) a symmetric tensor; nothing else
// has a .sol type (throws BadInput naming the array).
SolFieldType sol_type_for(const DataArray& a, int dimension);

// The file's text ("MeshVersionFormatted 2", each value in the shortest
// form that reads back bit-exactly). Every array has `vertices` tuples.
std::string medit_sol_fields_text(int dimension, std::int64_t vertices, std::span<const DataArray> fields);

}  // namespace pam
