#pragma once
// The pass's output numbered as its input where it can be (ARCHITECTURE
// §2.6: a kept node keeps its index). Refine appends and coarsen compacts,
// so after both a kept node's id has shifted by the removals before it, and
// a comparison by id with the input (smooth --changed-from, the smoothing
// the pipeline runs after a repair) would find nearly every element
// changed. Here every output node that is an input node of an id the
// output has (id < its node count) takes that id back; the new nodes fill
// the ids the removed ones left, in output order, and where more nodes were
// removed than inserted, the kept nodes of the highest ids take the ids
// still free. The lineage's node_source says which input node each output
// node is, as for any compacting tool; the elements keep their order.

#include <span>
#include <vector>

#include "lineage/lineage.h"
#include "mesh/mesh.h"

namespace pam::packing {

// Per output node of `l` (input -> output), its id in that numbering.
std::vector<Index> input_node_ids(const lineage::Lineage& l);

// `mesh` (the output of `l`), `l` and `spacing` (one per output node)
// numbered by `new_id` (a permutation, as input_node_ids gives).
void renumber_output(Mesh& mesh, lineage::Lineage& l, std::vector<double>& spacing, std::span<const Index> new_id);

}  // namespace pam::packing
