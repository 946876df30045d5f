#include "coarsen/rejection.h"

namespace pam::coarsen {

const char* rejection_name(Rejection r) {
  static constexpr const char* kNames[kRejectionCount] = {
      "none", "unclassified", "vertex", "different_entities", "off_edge", "off_face",
      "exposure", "link", "long_edge", "inverted", "fold", "quality"};
  return kNames[static_cast<int>(r)];
}

}  // namespace pam::coarsen
