#pragma once
// Where every node and element of a tool's output came from in its input
// (ARCHITECTURE §2.6), one type for every tool that edits a mesh.
//
// Per output node: kept (the input node of that id, at its exact position),
// moved (the same node elsewhere), or inserted (a mix of input nodes: the
// barycentric weights of the input element it was placed in). Per input node
// that is not in the output: merged (into the output node that took its
// place) or deleted. Per output element: kept (the input element it is) or
// created; an input element no output element keeps was removed.
//
// Nodes and elements are numbered as the meshes number them: nodes by index,
// elements in the all-elements (cell data) order of Mesh::cell_offset. A tool
// that only appends keeps every kept node's id; one that removes nodes
// compacts, and node_source says which input node each output node is.
// compose.h chains the lineages of consecutive stages.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lineage/insertion.h"
#include "mesh/mesh.h"

namespace pam::lineage {

enum class NodeFate : std::uint8_t { Kept, Moved, Inserted, Merged, Deleted };
constexpr int kNodeFateCount = 5;
// "kept", "moved", "inserted", "merged", "deleted".
const char* node_fate_name(NodeFate f);
std::optional<NodeFate> node_fate_from_name(std::string_view name);

enum class ElementFate : std::uint8_t { Kept, Created, Removed };

// What an inserted node is made of: input nodes and their weights (summing
// to 1), the input element it was placed in, and what the inserting tool
// knew of it (kind of split, the entity it lies on, whether it was moved
// onto the design geometry).
struct InsertedNode {
  Index node = kNoIndex;     // output node
  Index element = kNoIndex;  // input element (cell order); kNoIndex when composed from a node inserted earlier
  std::vector<Index> from;   // input nodes
  std::vector<double> weights;
  InsertionKind kind = InsertionKind::Interior;
  Ref entity = 0;
  bool projected = false;
};

// An input node the output does not have.
struct RemovedNode {
  Index node = kNoIndex;  // input node
  NodeFate fate = NodeFate::Deleted;  // Merged or Deleted
  Index into = kNoIndex;  // Merged: the output node that took its place
};

struct Lineage {
  std::vector<std::string> stages;  // the tools, in order (one for a single tool)
  Index input_nodes = 0;
  Index input_elements = 0;
  // Per output node.
  std::vector<NodeFate> node_fate;   // Kept, Moved or Inserted
  std::vector<Index> node_source;    // Kept/Moved: the input node; Inserted: kNoIndex
  std::vector<InsertedNode> inserted;  // the inserted nodes, in node order
  std::vector<RemovedNode> removed_nodes;  // by input node
  // Per output element: the input element it is, kNoIndex when created.
  std::vector<Index> element_source;

  Index output_nodes() const { return static_cast<Index>(node_fate.size()); }
  // The next output node: a kept or moved input node, or an inserted one.
  void add_node(NodeFate fate, Index source) {
    node_fate.push_back(fate);
    node_source.push_back(source);
  }
  void add_inserted(InsertedNode n) {
    add_node(NodeFate::Inserted, kNoIndex);
    inserted.push_back(std::move(n));
  }
  Index output_elements() const { return static_cast<Index>(element_source.size()); }
};

struct LineageCounts {
  std::array<std::int64_t, kNodeFateCount> nodes{};  // by NodeFate
  std::int64_t elements_kept = 0, elements_created = 0, elements_removed = 0;
};
LineageCounts counts(const Lineage& l);

// The lineage of a tool that keeps the connectivity and the node ids
// (reassign, smooth): each node kept where its position is bitwise the
// input's, moved elsewhere; each element kept. Throws BadInput when the
// meshes differ in node or element count.
Lineage same_connectivity(std::string tool, const Mesh& input, const Mesh& output);

// The lineage of a tool that appends nodes and elements (refine): output
// nodes below input.node_count() keep their id, kept or moved by position;
// the rest are the `insertions` (one per new node, in node order), their
// weights on input nodes from the input simplex each names
// (insertion_weights.h); elements from element_source (per output element,
// kNoIndex when created). Throws Internal when an appended node has no
// insertion record.
Lineage with_insertions(std::string tool, const Mesh& input, const Mesh& output,
                        std::span<const Insertion> insertions, std::vector<Index> element_source);

// Where `l` does not describe going from `input` to `output`: node or
// element counts, a kept node not at its input position bit for bit, a node
// kept or moved whose source is out of the input. The first problem found,
// or an empty string.
std::string mismatch(const Lineage& l, const Mesh& input, const Mesh& output);

// Every node and element accounted for: each input node is the source of
// exactly one output node or removed; sources and weights in range, weights
// summing to 1. The first problem found, or an empty string.
std::string inconsistency(const Lineage& l);

}  // namespace pam::lineage
