#include "mesh/working_order.h"

#include <algorithm>

#include "geom/curve_order.h"

namespace pam {
namespace {

// Values of `per_item` (components per item) in the order `original_of`
// gives (new item -> original item).
template <class T, class Of>
std::vector<T> gathered(const std::vector<T>& per_item, std::size_t components, std::size_t count, Of original_of) {
  if (per_item.size() != count * components) return per_item;  // not one value set per item: left alone
  std::vector<T> out(per_item.size());
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t from = static_cast<std::size_t>(original_of(i)) * components;
    std::copy_n(per_item.begin() + static_cast<std::ptrdiff_t>(from), components,
                out.begin() + static_cast<std::ptrdiff_t>(i * components));
  }
  return out;
}

}  // namespace

WorkingOrder::WorkingOrder(const Mesh& mesh) {
  const std::size_t nodes = mesh.node_count();
  node_original_ = nodes ? curve_order(mesh.coords.data(), nodes).order : std::vector<Index>{};
  node_working_.assign(nodes, kNoIndex);
  for (std::size_t w = 0; w < nodes; ++w) node_working_[static_cast<std::size_t>(node_original_[w])] = static_cast<Index>(w);

  // Elements by their lowest working node: a counting sort (stable, so ties
  // keep file order), linear in the element count.
  cell_original_.reserve(mesh.element_count());
  std::vector<std::size_t> start;
  std::vector<Index> key;
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& b = mesh.block(t);
    const std::size_t offset = mesh.cell_offset(t), count = b.size();
    const int stride = b.stride();
    key.resize(count);
    for (std::size_t e = 0; e < count; ++e) {
      const Index* element = b.element(e);
      Index lowest = node_working_[static_cast<std::size_t>(element[0])];
      for (int k = 1; k < stride; ++k) lowest = std::min(lowest, node_working_[static_cast<std::size_t>(element[k])]);
      key[e] = lowest;
    }
    start.assign(nodes + 1, 0);
    for (std::size_t e = 0; e < count; ++e) ++start[static_cast<std::size_t>(key[e]) + 1];
    for (std::size_t n = 1; n <= nodes; ++n) start[n] += start[n - 1];
    const std::size_t first = cell_original_.size();
    cell_original_.resize(first + count);
    for (std::size_t e = 0; e < count; ++e) cell_original_[first + start[static_cast<std::size_t>(key[e])]++] = offset + e;
  }
}

Mesh WorkingOrder::renumbered(const Mesh& mesh) const {
  const std::size_t nodes = mesh.node_count();
  const auto node_of = [&](std::size_t w) { return node_original_[w]; };
  Mesh out;
  out.dimension = mesh.dimension;
  out.coords = gathered(mesh.coords, 3, nodes, node_of);
  out.node_refs = gathered(mesh.node_refs, 1, nodes, node_of);
  const auto to_working = [&](std::vector<Index> list) {
    for (Index& n : list) n = node_working_[static_cast<std::size_t>(n)];
    return list;
  };
  out.corners = to_working(mesh.corners);
  out.required_vertices = to_working(mesh.required_vertices);

  std::vector<Index> edge_working(mesh.block(ElementType::Edge).size(), kNoIndex);
  std::size_t w = 0;  // working cell
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& from = mesh.block(t);
    ElementBlock& to = out.block(t);
    const std::size_t offset = mesh.cell_offset(t);
    const int stride = from.stride();
    to.nodes.resize(from.nodes.size());
    to.refs.resize(from.size());
    for (std::size_t e = 0; e < from.size(); ++e, ++w) {
      const std::size_t original = cell_original_[w] - offset;
      const Index* element = from.element(original);
      Index* into = to.element(e);
      for (int k = 0; k < stride; ++k) into[k] = node_working_[static_cast<std::size_t>(element[k])];
      to.refs[e] = from.refs[original];
      if (t == ElementType::Edge) edge_working[original] = static_cast<Index>(e);
    }
  }
  for (Index r : mesh.ridges)
    out.ridges.push_back(r >= 0 && static_cast<std::size_t>(r) < edge_working.size()
                             ? edge_working[static_cast<std::size_t>(r)] : r);

  const std::size_t cells = cell_original_.size();
  const auto cell_of = [&](std::size_t c) { return cell_original_[c]; };
  for (const DataArray& a : mesh.point_data) {
    DataArray r = a;
    r.values = gathered(a.values, static_cast<std::size_t>(a.components), nodes, node_of);
    out.point_data.push_back(std::move(r));
  }
  for (const DataArray& a : mesh.cell_data) {
    DataArray r = a;
    r.values = gathered(a.values, static_cast<std::size_t>(a.components), cells, cell_of);
    out.cell_data.push_back(std::move(r));
  }
  if (mesh.msh) {
    MshModel m = *mesh.msh;
    m.node_entity_dim = gathered(mesh.msh->node_entity_dim, 1, nodes, node_of);
    m.node_entity_tag = gathered(mesh.msh->node_entity_tag, 1, nodes, node_of);
    m.node_param = gathered(mesh.msh->node_param, 2, nodes, node_of);
    out.msh = std::move(m);
  }
  return out;
}

void WorkingOrder::copy_positions_back(const Mesh& working, Mesh* original) const {
  for (std::size_t w = 0; w < node_original_.size(); ++w)
    std::copy_n(working.point(static_cast<Index>(w)), 3, original->point(node_original_[w]));
}

}  // namespace pam
