#include "transfer/probe_mixes.h"

#include "core/error.h"
#include "core/parallel_chunks.h"
#include "transfer/element_locator.h"

namespace pam::transfer {

ElementType probe_block(const Mesh& old_mesh) {
  if (!old_mesh.block(ElementType::Tetrahedron).empty()) return ElementType::Tetrahedron;
  if (old_mesh.top_dimension() == 2 && !old_mesh.block(ElementType::Triangle).empty()) return ElementType::Triangle;
  throw_bad_input("cannot probe", "", 0, "--probe locates points in the old mesh's tetrahedra or triangles; it has neither");
}

NodeMixes probe_mixes(const Mesh& old_mesh, const Mesh& new_mesh, int threads, ProbeCounts* counts) {
  const ElementType type = probe_block(old_mesh);
  const ElementLocator locator(old_mesh, type);
  if (!locator.by_containment())
    throw_bad_input("cannot probe", "", 0, "--probe locates points in a planar triangle mesh; this one is not planar");
  const ElementBlock& block = old_mesh.block(type);
  const std::size_t n = new_mesh.node_count();
  std::vector<Located> found(n);
  parallel_chunks(n, threads, 4096, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t i = begin; i < end; ++i) found[i] = locator.locate(new_mesh.point(static_cast<Index>(i)));
  });
  NodeMixes m;
  m.offsets.reserve(n + 1);
  m.nodes.reserve(4 * n);
  m.weights.reserve(4 * n);
  ProbeCounts c;
  for (const Located& l : found) {
    const Index* en = block.element(static_cast<std::size_t>(l.element));
    for (int k = 0; k < l.count; ++k) m.add(en[k], l.barycentric[static_cast<std::size_t>(k)]);
    m.end_node();
    ++(l.inside ? c.inside : c.extrapolated);
  }
  if (counts) *counts = c;
  return m;
}

}  // namespace pam::transfer
