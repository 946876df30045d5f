#pragma once
// gmsh node tags -> pam's 0-based node indices. Tags are positive and may be
// sparse; a dense table serves the usual contiguous numbering, a hash map
// the tags far beyond the node count (so a tag of 10^12 costs no memory).
// Only lookups are made: no hash iteration order can reach the output.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

class MshNodeTags {
 public:
  // `node_count`: the number of nodes the file announces (bounds the dense table).
  explicit MshNodeTags(std::size_t node_count) : dense_limit_(2 * static_cast<std::uint64_t>(node_count) + 1024) {}

  // False when `tag` already has an index.
  bool insert(std::uint64_t tag, Index index);
  // kNoIndex for a tag no node has. The dense case inline: it runs once per
  // node of every element of a model.
  Index find(std::uint64_t tag) const { return tag < dense_.size() ? dense_[tag] : find_beyond_dense(tag); }

 private:
  Index find_beyond_dense(std::uint64_t tag) const;

  std::uint64_t dense_limit_;
  std::vector<Index> dense_;
  std::unordered_map<std::uint64_t, Index> sparse_;
};

}  // namespace pam
