// §4.1: "nodes located at the model vertices are placed at the corresponding
// new model vertices".
#include "core/error.h"
#include "reassign/placement_context.h"

namespace pam::reassign_detail {

void place_vertices(PlacementContext& c) {
  const std::size_t n = c.old_mesh.node_count();
  for (std::size_t i = 0; i < n; ++i) {
    const EntityKey& e = c.new_entities[i];
    if (e.dim != 0 || !c.new_model.has_geometry(e)) continue;
    const Index node = static_cast<Index>(i);
    c.set(node, c.on_new_geometry(node, c.new_model.project(e, c.old_point(node)).point), PlacementMethod::Vertex);
  }
}

}  // namespace pam::reassign_detail
