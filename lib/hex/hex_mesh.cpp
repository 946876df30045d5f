#include "hex/hex_mesh.h"

#include <string>

#include "core/error.h"
#include "mesh/classification.h"

namespace pam::hex {

Index HexMesh::add_node(const Vec3& p, NodeEntity e, NodeOrigin origin) {
  const Index n = static_cast<Index>(points.size());
  points.push_back(p);
  node_refs.push_back(0);
  entities.push_back(e);
  alive.push_back(1);
  origins.push_back(std::move(origin));
  merged_into.push_back(kNoIndex);
  return n;
}

Index HexMesh::representative(Index n) const {
  while (merged_into[n] != kNoIndex) n = merged_into[n];
  return n;
}

HexMesh hex_mesh_from(const Mesh& mesh, const std::string& source) {
  if (!mesh.block(ElementType::Tetrahedron).empty() || !mesh.block(ElementType::Triangle).empty())
    throw_bad_input("cannot edit the sheets of", source, 0,
                    "it has " + std::to_string(mesh.block(ElementType::Tetrahedron).size()) + " tetrahedra and " +
                        std::to_string(mesh.block(ElementType::Triangle).size()) +
                        " triangles; whisker sheets need an all-hexahedral mesh");
  if (mesh.block(ElementType::Hexahedron).empty())
    throw_bad_input("cannot edit the sheets of", source, 0, "it has no hexahedra");
  const Classification c = node_classification(mesh);
  HexMesh h;
  h.input_nodes = static_cast<Index>(mesh.node_count());
  h.input_elements = static_cast<Index>(mesh.element_count());
  h.points.resize(mesh.node_count());
  h.entities.resize(mesh.node_count());
  h.origins.resize(mesh.node_count());
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    const double* p = mesh.point(static_cast<Index>(n));
    h.points[n] = {p[0], p[1], p[2]};
    h.entities[n] = {c.node_dims[n] < 0 ? 3 : c.node_dims[n], c.node_ids[n]};
    h.origins[n] = {{static_cast<Index>(n)}, {1.0}, kNoIndex};
  }
  h.node_refs = mesh.node_refs;
  h.alive.assign(mesh.node_count(), 1);
  h.merged_into.assign(mesh.node_count(), kNoIndex);
  const ElementBlock& hb = mesh.block(ElementType::Hexahedron);
  const Index hex_offset = static_cast<Index>(mesh.cell_offset(ElementType::Hexahedron));
  for (std::size_t e = 0; e < hb.size(); ++e) {
    std::array<Index, 8> v{};
    for (int i = 0; i < 8; ++i) v[i] = hb.element(e)[i];
    h.hexes.push_back(v);
    h.hex_refs.push_back(hb.refs[e]);
    h.hex_source.push_back(hex_offset + static_cast<Index>(e));
  }
  const ElementBlock& qb = mesh.block(ElementType::Quadrilateral);
  const Index quad_offset = static_cast<Index>(mesh.cell_offset(ElementType::Quadrilateral));
  for (std::size_t e = 0; e < qb.size(); ++e) {
    h.quads.push_back({qb.element(e)[0], qb.element(e)[1], qb.element(e)[2], qb.element(e)[3]});
    h.quad_refs.push_back(qb.refs[e]);
    h.quad_source.push_back(quad_offset + static_cast<Index>(e));
  }
  // Model edges the file leaves out are derived by the classification; they
  // are carried as edge elements, so that a split or removal keeps them.
  const ElementBlock& eb = c.edges_derived ? c.derived_edges : mesh.block(ElementType::Edge);
  const bool edges_from_file = !c.edges_derived;
  h.edges_written = edges_from_file;
  for (std::size_t e = 0; e < eb.size(); ++e) {
    h.edges.push_back({eb.element(e)[0], eb.element(e)[1]});
    h.edge_refs.push_back(eb.refs[e]);
    h.edge_source.push_back(edges_from_file ? static_cast<Index>(e) : kNoIndex);
  }
  h.corners = mesh.corners;
  for (std::size_t i = 0; i < c.derived_corners.size(); ++i) {
    h.corners.push_back(c.derived_corners[i]);
    h.node_refs[c.derived_corners[i]] = c.derived_corner_ids[i];
  }
  return h;
}

Mesh to_mesh(const HexMesh& h, std::vector<Index>* old_to_new) {
  std::vector<Index> ids(h.node_count(), kNoIndex);
  Mesh m;
  m.dimension = 3;
  for (std::size_t n = 0; n < h.node_count(); ++n) {
    if (!h.alive[n]) continue;
    ids[n] = m.add_node(h.points[n][0], h.points[n][1], h.points[n][2], h.node_refs[n]);
  }
  for (std::size_t e = 0; h.edges_written && e < h.edges.size(); ++e) {
    const Index v[2] = {ids[h.edges[e][0]], ids[h.edges[e][1]]};
    m.block(ElementType::Edge).add(v, h.edge_refs[e]);
  }
  for (std::size_t e = 0; e < h.quads.size(); ++e) {
    Index v[4];
    for (int i = 0; i < 4; ++i) v[i] = ids[h.quads[e][i]];
    m.block(ElementType::Quadrilateral).add(v, h.quad_refs[e]);
  }
  for (std::size_t e = 0; e < h.hexes.size(); ++e) {
    Index v[8];
    for (int i = 0; i < 8; ++i) v[i] = ids[h.hexes[e][i]];
    m.block(ElementType::Hexahedron).add(v, h.hex_refs[e]);
  }
  for (Index c : h.corners)
    if (h.alive[c]) m.corners.push_back(ids[c]);
  if (old_to_new) *old_to_new = std::move(ids);
  return m;
}

}  // namespace pam::hex
