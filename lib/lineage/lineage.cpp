#include "lineage/lineage.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "lineage/insertion_weights.h"

namespace pam::lineage {

namespace {

constexpr const char* kNodeFateNames[kNodeFateCount] = {"kept", "moved", "inserted", "merged", "deleted"};

bool same_position(const Mesh& a, const Mesh& b, Index n) {
  return std::memcmp(a.point(n), b.point(n), 3 * sizeof(double)) == 0;
}

// Kept or moved, for the output nodes [0, count) that are input nodes of the same id.
void keep_ids(const Mesh& input, const Mesh& output, Index count, Lineage& l) {
  for (Index n = 0; n < count; ++n) l.add_node(same_position(input, output, n) ? NodeFate::Kept : NodeFate::Moved, n);
}

}  // namespace

const char* node_fate_name(NodeFate f) { return kNodeFateNames[static_cast<int>(f)]; }

std::optional<NodeFate> node_fate_from_name(std::string_view name) {
  for (int k = 0; k < kNodeFateCount; ++k)
    if (name == kNodeFateNames[k]) return static_cast<NodeFate>(k);
  return std::nullopt;
}

LineageCounts counts(const Lineage& l) {
  LineageCounts c;
  for (NodeFate f : l.node_fate) ++c.nodes[static_cast<int>(f)];
  for (const RemovedNode& r : l.removed_nodes) ++c.nodes[static_cast<int>(r.fate)];
  std::vector<std::uint8_t> kept(static_cast<std::size_t>(l.input_elements), 0);
  for (Index e : l.element_source) {
    if (e == kNoIndex) {
      ++c.elements_created;
    } else {
      ++c.elements_kept;
      if (e >= 0 && e < l.input_elements) kept[static_cast<std::size_t>(e)] = 1;
    }
  }
  for (std::uint8_t k : kept) c.elements_removed += k ? 0 : 1;
  return c;
}

Lineage same_connectivity(std::string tool, const Mesh& input, const Mesh& output) {
  if (input.node_count() != output.node_count() || input.element_count() != output.element_count())
    throw_bad_input("cannot make a lineage", "", 0,
                    "the output has " + std::to_string(output.node_count()) + " nodes and " +
                        std::to_string(output.element_count()) + " elements, the input " +
                        std::to_string(input.node_count()) + " and " + std::to_string(input.element_count()) +
                        ": not the same connectivity");
  Lineage l;
  l.stages = {std::move(tool)};
  l.input_nodes = static_cast<Index>(input.node_count());
  l.input_elements = static_cast<Index>(input.element_count());
  keep_ids(input, output, l.input_nodes, l);
  l.element_source.resize(input.element_count());
  for (std::size_t e = 0; e < input.element_count(); ++e) l.element_source[e] = static_cast<Index>(e);
  return l;
}

Lineage with_insertions(std::string tool, const Mesh& input, const Mesh& output,
                        std::span<const Insertion> insertions, std::vector<Index> element_source) {
  Lineage l;
  l.stages = {std::move(tool)};
  l.input_nodes = static_cast<Index>(input.node_count());
  l.input_elements = static_cast<Index>(input.element_count());
  keep_ids(input, output, l.input_nodes, l);
  const std::size_t tets = input.cell_offset(ElementType::Tetrahedron);
  const std::size_t triangles = input.cell_offset(ElementType::Triangle);
  std::size_t next = 0;
  for (Index n = l.input_nodes; n < static_cast<Index>(output.node_count()); ++n) {
    if (next >= insertions.size() || insertions[next].node != n)
      throw_internal("new node " + std::to_string(n) + " has no insertion record");
    const Insertion& in = insertions[next++];
    const NodeWeights w = input_weights(in, input);
    InsertedNode node{.node = n, .kind = in.kind, .entity = in.entity, .projected = in.projected};
    if (in.tet != kNoIndex && static_cast<std::size_t>(in.tet) < input.block(ElementType::Tetrahedron).size())
      node.element = static_cast<Index>(tets + static_cast<std::size_t>(in.tet));
    else if (in.triangle != kNoIndex && static_cast<std::size_t>(in.triangle) < input.block(ElementType::Triangle).size())
      node.element = static_cast<Index>(triangles + static_cast<std::size_t>(in.triangle));
    node.from.assign(w.nodes.begin(), w.nodes.begin() + w.count);
    node.weights.assign(w.weights.begin(), w.weights.begin() + w.count);
    l.add_inserted(std::move(node));
  }
  l.element_source = std::move(element_source);
  return l;
}

std::string mismatch(const Lineage& l, const Mesh& input, const Mesh& output) {
  if (static_cast<std::size_t>(l.input_nodes) != input.node_count() ||
      static_cast<std::size_t>(l.input_elements) != input.element_count())
    return "the lineage starts from " + std::to_string(l.input_nodes) + " nodes and " +
           std::to_string(l.input_elements) + " elements, the input mesh has " + std::to_string(input.node_count()) +
           " and " + std::to_string(input.element_count());
  if (static_cast<std::size_t>(l.output_nodes()) != output.node_count() ||
      static_cast<std::size_t>(l.output_elements()) != output.element_count())
    return "the lineage ends with " + std::to_string(l.output_nodes()) + " nodes and " +
           std::to_string(l.output_elements()) + " elements, the output mesh has " +
           std::to_string(output.node_count()) + " and " + std::to_string(output.element_count());
  for (Index n = 0; n < l.output_nodes(); ++n) {
    const Index s = l.node_source[static_cast<std::size_t>(n)];
    if (l.node_fate[static_cast<std::size_t>(n)] == NodeFate::Kept &&
        std::memcmp(input.point(s), output.point(n), 3 * sizeof(double)) != 0)
      return "node " + std::to_string(n) + " is kept from input node " + std::to_string(s) +
             " but not at its position";
  }
  return {};
}

std::string inconsistency(const Lineage& l) {
  if (l.node_source.size() != l.node_fate.size()) return "node_source and node_fate differ in length";
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(std::max<Index>(l.input_nodes, 0)), 0);
  std::size_t inserted = 0;
  for (Index n = 0; n < l.output_nodes(); ++n) {
    const NodeFate f = l.node_fate[static_cast<std::size_t>(n)];
    const Index s = l.node_source[static_cast<std::size_t>(n)];
    if (f == NodeFate::Inserted) {
      if (s != kNoIndex) return "inserted node " + std::to_string(n) + " has a source node";
      if (inserted >= l.inserted.size() || l.inserted[inserted].node != n)
        return "inserted node " + std::to_string(n) + " has no insertion record";
      const InsertedNode& in = l.inserted[inserted++];
      if (in.from.empty() || in.from.size() != in.weights.size())
        return "inserted node " + std::to_string(n) + " has no weights";
      double sum = 0;
      for (std::size_t k = 0; k < in.from.size(); ++k) {
        if (in.from[k] < 0 || in.from[k] >= l.input_nodes)
          return "inserted node " + std::to_string(n) + " is made of input node " + std::to_string(in.from[k]) +
                 ", out of range";
        sum += in.weights[k];
      }
      if (!(std::abs(sum - 1) <= 1e-9)) return "the weights of inserted node " + std::to_string(n) + " do not sum to 1";
    } else if (f == NodeFate::Kept || f == NodeFate::Moved) {
      if (s < 0 || s >= l.input_nodes) return "node " + std::to_string(n) + " has no input node";
      if (seen[static_cast<std::size_t>(s)]++) return "input node " + std::to_string(s) + " is the source of two nodes";
    } else {
      return "output node " + std::to_string(n) + " is " + node_fate_name(f);
    }
  }
  if (inserted != l.inserted.size()) return "insertion records for nodes that are not inserted";
  for (const RemovedNode& r : l.removed_nodes) {
    if (r.node < 0 || r.node >= l.input_nodes) return "removed node " + std::to_string(r.node) + " out of range";
    if (r.fate != NodeFate::Merged && r.fate != NodeFate::Deleted)
      return "removed node " + std::to_string(r.node) + " is " + node_fate_name(r.fate);
    if (r.fate == NodeFate::Merged && (r.into < 0 || r.into >= l.output_nodes()))
      return "node " + std::to_string(r.node) + " merged into no output node";
    if (seen[static_cast<std::size_t>(r.node)]++) return "input node " + std::to_string(r.node) + " is both kept and removed";
  }
  for (std::size_t s = 0; s < seen.size(); ++s)
    if (!seen[s]) return "input node " + std::to_string(s) + " is not accounted for";
  std::vector<std::uint8_t> used(static_cast<std::size_t>(std::max<Index>(l.input_elements, 0)), 0);
  for (Index e : l.element_source) {
    if (e == kNoIndex) continue;
    if (e < 0 || e >= l.input_elements) return "element source " + std::to_string(e) + " out of range";
    if (used[static_cast<std::size_t>(e)]++) return "input element " + std::to_string(e) + " is kept twice";
  }
  return {};
}

}  // namespace pam::lineage
