#include "hex/sheet_auto.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hex/hex_validity.h"
#include "hex/sheet_aspect_ratio.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

HexMesh block_scaled_in_x(double sx) {
  Mesh m = test::hex_grid(3, 3, 3);
  for (std::size_t n = 0; n < m.node_count(); ++n) m.coords[3 * n] *= sx;
  return hex_mesh_from(m, "block");
}

// A 3x3x3 block narrowed in x towards its top like the cone (Figure 15):
// the x widths of the three z layers are 1.25, 0.75 and 0.375, so an x
// sheet's hexes have AR 0.8, 1.33 and 2.67 along x: the sheet's mean (1.6)
// is within [0.7, 2], its top hexes pressed past 2. The top z layer's AR is
// 0.69, out of those bounds (the trials run only on a mesh with some sheet
// out of bounds).
HexMesh block_narrowing_in_x() {
  Mesh m = test::hex_grid(3, 3, 3);
  const double scale[4] = {1.5, 1.0, 0.5, 0.25};  // by z level
  for (std::size_t n = 0; n < m.node_count(); ++n)
    m.coords[3 * n] *= scale[static_cast<int>(std::lround(m.coords[3 * n + 2]))];
  return hex_mesh_from(m, "block");
}

TEST(SheetAuto, AnXSheetPressedAtTheNarrowEndIsRemovedThoughItsMeanIsWithinBounds) {
  HexMesh h = block_narrowing_in_x();
  AutoOptions o;
  o.min_ar = 0.7;
  const std::size_t out = hexes_out_of_bounds(h, o.min_ar, o.max_ar);
  EXPECT_GE(out, 9u);  // the top layer at least
  const AutoResult r = auto_sheets(h, nullptr, o);
  ASSERT_FALSE(r.operations.empty());
  const SheetOperation& first = r.operations.front();
  EXPECT_EQ(first.kind, "remove");
  EXPECT_TRUE(first.pressed_hexes);
  EXPECT_EQ(first.refusal, Refusal::None) << first.reason;
  EXPECT_EQ(first.hexes, 9u);
  EXPECT_GT(first.most_pressed, o.max_ar);
  EXPECT_LE(first.aspect_ratio_before, o.max_ar);
  EXPECT_EQ(first.out_of_bounds_before, out);
  EXPECT_LT(first.out_of_bounds_after * 27, first.out_of_bounds_before * 18);  // fewer per hex
  EXPECT_GE(r.removal_trials, 1);
  EXPECT_EQ(h.hexes.size() % 9, 0u);
  EXPECT_LT(h.hexes.size(), 27u + 1);
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  // Without the trials only the sheets' means decide: the top layer is split, nothing removed.
  HexMesh plain = block_narrowing_in_x();
  AutoOptions none = o;
  none.max_removal_trials = 0;
  const AutoResult p = auto_sheets(plain, nullptr, none);
  ASSERT_FALSE(p.operations.empty());
  for (const SheetOperation& op : p.operations) EXPECT_EQ(op.kind, "split");
  EXPECT_GT(plain.hexes.size(), 27u);
  // With the default bounds every sheet is within them: no trial at all.
  HexMesh within = block_narrowing_in_x();
  const AutoResult w = auto_sheets(within, nullptr, AutoOptions{});
  EXPECT_TRUE(w.operations.empty());
  EXPECT_EQ(w.removal_trials, 0);
}

TEST(SheetAuto, APressedHexesRemovalWhoseSmoothedResultLowersTheScaledJacobianIsNotKept) {
  HexMesh h = block_narrowing_in_x();
  const HexMesh before = h;
  AutoOptions o;
  o.min_ar = 0.7;
  o.max_operations = 0;  // the trials only
  int calls = 0;
  // A "smoothing" that pulls a corner of the first hex most of the way to
  // the opposite one: the trial's min scaled Jacobian drops.
  o.smooth = [&calls](HexMesh& m, const std::vector<std::uint8_t>& changed) {
    ++calls;
    EXPECT_EQ(changed.size(), m.hexes.size());
    const Vec3 a = m.points[m.hexes[0][0]];
    Vec3& b = m.points[m.hexes[0][6]];
    b = a + 0.2 * (b - a);
  };
  const AutoResult r = auto_sheets(h, nullptr, o);
  ASSERT_FALSE(r.operations.empty());
  EXPECT_GE(calls, 1);
  for (const SheetOperation& op : r.operations) {
    if (!op.pressed_hexes) continue;
    EXPECT_TRUE(op.refusal == Refusal::NoGain || op.refusal != Refusal::None) << op.reason;
    if (op.refusal == Refusal::NoGain) {
      EXPECT_NE(op.reason.find("min scaled Jacobian"), std::string::npos) << op.reason;
    }
  }
  EXPECT_EQ(r.operations.front().refusal, Refusal::NoGain);
  EXPECT_EQ(h.hexes.size(), before.hexes.size());
  EXPECT_EQ(h.points, before.points);
}

