#include "hex/sweep_auto.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pam::hex {
namespace {

SweepPart part_of(int layers, double length) {
  SweepPart p;
  p.sweep = true;
  p.layers = layers;
  p.length = length;
  return p;
}

TEST(SweepAuto, LayersAtOldThicknessTellALengthChangeFromACrossSectionChange) {
  // The crank's board: 8 layers, 4.0009 long against 4 in the old mesh.
  EXPECT_EQ(layers_at_old_thickness(part_of(8, 4.000937), 4.0), 8);
  // The crank's right tip: 6 layers, 3 -> 6 long.
  EXPECT_EQ(layers_at_old_thickness(part_of(6, 6.0006), 3.0), 12);
  // No old mesh: not known.
  EXPECT_EQ(layers_at_old_thickness(part_of(6, 3.0), 0.0), 0);
  // A layer's worth shorter is still one layer at least.
  EXPECT_EQ(layers_at_old_thickness(part_of(2, 0.1), 2.0), 1);
}

TEST(SweepAuto, LayersAtOldThicknessRoundAHalfUpWithinTheTolerance) {
  // 2 layers, 2.5 long against 2: 2.5 layers, a half, rounds up; so does a
  // half short by rounding alone (a relative 1e-13), which std::lround of
  // the computed quotient would round down.
  EXPECT_EQ(layers_at_old_thickness(part_of(2, 2.5), 2.0), 3);
  const double short_by_rounding = 2.5 * (1 - 1e-13);
  ASSERT_LT(2 * short_by_rounding / 2.0, 2.5);
  EXPECT_EQ(layers_at_old_thickness(part_of(2, short_by_rounding), 2.0), 3);
  // Clearly under a half: down.
  EXPECT_EQ(layers_at_old_thickness(part_of(2, 2.49), 2.0), 2);
}

}  // namespace
}  // namespace pam::hex
