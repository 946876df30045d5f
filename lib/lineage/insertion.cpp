#include "lineage/insertion.h"

namespace pam::lineage {

const char* insertion_kind_name(InsertionKind k) {
  switch (k) {
    case InsertionKind::Interior: return "interior";
    case InsertionKind::BoundaryFace: return "boundary_face";
    case InsertionKind::BoundaryEdge: return "boundary_edge";
  }
  return "interior";
}

}  // namespace pam::lineage
