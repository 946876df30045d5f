#include "coarsen/coarsen.h"

#include <cmath>
#include <string>

#include "coarsen/coarsen_tets.h"
#include "coarsen/coarsen_triangles.h"
#include "core/error.h"
#include "mesh/topology.h"
#include "size/local_edge_length.h"

namespace pam::coarsen {

namespace {

// The original's own size at each node, measured along the boundary there
// (size/local_edge_length.h says why), every node of it on an element and
// every edge of positive length: a target of 0 would make no edge short and
// hide a broken original.
std::vector<double> original_size(const Mesh& original) {
  const ElementSet top = top_elements(original);
  if (top.empty() || top.dimension() < 2)
    throw_bad_input("cannot measure the mesh's size", "", 0, "it has no triangles, quadrilaterals, tetrahedra or hexahedra");
  std::vector<double> h = sizing::local_edge_length_along_boundary(original);
  double total = 0;
  std::size_t measured = 0;
  for (double s : h)
    if (s > 0) total += s, ++measured;
  if (measured == 0) throw_bad_input("cannot measure the mesh's size", "", 0, "all its edges have length 0");
  // A node on no element (gmsh keeps construction points) takes the mean: it
  // bounds no edge of the copy, so its value only has to be a size.
  for (double& s : h)
    if (!(s > 0)) s = total / static_cast<double>(measured);
  for (double s : h)
    if (!std::isfinite(s)) throw_bad_input("cannot measure the mesh's size", "", 0, "it has a node at infinity or NaN");
  return h;
}

}  // namespace

sizing::SizeField coarsen_size_field(const Mesh& mesh, const CoarsenOptions& o) {
  if (!(o.min_length > 0) || !(o.min_length <= 1))
    throw_bad_input("cannot coarsen", "", 0, "--min-length must be in (0, 1]");
  if (o.size_from && !o.size_map.empty()) {
    if (o.size_lineage && static_cast<std::size_t>(o.size_lineage->output_nodes()) != mesh.node_count())
      throw_bad_input("cannot coarsen", "", 0,
                      "the size lineage goes to " + std::to_string(o.size_lineage->output_nodes()) +
                          " nodes and the mesh has " + std::to_string(mesh.node_count()));
    if (!o.size_lineage && o.size_from->node_count() > mesh.node_count())
      throw_bad_input("cannot coarsen", "", 0,
                      "the mesh the edges are taken from has " + std::to_string(o.size_from->node_count()) +
                          " nodes, more than the mesh's " + std::to_string(mesh.node_count()));
    return sizing::SizeField::of(mesh, 0, o.size_map, nullptr);
  }
  if (o.size_from && o.size_lineage) {
    const lineage::Lineage& l = *o.size_lineage;
    if (static_cast<std::size_t>(l.input_nodes) != o.size_from->node_count() ||
        static_cast<std::size_t>(l.output_nodes()) != mesh.node_count())
      throw_bad_input("cannot coarsen", "", 0,
                      "the size lineage goes from " + std::to_string(l.input_nodes) + " to " +
                          std::to_string(l.output_nodes()) + " nodes; the mesh to take the size from has " +
                          std::to_string(o.size_from->node_count()) + " and the mesh " +
                          std::to_string(mesh.node_count()));
    const std::vector<double> original = original_size(*o.size_from);
    std::vector<double> sizes(mesh.node_count(), 0.0);
    std::size_t next = 0;
    for (std::size_t n = 0; n < sizes.size(); ++n) {
      const Index s = l.node_source[n];
      if (s != kNoIndex) {
        sizes[n] = original[static_cast<std::size_t>(s)];
        continue;
      }
      if (next >= l.inserted.size() || l.inserted[next].node != static_cast<Index>(n))
        throw_bad_input("cannot coarsen", "", 0, "the size lineage has no record of inserted node " + std::to_string(n));
      const lineage::InsertedNode& in = l.inserted[next++];
      for (std::size_t k = 0; k < in.from.size(); ++k) sizes[n] += in.weights[k] * original[static_cast<std::size_t>(in.from[k])];
    }
    return sizing::SizeField(std::move(sizes));
  }
  if (o.size_from) {
    if (o.size_from->node_count() != mesh.node_count())
      throw_bad_input("cannot coarsen", "", 0,
                      "the mesh to take the size from has " + std::to_string(o.size_from->node_count()) +
                          " nodes and the mesh " + std::to_string(mesh.node_count()) +
                          "; --size-from needs the mesh the input was copied from (the same node ids)");
    return sizing::SizeField(original_size(*o.size_from));
  }
  sizing::SizeField f = sizing::SizeField::of(mesh, o.size, o.size_map, nullptr);
  if (!f.active())
    throw_bad_input("cannot coarsen", "", 0, "no target size: give --size, --size-field, --size-array or --size-from");
  return f;
}

void check_refs_in_model(const Mesh& mesh, const MeshModel& model) {
  const bool has_volumes = !mesh.block(ElementType::Tetrahedron).empty();
  auto check = [&](ElementType type, int dim, const char* what) {
    const ElementBlock& b = mesh.block(type);
    for (std::size_t e = 0; e < b.size(); ++e) {
      const Ref r = b.refs[e];
      if (r == 0 || model.has({dim, r})) continue;
      throw_bad_input("cannot coarsen on the model", model.design().source(), 0,
                      std::string(what) + " " + std::to_string(e + 1) + " of the mesh has ref " + std::to_string(r) +
                          ", but the model has no " + entity_name({dim, r}) + " (is it the mesh's model?)");
    }
  };
  check(ElementType::Edge, 1, "edge");
  check(ElementType::Triangle, 2, "triangle");
  if (has_volumes && !model.ids(3).empty()) check(ElementType::Tetrahedron, 3, "tetrahedron");
  for (Index n : mesh.corners) {
    const Ref r = n >= 0 && static_cast<std::size_t>(n) < mesh.node_refs.size() ? mesh.node_refs[static_cast<std::size_t>(n)] : 0;
    if (r == 0 || model.has({0, r})) continue;
    throw_bad_input("cannot coarsen on the model", model.design().source(), 0,
                    "corner node " + std::to_string(n + 1) + " of the mesh has ref " + std::to_string(r) +
                        ", but the model has no " + entity_name({0, r}));
  }
}

CoarsenResult coarsen(const Mesh& mesh, const MeshModel* model, const CoarsenOptions& o) {
  if (!mesh.block(ElementType::Hexahedron).empty() || !mesh.block(ElementType::Quadrilateral).empty())
    throw_bad_input("cannot coarsen", "", 0, "the mesh has hexahedra or quadrilaterals; coarsen works on simplices");
  if (!(o.radius_edge > 0)) throw_bad_input("cannot coarsen", "", 0, "--radius-edge must be positive");
  if (model) check_refs_in_model(mesh, *model);
  if (!mesh.block(ElementType::Tetrahedron).empty()) return coarsen_tets(mesh, model, o);
  if (!mesh.block(ElementType::Triangle).empty()) return coarsen_triangles(mesh, model, o);
  throw_bad_input("cannot coarsen", "", 0, "the mesh has no tetrahedra or triangles");
}

}  // namespace pam::coarsen
