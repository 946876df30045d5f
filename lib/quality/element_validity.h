#pragma once
// Whether an element is usable at all, decided with exact predicates where an
// orientation exists (planar 2D elements, tetrahedra, hexahedra).

#include <cstdint>

namespace pam {

enum class Validity : std::uint8_t {
  Valid = 0,
  Degenerate = 1,  // zero volume (area), or collinear corners on a surface
  Inverted = 2,    // negative orientation (exact), or a corner folded over
};

}  // namespace pam
