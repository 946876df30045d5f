#pragma once
// Which elements of a mesh can take their figures from an earlier mesh's
// (quality --reuse-figures): an element's figures are a function of its
// points, in order, alone, so an element whose nodes, in the same order,
// are those of an element of the earlier mesh, each standing exactly where
// it stood there, has that element's figures. Node ids carry over between
// the pipeline's stages (refine appends its new nodes, smoothing and
// reassign keep the connectivity), which is what makes the match cheap.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

constexpr std::size_t kNotReused = std::numeric_limits<std::size_t>::max();

// One flag per node of `mesh`: 1 where `earlier` has a node of that id at
// exactly the same coordinates.
std::vector<std::uint8_t> nodes_in_place(const Mesh& mesh, const Mesh& earlier);

// For each element of `mesh`'s block of type `t`: the index of the element
// of `earlier`'s block of that type with the same node ids in the same
// order, all in place (`in_place`, from nodes_in_place); kNotReused where
// there is none. A block whose connectivity is the earlier one's, element
// for element, is matched index to index; any other by the elements' lowest
// node (a counting sort of the earlier block, no hashing): O(n) either way,
// and deterministic.
std::vector<std::size_t> figure_sources(const Mesh& mesh, const Mesh& earlier, ElementType t,
                                        const std::vector<std::uint8_t>& in_place);

}  // namespace pam
