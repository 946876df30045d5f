#include "model/geometry_view.h"

namespace pam {

namespace {

template <class T>
MappedArray<T> view(const std::vector<T>& v) {
  return MappedArray<T>::borrowed(v.data(), v.size());
}

template <class T>
std::vector<T> copy(const MappedArray<T>& a) {
  return std::vector<T>(a.begin(), a.end());
}

}  // namespace

GeometryView view_of(const Mesh& mesh) {
  GeometryView g;
  g.dimension = mesh.dimension;
  g.coords = view(mesh.coords);
  g.node_refs = view(mesh.node_refs);
  for (int t = 0; t < kElementTypeCount; ++t) {
    g.block_nodes[t] = view(mesh.blocks[t].nodes);
    g.block_refs[t] = view(mesh.blocks[t].refs);
  }
  g.corners = view(mesh.corners);
  g.required_vertices = view(mesh.required_vertices);
  g.ridges = view(mesh.ridges);
  g.point_data = mesh.point_data;
  g.cell_data = mesh.cell_data;
  g.has_msh = mesh.msh.has_value();
  if (mesh.msh) {
    g.msh_entities = mesh.msh->entities;
    g.node_entity_dim = view(mesh.msh->node_entity_dim);
    g.node_entity_tag = view(mesh.msh->node_entity_tag);
    g.node_param = view(mesh.msh->node_param);
    g.has_parametric = mesh.msh->has_parametric;
  }
  return g;
}

Mesh mesh_of(const GeometryView& g) {
  Mesh mesh;
  mesh.dimension = g.dimension;
  mesh.coords = copy(g.coords);
  mesh.node_refs = copy(g.node_refs);
  for (int t = 0; t < kElementTypeCount; ++t) {
    mesh.blocks[t].nodes = copy(g.block_nodes[t]);
    mesh.blocks[t].refs = copy(g.block_refs[t]);
  }
  mesh.corners = copy(g.corners);
  mesh.required_vertices = copy(g.required_vertices);
  mesh.ridges = copy(g.ridges);
  mesh.point_data = g.point_data;
  mesh.cell_data = g.cell_data;
  if (g.has_msh) {
    MshModel& msh = mesh.msh.emplace();
    msh.entities = g.msh_entities;
    msh.node_entity_dim = copy(g.node_entity_dim);
    msh.node_entity_tag = copy(g.node_entity_tag);
    msh.node_param = copy(g.node_param);
    msh.has_parametric = g.has_parametric;
  }
  return mesh;
}

}  // namespace pam
