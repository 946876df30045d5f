#pragma once
// The node mixes a lineage gives (pam.lineage/1, lib/lineage): a node kept
// or moved takes the value of the old node it is (the same material point
// of the parametric map, wherever the new model put it); an inserted node
// the lineage's mix of old nodes (composed back to the old mesh by
// compose-lineage). An old node merged into a new one (coarsen, hexsheet)
// is not in the new mesh: by default the node it merged into keeps its own
// value; MergedNodes::Average gives that node the mean of its own value and
// those of the nodes merged into it.

#include <string>

#include "lineage/lineage.h"
#include "transfer/node_mixes.h"

namespace pam::transfer {

enum class MergedNodes { Keep, Average };

struct LineageMixCounts {
  std::int64_t copied = 0;        // kept or moved: one old node's value
  std::int64_t interpolated = 0;  // inserted: a mix of old nodes
  std::int64_t averaged = 0;      // MergedNodes::Average: nodes that took in merged ones
  std::int64_t merged_nodes = 0;  // old nodes merged into a new one
};

NodeMixes lineage_mixes(const lineage::Lineage& l, MergedNodes merged, LineageMixCounts* counts = nullptr);

// Why `l` is not the lineage from `old_mesh` to `new_mesh`: node or element
// counts, a kept node not at its old position bit for bit, a source out of
// range, an input node accounted for twice or not at all, weights that do
// not sum to 1, a kept element of another type than its source. The first
// problem found, or an empty string.
std::string lineage_misfit(const lineage::Lineage& l, const Mesh& old_mesh, const Mesh& new_mesh);

}  // namespace pam::transfer
