#include "packing/input_node_ids.h"

#include <algorithm>
#include <cstdint>

#include "mesh/permute_nodes.h"

namespace pam::packing {

std::vector<Index> input_node_ids(const lineage::Lineage& l) {
  const std::size_t n = l.node_source.size();
  std::vector<Index> new_id(n, kNoIndex);
  std::vector<std::uint8_t> taken(n, 0);
  for (std::size_t o = 0; o < n; ++o) {
    const Index s = l.node_source[o];
    if (l.node_fate[o] != lineage::NodeFate::Inserted && s != kNoIndex && static_cast<std::size_t>(s) < n) {
      new_id[o] = s;
      taken[static_cast<std::size_t>(s)] = 1;
    }
  }
  std::size_t free = 0;
  for (std::size_t o = 0; o < n; ++o) {
    if (new_id[o] != kNoIndex) continue;
    while (taken[free]) ++free;
    new_id[o] = static_cast<Index>(free);
    taken[free] = 1;
  }
  return new_id;
}

void renumber_output(Mesh& mesh, lineage::Lineage& l, std::vector<double>& spacing, std::span<const Index> new_id) {
  mesh = permute_nodes(mesh, new_id);
  const std::size_t n = new_id.size();
  std::vector<lineage::NodeFate> fate(n);
  std::vector<Index> source(n);
  std::vector<double> gns(n);
  for (std::size_t o = 0; o < n; ++o) {
    const std::size_t m = static_cast<std::size_t>(new_id[o]);
    fate[m] = l.node_fate[o];
    source[m] = l.node_source[o];
    gns[m] = spacing[o];
  }
  l.node_fate = std::move(fate);
  l.node_source = std::move(source);
  spacing = std::move(gns);
  for (lineage::InsertedNode& i : l.inserted) i.node = new_id[static_cast<std::size_t>(i.node)];
  std::sort(l.inserted.begin(), l.inserted.end(),
            [](const lineage::InsertedNode& a, const lineage::InsertedNode& b) { return a.node < b.node; });
  for (lineage::RemovedNode& r : l.removed_nodes)
    if (r.into != kNoIndex) r.into = new_id[static_cast<std::size_t>(r.into)];
}

}  // namespace pam::packing
