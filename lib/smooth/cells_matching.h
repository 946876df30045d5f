#pragma once
// The elements a metric requirement holds for, as the region of
// `smooth --only-below`: measured with the quality library, so that the
// metric names and definitions are those of `quality --list-metrics`.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "quality/mesh_quality.h"
#include "quality/requirement.h"

namespace pam::smooth {

// One flag per element of `mesh` in cell-data order: 1 where `requirement`
// (a metric subject) holds for the element, 0 where it does not or where
// the metric has no value for the element's type or the requirement is
// qualified by another type ("hex:scaled_jacobian<0.2" flags no tet).
std::vector<std::uint8_t> cells_matching(const Mesh& mesh, const Requirement& requirement);

// The same for several requirements at once: 1 where any holds. Each
// element type is measured once, for the metrics of the requirements that
// apply to it (a gate's seven bounds measured tets seven times, with the
// full kernel for "quad:scaled_jacobian"), on `threads` threads; the flags
// are those of cells_matching, or-ed. With `earlier` (figures of a mesh
// `mesh` shares elements with), those elements' figures are taken, not
// measured (mesh_quality).
std::vector<std::uint8_t> cells_matching_any(const Mesh& mesh, const std::vector<Requirement>& requirements,
                                             int threads = 1, const EarlierFigures* earlier = nullptr);

}  // namespace pam::smooth
