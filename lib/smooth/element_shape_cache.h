#pragma once
// The mean ratio and exact validity of the domain's elements, remembered
// within one sweep. A kernel measures a node's patch before and after each
// trial move; the "before" of one node is mostly the "after" already
// measured for its neighbours, and an element only changes when one of its
// nodes moves. Values are the very numbers mean_ratio() and is_valid() give
// for the current coordinates, so a kernel using the cache decides exactly
// as one measuring afresh. The cache is valid only while every move of a
// node is reported through store_patch(); a sweep builds its own.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "smooth/node_patch.h"
#include "smooth/smoothing_domain.h"

namespace pam::smooth {

class ElementShapeCache {
 public:
  explicit ElementShapeCache(const SmoothingDomain& domain);

  // The patch of `node` at the current coordinates; measures (and
  // remembers) the elements not known yet.
  PatchShape patch_shape(const Mesh& mesh, const SmoothingDomain& domain, Index node);

  // Measures the patch of `node` at the current coordinates into the
  // pending values, without remembering them, and stops as soon as the
  // patch is known to fail: more than `max_invalid` invalid elements, or an
  // element whose mean ratio is <= `must_exceed` (pass -infinity for no
  // such floor). Returns false when it stopped early.
  bool measure_trial(const Mesh& mesh, const SmoothingDomain& domain, Index node, std::size_t max_invalid,
                     double must_exceed, PatchShape* shape);

  // The node moved to where measure_trial() last measured it: its patch's
  // pending values become the known ones (elements an early stop left
  // unmeasured are measured again when asked).
  void store_trial(const SmoothingDomain& domain, Index node);

  // The same with the pending values in `trial`, so that threads measuring
  // nodes whose patches share no element (node_colouring.h) can use one
  // cache at once, each with its own Trial.
  struct Trial {
    std::vector<double> mean_ratio;
    std::vector<std::int8_t> valid;
  };
  bool measure_trial(const Mesh& mesh, const SmoothingDomain& domain, Index node, std::size_t max_invalid,
                     double must_exceed, PatchShape* shape, Trial& trial);
  void store_trial(const SmoothingDomain& domain, Index node, const Trial& trial);

 private:
  std::vector<double> mean_ratio_;   // per domain element
  std::vector<std::int8_t> valid_;   // -1 unknown, 0 invalid, 1 valid
  Trial trial_;                      // the single-threaded calls' pending values
};

}  // namespace pam::smooth
