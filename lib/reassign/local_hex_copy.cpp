#include "reassign/local_hex_copy.h"

#include <algorithm>

#include "quality/hex_quad_metrics.h"

namespace pam::reassign_detail {

bool is_hexahedral(const Mesh& mesh) {
  if (mesh.dimension == 2)
    return mesh.block(ElementType::Quadrilateral).size() > 0 && mesh.block(ElementType::Triangle).size() == 0;
  return mesh.block(ElementType::Hexahedron).size() > 0 && mesh.block(ElementType::Tetrahedron).size() == 0;
}

double min_scaled_jacobian(const Mesh& mesh) {
  const bool planar = mesh.dimension == 2;
  const ElementBlock& b = mesh.block(planar ? ElementType::Quadrilateral : ElementType::Hexahedron);
  const std::size_t per = planar ? 4 : 8;
  double least = 1;
  const double* p[8];
  for (std::size_t e = 0; e < b.size(); ++e) {
    for (std::size_t k = 0; k < per; ++k) p[k] = &mesh.coords[3 * static_cast<std::size_t>(b.nodes[e * per + k])];
    least = std::min(least, planar ? quad_metrics(p, true).scaled_jacobian : hex_metrics(p).scaled_jacobian);
  }
  return least;
}

LocalHexCopy local_hex_copy(const PlacementContext& c) {
  const std::size_t n = c.old_mesh.node_count();
  LocalHexCopy l{c.old_mesh.coords, std::vector<PlacementMethod>(n, PlacementMethod::Kept)};
  for (std::size_t i = 0; i < n; ++i) {
    const EntityKey& e = c.new_entities[i];
    if (e.dim < 0 || e.dim > 2 || !c.new_model.has_geometry(e)) continue;  // interior, split or no element: kept
    const Index node = static_cast<Index>(i);
    if (e.dim == 0) {
      for (std::size_t k = 0; k < 3; ++k) l.coords[3 * i + k] = c.coords[3 * i + k];
      l.methods[i] = PlacementMethod::Vertex;
      continue;
    }
    const Vec3 p = c.on_new_geometry(node, c.new_model.project(e, c.old_point(node)).point);
    for (std::size_t k = 0; k < 3; ++k) l.coords[3 * i + k] = p[k];
    l.methods[i] = PlacementMethod::Projected;
  }
  return l;
}

}  // namespace pam::reassign_detail
