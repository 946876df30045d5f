#pragma once
// A size map as the caller gives it to refine: one target edge length per
// input node (an isotropic map, as MMG takes one), where it came from, and
// the gradation limit to apply to it first. refine/size_field.h turns it
// into the sizes refinement aims at.

#include <string>
#include <vector>

namespace pam::sizing {

struct SizeMap {
  std::vector<double> sizes;  // one per input node, positive and finite; empty: no map
  std::string source;         // the .sol file or "point data NAME", for the report
  // G > 1: sizes limited to grow by at most (G - 1) per unit length first
  // (refine/size_gradation.h, MMG's -hgrad); 0: the map as given.
  double gradation = 0;
  bool empty() const { return sizes.empty(); }
};

}  // namespace pam::sizing
