#include "mesh/permute_nodes.h"

#include <cstdint>
#include <vector>

#include "core/error.h"

namespace pam {

namespace {

template <class T>
std::vector<T> permuted(const std::vector<T>& values, std::span<const Index> new_id, std::size_t per_node) {
  std::vector<T> out(values.size());
  for (std::size_t n = 0; n < new_id.size(); ++n)
    for (std::size_t k = 0; k < per_node; ++k)
      out[static_cast<std::size_t>(new_id[n]) * per_node + k] = values[n * per_node + k];
  return out;
}

}  // namespace

Mesh permute_nodes(const Mesh& mesh, std::span<const Index> new_id) {
  const std::size_t n = mesh.node_count();
  if (new_id.size() != n) throw_internal("a node permutation that does not fit the mesh");
  std::vector<std::uint8_t> hit(n, 0);
  for (Index m : new_id) {
    if (m < 0 || static_cast<std::size_t>(m) >= n || hit[static_cast<std::size_t>(m)])
      throw_internal("a node map that is not a permutation");
    hit[static_cast<std::size_t>(m)] = 1;
  }
  Mesh out = mesh;
  out.coords = permuted(mesh.coords, new_id, 3);
  out.node_refs = permuted(mesh.node_refs, new_id, 1);
  for (DataArray& a : out.point_data) a.values = permuted(a.values, new_id, static_cast<std::size_t>(a.components));
  for (ElementBlock& b : out.blocks)
    for (Index& v : b.nodes) v = new_id[static_cast<std::size_t>(v)];
  for (Index& v : out.corners) v = new_id[static_cast<std::size_t>(v)];
  for (Index& v : out.required_vertices) v = new_id[static_cast<std::size_t>(v)];
  if (out.msh) {
    MshModel& m = *out.msh;
    if (m.node_entity_dim.size() == n) m.node_entity_dim = permuted(m.node_entity_dim, new_id, 1);
    if (m.node_entity_tag.size() == n) m.node_entity_tag = permuted(m.node_entity_tag, new_id, 1);
    if (m.node_param.size() == 2 * n) m.node_param = permuted(m.node_param, new_id, 2);
  }
  return out;
}

}  // namespace pam