TEST(SheetAuto, SplitsStopAtTheHexBudget) {
  HexMesh h = block_scaled_in_x(3);  // three x sheets at AR 1/3, each split into 3 (+18 hexes)
  AutoOptions o;
  o.max_hexes = 27 + 18;  // room for one
  const AutoResult r = auto_sheets(h, nullptr, o);
  ASSERT_EQ(r.operations.size(), 1u);
  EXPECT_EQ(r.operations[0].refusal, Refusal::None);
  EXPECT_EQ(h.hexes.size(), 45u);
  ASSERT_EQ(r.left.size(), 2u);
  for (const SheetLeft& l : r.left) EXPECT_NE(l.why.find("past 45 hexes"), std::string::npos) << l.why;
}

TEST(SheetAuto, SplitPartsBringTheLayersNearOne) {
  const AutoOptions o;  // [0.6, 2]
  EXPECT_EQ(split_parts(0.55, o), 2);
  EXPECT_EQ(split_parts(0.4, o), 3);  // 2.5 rounds up
  EXPECT_EQ(split_parts(0.2, o), 5);
  EXPECT_EQ(split_parts(0.59, AutoOptions{1.1, 0.6, 10}), 2);  // never fewer than two
  EXPECT_EQ(split_parts(0.3, AutoOptions{1.0, 0.6, 10}), 3);
  EXPECT_EQ(split_parts(0.3, AutoOptions{0.8, 0.5, 10}), 2);   // three would pass max_ar
  EXPECT_EQ(split_parts(0.001, o), 64);  // at most 64 parts
  EXPECT_EQ(split_parts(0.0, o), 64);
}

TEST(SheetAuto, AStretchedBlockHasItsLongLayersSplit) {
  HexMesh h = block_scaled_in_x(3);  // x sheets at AR 1/3
  const AutoResult r = auto_sheets(h, nullptr, AutoOptions{});
  ASSERT_EQ(r.operations.size(), 3u);
  for (const SheetOperation& op : r.operations) {
    EXPECT_EQ(op.kind, "split");
    EXPECT_EQ(op.parts, 3);
    EXPECT_EQ(op.refusal, Refusal::None);
    EXPECT_NEAR(op.aspect_ratio_after, 1.0, 1e-12);
  }
  EXPECT_TRUE(r.within_bounds());
  EXPECT_EQ(h.hexes.size(), 81u);
}

TEST(SheetAuto, APressedBlockLosesLayersUntilTheLastIsTheWholeThickness) {
  HexMesh h = block_scaled_in_x(0.3);  // x sheets at AR 10/3
  const AutoResult r = auto_sheets(h, nullptr, AutoOptions{});
  ASSERT_EQ(r.operations.size(), 2u);
  EXPECT_EQ(r.operations[0].kind, "remove");
  EXPECT_EQ(r.operations[1].kind, "remove");
  EXPECT_TRUE(r.within_bounds());
  EXPECT_EQ(h.hexes.size(), 9u);
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  // Tighter bounds: the last layer cannot go, and the driver says why.
  const AutoResult tight = auto_sheets(h, nullptr, AutoOptions{1.05, 0.6, 10});
  ASSERT_EQ(tight.operations.size(), 1u);
  EXPECT_EQ(tight.operations[0].refusal, Refusal::OppositeBoundaryFaces);
  ASSERT_EQ(tight.left.size(), 1u);
  EXPECT_EQ(tight.left[0].why, tight.operations[0].reason);
}

TEST(SheetAuto, ChangedHexesAreTheNewOnesAndThoseWithMovedNodes) {
  HexMesh h = block_scaled_in_x(3);
  std::vector<double> input;
  for (const Vec3& p : h.points) input.insert(input.end(), p.begin(), p.end());
  EXPECT_EQ(changed_hexes(h, input), std::vector<std::uint8_t>(27, 0));
  h.points[21][1] += 0.01;  // node (1, 1, 1): eight hexes
  const std::vector<std::uint8_t> c = changed_hexes(h, input);
  EXPECT_EQ(std::count(c.begin(), c.end(), 1), 8);
}

}  // namespace
}  // namespace pam::hex
