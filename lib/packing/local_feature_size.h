#pragma once
// The local feature size (Ruppert; paper §5.1.2): lfs(x) is the radius of
// the smallest ball centred at x that meets two non-incident features of the
// model: vertices and edges, and for a solid its faces too (two features are
// incident when their closures share an entity: a common vertex, or one
// bounds the other).
//
// Measured on the design model's geometry mesh, over the mesh-model
// entities (a design entity absorbed into a composite is no feature of its
// own): each geometry node stands for the lowest entity it lies on, and the
// features are visited nearest node first until two non-incident ones are
// within reach, so lfs(x) is over by at most the distance from a feature's
// nearest point to its nearest node (half the geometry mesh's spacing).
// Inside the domain lfs is left to the caller: a 1-Lipschitz limit over the
// mesh from the boundary values bounds it from above.

#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <vector>

#include "geom/vec3.h"
#include "mesh/mesh.h"
#include "packing/sample_grid.h"
#include "vt/mesh_model.h"

namespace pam::packing {

struct FeatureSample {
  Vec3 point{};
  int feature = 0;  // index into LocalFeatureSize::features()
};

class LocalFeatureSize {
 public:
  explicit LocalFeatureSize(const MeshModel& model);
  LocalFeatureSize(const LocalFeatureSize&) = delete;
  LocalFeatureSize& operator=(const LocalFeatureSize&) = delete;

  // +infinity when fewer than two non-incident features are within `reach`
  // of x (the search stops there: past the numerical spacing at x, lfs
  // does not change gns).
  double at(const Vec3& x, double reach = std::numeric_limits<double>::infinity()) const;

  const std::vector<EntityKey>& features() const { return features_; }
  const std::vector<FeatureSample>& samples() const { return samples_; }
  bool incident(int a, int b) const {
    return incident_[static_cast<std::size_t>(a) * features_.size() + static_cast<std::size_t>(b)] != 0;
  }

 private:
  std::vector<EntityKey> features_;
  std::vector<FeatureSample> samples_;
  std::vector<Vec3> points_;  // the samples' points, for the grid
  std::vector<std::uint8_t> incident_;
  SampleGrid grid_;
};

// lfs at each node of `mesh` on its boundary (on an edge element, a
// boundary or interface triangle of a volume mesh, or a corner), searched
// up to reach[n] (empty: everywhere); every other node, and a node whose
// lfs is past its reach, +infinity.
std::vector<double> local_feature_size_at_boundary(const Mesh& mesh, const LocalFeatureSize& lfs,
                                                   std::span<const double> reach = {});

}  // namespace pam::packing
