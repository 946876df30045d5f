#include "lineage/compose.h"

#include <algorithm>
#include <unordered_map>

#include "core/error.h"

namespace pam::lineage {

namespace {

// Where each node of A's output came from, as a mix of X's nodes.
struct Mix {
  std::vector<Index> from;
  std::vector<double> weights;
  void add(Index n, double w) {
    for (std::size_t k = 0; k < from.size(); ++k)
      if (from[k] == n) {
        weights[k] += w;
        return;
      }
    from.push_back(n);
    weights.push_back(w);
  }
};

}  // namespace

Lineage compose(const Lineage& a, const Lineage& b) {
  if (b.input_nodes != a.output_nodes() || b.input_elements != a.output_elements())
    throw_bad_input("cannot compose lineages", "", 0,
                    "the second stage's input has " + std::to_string(b.input_nodes) + " nodes and " +
                        std::to_string(b.input_elements) + " elements, the first stage's output " +
                        std::to_string(a.output_nodes()) + " and " + std::to_string(a.output_elements()));
  Lineage c;
  c.stages = a.stages;
  c.stages.insert(c.stages.end(), b.stages.begin(), b.stages.end());
  c.input_nodes = a.input_nodes;
  c.input_elements = a.input_elements;

  // A's insertion record of each of its inserted output nodes.
  std::vector<Index> a_inserted(static_cast<std::size_t>(a.output_nodes()), kNoIndex);
  for (std::size_t i = 0; i < a.inserted.size(); ++i) a_inserted[static_cast<std::size_t>(a.inserted[i].node)] = static_cast<Index>(i);

  std::size_t next_b = 0;
  c.node_fate.reserve(b.node_fate.size());
  c.node_source.reserve(b.node_source.size());
  for (Index z = 0; z < b.output_nodes(); ++z) {
    const NodeFate fb = b.node_fate[static_cast<std::size_t>(z)];
    if (fb != NodeFate::Inserted) {
      const Index y = b.node_source[static_cast<std::size_t>(z)];
      const NodeFate fa = a.node_fate[static_cast<std::size_t>(y)];
      if (fa == NodeFate::Inserted) {
        InsertedNode n = a.inserted[static_cast<std::size_t>(a_inserted[static_cast<std::size_t>(y)])];
        n.node = z;
        c.add_inserted(std::move(n));
      } else {
        c.add_node(fa == NodeFate::Kept && fb == NodeFate::Kept ? NodeFate::Kept : NodeFate::Moved,
                   a.node_source[static_cast<std::size_t>(y)]);
      }
      continue;
    }
    const InsertedNode& in = b.inserted[next_b++];
    Mix mix;
    for (std::size_t k = 0; k < in.from.size(); ++k) {
      const Index y = in.from[k];
      if (a.node_fate[static_cast<std::size_t>(y)] == NodeFate::Inserted) {
        const InsertedNode& ay = a.inserted[static_cast<std::size_t>(a_inserted[static_cast<std::size_t>(y)])];
        for (std::size_t j = 0; j < ay.from.size(); ++j) mix.add(ay.from[j], in.weights[k] * ay.weights[j]);
      } else {
        mix.add(a.node_source[static_cast<std::size_t>(y)], in.weights[k]);
      }
    }
    InsertedNode n = in;
    n.node = z;
    n.element = in.element == kNoIndex ? kNoIndex : a.element_source[static_cast<std::size_t>(in.element)];
    n.from = std::move(mix.from);
    n.weights = std::move(mix.weights);
    c.add_inserted(std::move(n));
  }

  // Y's nodes: the Z node each became (kept or moved), or how B removed it.
  std::vector<Index> y_to_z(static_cast<std::size_t>(b.input_nodes), kNoIndex);
  for (Index z = 0; z < b.output_nodes(); ++z)
    if (b.node_source[static_cast<std::size_t>(z)] != kNoIndex) y_to_z[static_cast<std::size_t>(b.node_source[static_cast<std::size_t>(z)])] = z;
  std::unordered_map<Index, const RemovedNode*> b_removed;  // lookups only
  for (const RemovedNode& r : b.removed_nodes) b_removed[r.node] = &r;
  auto fate_through_b = [&](Index y, RemovedNode& out) {
    if (y_to_z[static_cast<std::size_t>(y)] != kNoIndex) {
      out.fate = NodeFate::Merged;
      out.into = y_to_z[static_cast<std::size_t>(y)];
      return;
    }
    const auto it = b_removed.find(y);
    if (it != b_removed.end() && it->second->fate == NodeFate::Merged) {
      out.fate = NodeFate::Merged;
      out.into = it->second->into;
    } else {
      out.fate = NodeFate::Deleted;
      out.into = kNoIndex;
    }
  };
  for (const RemovedNode& r : a.removed_nodes) {
    RemovedNode out{r.node, NodeFate::Deleted, kNoIndex};
    if (r.fate == NodeFate::Merged) fate_through_b(r.into, out);
    c.removed_nodes.push_back(out);
  }
  for (const RemovedNode& r : b.removed_nodes) {
    if (a.node_fate[static_cast<std::size_t>(r.node)] == NodeFate::Inserted) continue;  // no input node of X
    RemovedNode out{a.node_source[static_cast<std::size_t>(r.node)], NodeFate::Deleted, kNoIndex};
    if (r.fate == NodeFate::Merged) {
      out.fate = NodeFate::Merged;
      out.into = r.into;
    }
    c.removed_nodes.push_back(out);
  }
  std::sort(c.removed_nodes.begin(), c.removed_nodes.end(),
            [](const RemovedNode& p, const RemovedNode& q) { return p.node < q.node; });

  c.element_source.resize(b.element_source.size(), kNoIndex);
  for (std::size_t e = 0; e < b.element_source.size(); ++e) {
    const Index y = b.element_source[e];
    if (y != kNoIndex) c.element_source[e] = a.element_source[static_cast<std::size_t>(y)];
  }
  return c;
}

}  // namespace pam::lineage
