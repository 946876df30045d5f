#include "transfer/cell_tets.h"

#include "core/error.h"

namespace pam::transfer {

namespace {

constexpr std::array<std::array<int, 4>, 1> kTetSplit{{{0, 1, 2, 3}}};
// Around the diagonal 0-6: one tet per face of the hex away from node 0
// or 6, each such face's triangle fanned from the diagonal.
constexpr std::array<std::array<int, 4>, 6> kHexSplit{
    {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}};

}  // namespace

bool is_volume_cell(ElementType t) { return t == ElementType::Tetrahedron || t == ElementType::Hexahedron; }

std::span<const std::array<int, 4>> cell_tet_split(ElementType t) {
  switch (t) {
    case ElementType::Tetrahedron: return kTetSplit;
    case ElementType::Hexahedron: return kHexSplit;
    default: throw_internal("cell_tet_split: not a volume cell");
  }
}

Tet cell_tet(ElementType t, const double* coords, const Index* n, int k) {
  const std::array<int, 4>& s = cell_tet_split(t)[static_cast<std::size_t>(k)];
  Tet out;
  for (int i = 0; i < 4; ++i)
    out[static_cast<std::size_t>(i)] = to_vec3(coords + 3 * static_cast<std::size_t>(n[s[static_cast<std::size_t>(i)]]));
  return out;
}

double cell_volume(ElementType t, const double* coords, const Index* n) {
  double v = 0;
  const int count = static_cast<int>(cell_tet_split(t).size());
  for (int k = 0; k < count; ++k) v += tet_volume(cell_tet(t, coords, n, k));
  return v;
}

}  // namespace pam::transfer
