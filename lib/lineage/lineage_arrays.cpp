#include "lineage/lineage_arrays.h"

#include "core/error.h"

namespace pam::lineage {

Mesh with_lineage_arrays(Mesh output, const Lineage& l) {
  if (static_cast<std::size_t>(l.output_nodes()) != output.node_count() ||
      static_cast<std::size_t>(l.output_elements()) != output.element_count())
    throw_internal("the lineage does not describe the mesh it is written on");
  DataArray fate{"lineage:fate", 1, true, {}};
  DataArray source{"lineage:source", 1, true, {}};
  for (Index n = 0; n < l.output_nodes(); ++n) {
    fate.values.push_back(static_cast<double>(l.node_fate[static_cast<std::size_t>(n)]));
    source.values.push_back(static_cast<double>(l.node_source[static_cast<std::size_t>(n)]));
  }
  output.set_point_data(std::move(fate));
  output.set_point_data(std::move(source));
  DataArray cells{"lineage:source", 1, true, {}};
  for (Index e : l.element_source) cells.values.push_back(static_cast<double>(e));
  output.set_cell_data(std::move(cells));
  return output;
}

}  // namespace pam::lineage
