#include "smooth/element_shape_cache.h"

#include <algorithm>
#include <limits>

namespace pam::smooth {

ElementShapeCache::ElementShapeCache(const SmoothingDomain& domain)
    : mean_ratio_(domain.element_count(), 0.0), valid_(domain.element_count(), -1) {}

PatchShape ElementShapeCache::patch_shape(const Mesh& mesh, const SmoothingDomain& domain, Index node) {
  PatchShape s;
  s.worst_mean_ratio = std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t e = static_cast<std::size_t>(elems[i]);
    if (valid_[e] < 0) {
      const ElementView v = domain.view(mesh, e);
      mean_ratio_[e] = mean_ratio(mesh, domain.frame(), v);
      valid_[e] = is_valid(mesh, domain.frame(), v) ? 1 : 0;
    }
    s.worst_mean_ratio = std::min(s.worst_mean_ratio, mean_ratio_[e]);
    if (!valid_[e]) ++s.invalid;
  }
  return s;
}

bool ElementShapeCache::measure_trial(const Mesh& mesh, const SmoothingDomain& domain, Index node,
                                      std::size_t max_invalid, double must_exceed, PatchShape* shape) {
  return measure_trial(mesh, domain, node, max_invalid, must_exceed, shape, trial_);
}

void ElementShapeCache::store_trial(const SmoothingDomain& domain, Index node) { store_trial(domain, node, trial_); }

bool ElementShapeCache::measure_trial(const Mesh& mesh, const SmoothingDomain& domain, Index node,
                                      std::size_t max_invalid, double must_exceed, PatchShape* shape, Trial& trial) {
  PatchShape s;
  s.worst_mean_ratio = std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  trial.mean_ratio.resize(count);
  trial.valid.resize(count);
  bool complete = true;
  for (std::size_t i = 0; i < count; ++i) {
    const ElementView v = domain.view(mesh, static_cast<std::size_t>(elems[i]));
    const double q = mean_ratio(mesh, domain.frame(), v);
    const bool valid = is_valid(mesh, domain.frame(), v);
    trial.mean_ratio[i] = q;
    trial.valid[i] = valid ? 1 : 0;
    s.worst_mean_ratio = std::min(s.worst_mean_ratio, q);
    if (!valid) ++s.invalid;
    if (s.invalid > max_invalid || q <= must_exceed) {
      complete = false;
      trial.mean_ratio.resize(i + 1);
      trial.valid.resize(i + 1);
      break;
    }
  }
  if (shape) *shape = s;
  return complete;
}

void ElementShapeCache::store_trial(const SmoothingDomain& domain, Index node, const Trial& trial) {
  std::size_t count = 0;
  const Index* elems = domain.elements_of(node, &count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t e = static_cast<std::size_t>(elems[i]);
    if (i < trial.valid.size()) {
      mean_ratio_[e] = trial.mean_ratio[i];
      valid_[e] = trial.valid[i];
    } else {
      valid_[e] = -1;  // not measured at this position: measure when asked
    }
  }
}

}  // namespace pam::smooth
