#pragma once
// A design model's geometry mesh as the model reads it: views of the mesh's
// arrays, into the Mesh it was built from (DesignModel::from_mesh) or into
// the compiled file it was read from (from_compiled), where they are read
// in place rather than copied into fresh pages (the copy, and the kernel
// zeroing and faulting in those pages, was a large part of a load;
// docs/model.md). The model's own queries use the view; DesignModel::mesh()
// makes a Mesh of it for a compiled model on first use only.

#include <array>
#include <cstdint>
#include <vector>

#include "core/mapped_array.h"
#include "mesh/mesh.h"

namespace pam {

struct GeometryView {
  int dimension = 3;
  MappedArray<double> coords;  // #nodes * 3
  MappedArray<Ref> node_refs;  // #nodes
  std::array<MappedArray<Index>, kElementTypeCount> block_nodes;  // by ElementType, as Mesh::blocks
  std::array<MappedArray<Ref>, kElementTypeCount> block_refs;
  MappedArray<Index> corners, required_vertices, ridges;
  std::vector<DataArray> point_data, cell_data;  // copied: rare, and named
  // The MSH part (Mesh::msh), when the mesh has one.
  bool has_msh = false;
  std::vector<MshEntity> msh_entities;  // copied: one per entity
  MappedArray<std::int8_t> node_entity_dim;
  MappedArray<std::int32_t> node_entity_tag;
  MappedArray<double> node_param;
  bool has_parametric = false;

  std::size_t node_count() const { return node_refs.size(); }
  const double* point(Index n) const { return coords.data() + 3 * static_cast<std::size_t>(n); }
};

// A view of `mesh`'s arrays, valid while it lives unchanged.
GeometryView view_of(const Mesh& mesh);
// A Mesh holding copies of the view's arrays.
Mesh mesh_of(const GeometryView& view);

}  // namespace pam
