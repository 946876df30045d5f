#include "smooth/move_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "quality/mesh_quality.h"
#include "smooth/node_patch.h"

namespace pam::smooth {
namespace {

constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

// True when `x` is further than `y` on the failing side of the bound.
bool is_worse(const Requirement& r, double x, double y) {
  switch (r.op) {
    case CompareOp::Less:
    case CompareOp::LessEqual: return x > y;
    case CompareOp::Greater:
    case CompareOp::GreaterEqual: return x < y;
    case CompareOp::Equal: return std::abs(x - r.bound) > std::abs(y - r.bound);
    // Failing "!=" means sitting on the bound: no value is worse than
    // another, and the first rule already keeps passing elements passing.
    case CompareOp::NotEqual: return false;
  }
  return false;
}

}  // namespace

MoveGuard::MoveGuard(const Mesh& mesh, const std::vector<Requirement>& requirements,
                     const std::vector<std::uint8_t>& movable) {
  for (const Requirement& r : requirements) {
    if (r.subject != RequirementSubject::Metric) continue;
    if (metric_info(r.metric).needs_size)
      throw_bad_input("bad requirement '" + r.expr + "'", "", 0,
                      std::string("'") + metric_name(r.metric) +
                          "' needs a target size, which smoothing does not have; keep a shape metric instead");
    requirements_.push_back(r);
  }
  for (ElementType t : kAllElementTypes) {
    std::vector<Metric>& metrics = metrics_of_type_[static_cast<int>(t)];
    std::vector<int>& slots = slot_of_requirement_[static_cast<int>(t)];
    slots.assign(requirements_.size(), -1);
    if (mesh.block(t).empty()) continue;
    for (std::size_t r = 0; r < requirements_.size(); ++r) {
      const Metric m = requirements_[r].metric;
      if ((requirements_[r].type && *requirements_[r].type != t) || !find_definition(m, t)) continue;
      auto at = std::find(metrics.begin(), metrics.end(), m);
      if (at == metrics.end()) at = metrics.insert(metrics.end(), m);
      slots[r] = static_cast<int>(at - metrics.begin());
    }
  }

  if (requirements_.empty()) return;
  guarded_ = movable.size() == mesh.node_count() ? movable : std::vector<std::uint8_t>(mesh.node_count(), 1);
  // Two passes over the guarded blocks: count each movable node's elements,
  // then file them, giving every element with a movable node the next slot.
  const auto for_each_cell = [&](auto&& visit) {
    Index slot = 0;
    for (ElementType t : kAllElementTypes) {
      if (metrics_of_type_[static_cast<int>(t)].empty()) continue;
      const ElementBlock& block = mesh.block(t);
      for (std::size_t e = 0; e < block.size(); ++e) {
        const Index* v = block.element(e);
        bool any = false;
        for (int k = 0; k < block.stride() && !any; ++k) any = guarded_[static_cast<std::size_t>(v[k])] != 0;
        if (!any) continue;
        const Cell c{t, static_cast<Index>(e), slot++};
        for (int k = 0; k < block.stride(); ++k)
          if (guarded_[static_cast<std::size_t>(v[k])]) visit(static_cast<std::size_t>(v[k]), c);
      }
    }
    return static_cast<std::size_t>(slot);
  };
  node2cells_offsets_.assign(mesh.node_count() + 1, 0);
  const std::size_t slots = for_each_cell([&](std::size_t n, const Cell&) { ++node2cells_offsets_[n + 1]; });
  for (std::size_t n = 0; n < mesh.node_count(); ++n) node2cells_offsets_[n + 1] += node2cells_offsets_[n];
  known_.assign(slots * requirements_.size(), kNotApplicable);
  is_known_.assign(slots, 0);
  node2cells_.resize(node2cells_offsets_.back());
  std::vector<std::size_t> fill(node2cells_offsets_.begin(), node2cells_offsets_.end() - 1);
  for_each_cell([&](std::size_t n, const Cell& c) { node2cells_[fill[n]++] = c; });
}

void MoveGuard::measure(const Mesh& mesh, const Cell& c, double* out) const {
  double values[kMetricCount];
  const std::vector<Metric>& metrics = metrics_of_type_[static_cast<int>(c.type)];
  element_metrics(mesh, c.type, static_cast<std::size_t>(c.index), metrics.data(), metrics.size(), values);
  const std::vector<int>& slots = slot_of_requirement_[static_cast<int>(c.type)];
  for (std::size_t r = 0; r < requirements_.size(); ++r) out[r] = slots[r] >= 0 ? values[slots[r]] : kNotApplicable;
}

bool MoveGuard::allows(Mesh& mesh, Index node, const Vec3& from) {
  if (requirements_.empty()) return true;
  if (!guarded_[static_cast<std::size_t>(node)])
    throw_internal("move guard asked about node " + std::to_string(node) + ", which it was not given as movable");
  const std::size_t begin = node2cells_offsets_[static_cast<std::size_t>(node)];
  const std::size_t end = node2cells_offsets_[static_cast<std::size_t>(node) + 1];
  const std::size_t per_cell = requirements_.size();
  const std::size_t cells = end - begin;
  const Cell* patch = node2cells_.data() + begin;

  bool all_known = true;
  for (std::size_t i = 0; i < cells && all_known; ++i) all_known = is_known_[cell_id(patch[i])] != 0;
  if (!all_known) {
    const Vec3 to = to_vec3(mesh.point(node));
    place(mesh, node, from);
    for (std::size_t i = 0; i < cells; ++i) {
      const std::size_t id = cell_id(patch[i]);
      if (is_known_[id]) continue;
      measure(mesh, patch[i], &known_[id * per_cell]);
      is_known_[id] = 1;
    }
    place(mesh, node, to);
  }
  thread_local std::vector<double> after;  // the patch at the trial position
  after.resize(cells * per_cell);
  for (std::size_t i = 0; i < cells; ++i) measure(mesh, patch[i], &after[i * per_cell]);

  for (std::size_t r = 0; r < per_cell; ++r) {
    const Requirement& req = requirements_[r];
    bool failing_before = false;
    bool any = false;
    double worst_before = 0, worst_after = 0;
    for (std::size_t i = 0; i < cells; ++i) {
      const double b = known_[cell_id(patch[i]) * per_cell + r];
      const double a = after[i * per_cell + r];
      if (std::isnan(b) && std::isnan(a)) continue;  // the metric does not apply here
      const bool passed_before = compare(b, req.op, req.bound);
      if (passed_before && !compare(a, req.op, req.bound)) {
        refused_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
      failing_before = failing_before || !passed_before;
      if (!any || is_worse(req, b, worst_before)) worst_before = b;
      if (!any || is_worse(req, a, worst_after)) worst_after = a;
      any = true;
    }
    if (failing_before && is_worse(req, worst_after, worst_before)) {
      refused_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
  }
  // The move will be made: the trial values become the known ones.
  for (std::size_t i = 0; i < cells; ++i)
    std::copy_n(&after[i * per_cell], per_cell, &known_[cell_id(patch[i]) * per_cell]);
  return true;
}

}  // namespace pam::smooth
