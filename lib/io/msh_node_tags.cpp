#include "io/msh_node_tags.h"

#include <algorithm>

namespace pam {

bool MshNodeTags::insert(std::uint64_t tag, Index index) {
  if (tag < dense_limit_) {
    if (tag >= dense_.size()) dense_.resize(std::min<std::uint64_t>(dense_limit_, std::max<std::uint64_t>(tag + 1, 2 * dense_.size())), kNoIndex);
    if (dense_[tag] != kNoIndex) return false;
    dense_[tag] = index;
    return true;
  }
  return sparse_.emplace(tag, index).second;
}

Index MshNodeTags::find_beyond_dense(std::uint64_t tag) const {
  if (tag < dense_limit_) return kNoIndex;  // in the dense range, past every tag given
  auto it = sparse_.find(tag);
  return it == sparse_.end() ? kNoIndex : it->second;
}

}  // namespace pam
