#include "mesh/compact_nodes.h"

#include "core/error.h"

namespace pam {

std::vector<Index> compacted_node_ids(std::span<const std::uint8_t> keep) {
  std::vector<Index> old_to_new(keep.size(), kNoIndex);
  Index next = 0;
  for (std::size_t n = 0; n < keep.size(); ++n)
    if (keep[n]) old_to_new[n] = next++;
  return old_to_new;
}

namespace {

template <class T>
std::vector<T> kept_values(const std::vector<T>& values, std::span<const Index> old_to_new, std::size_t per_node) {
  std::vector<T> out;
  out.reserve(values.size());
  for (std::size_t n = 0; n < old_to_new.size(); ++n)
    if (old_to_new[n] != kNoIndex)
      out.insert(out.end(), values.begin() + static_cast<std::ptrdiff_t>(n * per_node),
                 values.begin() + static_cast<std::ptrdiff_t>((n + 1) * per_node));
  return out;
}

std::vector<Index> kept_nodes(const std::vector<Index>& nodes, std::span<const Index> old_to_new) {
  std::vector<Index> out;
  for (Index n : nodes)
    if (n >= 0 && static_cast<std::size_t>(n) < old_to_new.size() && old_to_new[n] != kNoIndex)
      out.push_back(old_to_new[n]);
  return out;
}

}  // namespace

Mesh compact_nodes(const Mesh& mesh, std::span<const Index> old_to_new) {
  if (old_to_new.size() != mesh.node_count()) throw_internal("a node map that does not fit the mesh");
  Mesh out = mesh;
  out.coords = kept_values(mesh.coords, old_to_new, 3);
  out.node_refs = kept_values(mesh.node_refs, old_to_new, 1);
  for (DataArray& a : out.point_data) a.values = kept_values(a.values, old_to_new, static_cast<std::size_t>(a.components));
  for (ElementBlock& b : out.blocks)
    for (Index& n : b.nodes) {
      const Index m = old_to_new[static_cast<std::size_t>(n)];
      if (m == kNoIndex) throw_internal("an element uses node " + std::to_string(n) + ", which is dropped");
      n = m;
    }
  out.corners = kept_nodes(mesh.corners, old_to_new);
  out.required_vertices = kept_nodes(mesh.required_vertices, old_to_new);
  if (out.msh) {
    MshModel& m = *out.msh;
    if (m.node_entity_dim.size() == old_to_new.size()) m.node_entity_dim = kept_values(m.node_entity_dim, old_to_new, 1);
    if (m.node_entity_tag.size() == old_to_new.size()) m.node_entity_tag = kept_values(m.node_entity_tag, old_to_new, 1);
    if (m.node_param.size() == 2 * old_to_new.size()) m.node_param = kept_values(m.node_param, old_to_new, 2);
  }
  return out;
}

}  // namespace pam
