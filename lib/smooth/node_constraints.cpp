#include "smooth/node_constraints.h"

namespace pam::smooth {

const char* node_motion_name(NodeMotion m) {
  switch (m) {
    case NodeMotion::Fixed: return "fixed";
    case NodeMotion::Curve: return "curve";
    case NodeMotion::Surface: return "surface";
    case NodeMotion::Free: return "free";
  }
  return "?";
}

NodeMotion FreeExceptListed::motion(Index node) const {
  const auto i = static_cast<std::size_t>(node);
  return i < fixed_.size() && fixed_[i] ? NodeMotion::Fixed : NodeMotion::Free;
}

}  // namespace pam::smooth
