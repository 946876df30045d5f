#include "packing/local_feature_size.h"

#include <algorithm>
#include <limits>

#include "model/design_model.h"

namespace pam::packing {

namespace {

void close(const MeshModel& model, EntityKey e, std::vector<EntityKey>& out) {
  out.push_back(e);
  if (e.dim == 0) return;
  for (int b : model.boundary(e)) close(model, {e.dim - 1, b}, out);
}

// The geometry nodes' entities: the lowest-dimension mesh-model entity each
// lies on ({-1, 0}: none, or the 2D domain itself).
std::vector<EntityKey> node_entities(const MeshModel& model) {
  const DesignModel& design = model.design();
  const bool solid = design.top_dimension() >= 3;
  constexpr EntityKey kNone{-1, 0};
  std::vector<EntityKey> on(design.node_count(), kNone);
  auto set = [&](Index n, EntityKey e) {
    if (e.dim >= 2 && !solid) return;  // inside the 2D domain: no feature
    on[static_cast<std::size_t>(n)] = e;
  };
  // Higher dimensions first, so a node takes the lowest entity it lies on.
  if (solid)
    for (int f : design.ids(2)) {
      const EntityKey e = model.absorbed_into({2, f});
      for (const auto& t : design.face_triangles(f))
        for (Index n : t) set(n, e);
    }
  for (int d : design.ids(1))
    for (Index n : design.edge_polyline(d)) set(n, model.absorbed_into({1, d}));
  for (int d : design.ids(1)) {
    const std::vector<Index>& line = design.edge_polyline(d);
    if (line.empty()) continue;
    const auto [v0, v1] = design.edge_vertices(d);
    set(line.front(), model.absorbed_into({0, v0}));
    set(line.back(), model.absorbed_into({0, v1}));
  }
  return on;
}

}  // namespace

LocalFeatureSize::LocalFeatureSize(const MeshModel& model) : grid_(std::span<const Vec3>{}) {
  const DesignModel& design = model.design();
  const std::vector<EntityKey> on = node_entities(model);
  std::map<EntityKey, int> index;
  for (std::size_t n = 0; n < on.size(); ++n) {
    if (on[n].dim < 0) continue;
    const auto [it, added] = index.emplace(on[n], static_cast<int>(features_.size()));
    if (added) features_.push_back(on[n]);
    samples_.push_back({design.node_point(static_cast<Index>(n)), it->second});
    points_.push_back(samples_.back().point);
  }
  std::vector<std::vector<EntityKey>> closure(features_.size());
  for (std::size_t f = 0; f < features_.size(); ++f) {
    close(model, features_[f], closure[f]);
    std::sort(closure[f].begin(), closure[f].end());
    closure[f].erase(std::unique(closure[f].begin(), closure[f].end()), closure[f].end());
  }
  const std::size_t n = features_.size();
  incident_.assign(n * n, 0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a; b < n; ++b) {
      std::vector<EntityKey> common;
      std::set_intersection(closure[a].begin(), closure[a].end(), closure[b].begin(), closure[b].end(),
                            std::back_inserter(common));
      incident_[a * n + b] = incident_[b * n + a] = common.empty() ? 0 : 1;
    }
  grid_ = SampleGrid(points_);
}

double LocalFeatureSize::at(const Vec3& x, double reach) const {
  double lfs = std::numeric_limits<double>::infinity();
  std::vector<int> seen;  // features met so far, nearest first
  grid_.nearest_first(x, [&](std::size_t s, double d) {
    if (d > reach) return true;
    const int f = samples_[s].feature;
    if (std::find(seen.begin(), seen.end(), f) != seen.end()) return false;
    for (int g : seen)
      if (!incident(f, g)) {
        lfs = d;  // f and g are both within d
        return true;
      }
    seen.push_back(f);
    return false;
  });
  return lfs;
}

std::vector<double> local_feature_size_at_boundary(const Mesh& mesh, const LocalFeatureSize& lfs,
                                                   std::span<const double> reach) {
  std::vector<double> out(mesh.node_count(), std::numeric_limits<double>::infinity());
  if (lfs.samples().empty()) return out;
  std::vector<std::uint8_t> boundary(mesh.node_count(), 0);
  auto mark = [&](ElementType type) {
    const ElementBlock& b = mesh.block(type);
    for (std::size_t e = 0; e < b.size(); ++e)
      for (int k = 0; k < nodes_per_element(type); ++k) boundary[static_cast<std::size_t>(b.element(e)[k])] = 1;
  };
  mark(ElementType::Edge);
  if (!mesh.block(ElementType::Tetrahedron).empty()) mark(ElementType::Triangle);
  for (Index c : mesh.corners)
    if (c >= 0 && static_cast<std::size_t>(c) < boundary.size()) boundary[static_cast<std::size_t>(c)] = 1;
  for (std::size_t n = 0; n < out.size(); ++n) {
    if (!boundary[n]) continue;
    const double* p = mesh.point(static_cast<Index>(n));
    out[n] = lfs.at({p[0], p[1], p[2]}, reach.empty() ? std::numeric_limits<double>::infinity() : reach[n]);
  }
  return out;
}

}  // namespace pam::packing
