#pragma once
// A set of node ids that is emptied in constant time: a stamp per node, the
// set being the nodes holding the current stamp. Coarsen's checks collect
// the distinct nodes of a star many thousand times; sorting each list to
// drop its repeats cost more than the checks on the nodes.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace pam::coarsen {

class NodeMarks {
 public:
  // Empties the set, for ids below `nodes`.
  void clear(std::size_t nodes) {
    if (stamps_.size() < nodes) stamps_.resize(nodes, 0);
    if (++stamp_ == 0) {  // wrapped: no old stamp may read as current
      std::fill(stamps_.begin(), stamps_.end(), 0);
      stamp_ = 1;
    }
  }
  bool has(Index n) const { return stamps_[static_cast<std::size_t>(n)] == stamp_; }
  // Adds n; false when it was in the set already.
  bool add(Index n) {
    std::uint32_t& s = stamps_[static_cast<std::size_t>(n)];
    if (s == stamp_) return false;
    s = stamp_;
    return true;
  }

 private:
  std::vector<std::uint32_t> stamps_;
  std::uint32_t stamp_ = 0;
};

}  // namespace pam::coarsen
