#include "smooth/element_shape_cache.h"

#include <gtest/gtest.h>

#include <limits>

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::BoxConstraints;

constexpr double kNoFloor = -std::numeric_limits<double>::infinity();

TEST(SmoothElementShapeCache, PatchShapeIsTheFreshMeasurement) {
  Mesh m = testing::cube_grid(3, ElementType::Tetrahedron);
  const BoxConstraints box(m);
  testing::perturb(m, box, 1.0 / 3, 0.3, 7);
  const SmoothingDomain d(m, box);
  ElementShapeCache cache(d);
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
    const PatchShape fresh = patch_shape(m, d, n);
    const PatchShape cached = cache.patch_shape(m, d, n);
    EXPECT_EQ(cached.worst_mean_ratio, fresh.worst_mean_ratio);
    EXPECT_EQ(cached.invalid, fresh.invalid);
  }
}

TEST(SmoothElementShapeCache, StoredTrialFollowsAMove) {
  Mesh m = testing::cube_grid(2, ElementType::Tetrahedron);
  const BoxConstraints box(m);
  const SmoothingDomain d(m, box);
  ElementShapeCache cache(d);
  const Index centre = testing::grid_node(2, 1, 1, 1);
  const Index neighbour = testing::grid_node(2, 2, 1, 1);
  cache.patch_shape(m, d, centre);
  cache.patch_shape(m, d, neighbour);
  m.point(centre)[0] += 0.2;
  PatchShape trial;
  ASSERT_TRUE(cache.measure_trial(m, d, centre, 0, kNoFloor, &trial));
  EXPECT_EQ(trial.worst_mean_ratio, patch_shape(m, d, centre).worst_mean_ratio);
  cache.store_trial(d, centre);
  // The neighbour shares elements with the moved node: it sees the move.
  EXPECT_EQ(cache.patch_shape(m, d, neighbour).worst_mean_ratio, patch_shape(m, d, neighbour).worst_mean_ratio);
  EXPECT_EQ(cache.patch_shape(m, d, centre).worst_mean_ratio, patch_shape(m, d, centre).worst_mean_ratio);
}

TEST(SmoothElementShapeCache, TrialStopsAtTheFirstFailure) {
  Mesh m = testing::cube_grid(2, ElementType::Tetrahedron);
  const BoxConstraints box(m);
  const SmoothingDomain d(m, box);
  ElementShapeCache cache(d);
  const Index centre = testing::grid_node(2, 1, 1, 1);
  const PatchShape before = cache.patch_shape(m, d, centre);
  // Through the far side of the patch: some element inverts.
  m.point(centre)[0] += 1.5;
  EXPECT_FALSE(cache.measure_trial(m, d, centre, 0, kNoFloor, nullptr));
  // A floor above every element fails on the first one.
  m.point(centre)[0] -= 1.5;
  PatchShape shape;
  EXPECT_FALSE(cache.measure_trial(m, d, centre, 0, 2.0, &shape));
  EXPECT_TRUE(cache.measure_trial(m, d, centre, 0, before.worst_mean_ratio - 1e-9, &shape));
  EXPECT_EQ(shape.worst_mean_ratio, before.worst_mean_ratio);
  // After a stopped trial is stored, the unmeasured elements are measured again.
  m.point(centre)[1] += 0.1;
  EXPECT_FALSE(cache.measure_trial(m, d, centre, 0, 2.0, nullptr));
  cache.store_trial(d, centre);
  EXPECT_EQ(cache.patch_shape(m, d, centre).worst_mean_ratio, patch_shape(m, d, centre).worst_mean_ratio);
}

}  // namespace
}  // namespace pam::smooth
