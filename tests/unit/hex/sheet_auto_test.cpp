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

std::vector<double> coords_of(const HexMesh& h) {
  std::vector<double> c;
  for (const Vec3& p : h.points) c.insert(c.end(), p.begin(), p.end());
  return c;
}

TEST(SheetAuto, HexesPressedBecauseTheyGrewAcrossTheAxisAreNoRemovalsCase) {
  // The narrowing block's top hexes are pressed along x (AR 2.67); against
  // a unit grid they contracted along x (0.375) and go as without the old
  // mesh; against an old mesh half as wide they grew along x (ratio 2), so
  // the pressing is a stretch across the axis and nothing is removed.
  const Mesh unit = test::hex_grid(3, 3, 3);
  AutoOptions o;
  o.min_ar = 0.7;
  HexMesh h = block_narrowing_in_x();
  o.size_ratio_meshes = {&unit.coords, nullptr};
  const AutoResult contracted_run = auto_sheets(h, nullptr, o);
  ASSERT_FALSE(contracted_run.operations.empty());
  EXPECT_EQ(contracted_run.operations.front().kind, "remove");
  EXPECT_TRUE(contracted_run.operations.front().pressed_hexes);
  EXPECT_EQ(contracted_run.operations.front().refusal, Refusal::None);

  HexMesh g = block_narrowing_in_x();
  std::vector<double> narrower = coords_of(g);
  for (std::size_t n = 0; n < g.node_count(); ++n) narrower[3 * n] *= 0.5;
  o.size_ratio_meshes = {&narrower, nullptr};
  const AutoResult grown_run = auto_sheets(g, nullptr, o);
  for (const SheetOperation& op : grown_run.operations) EXPECT_NE(op.kind, "remove") << op.sheet;
  EXPECT_EQ(grown_run.removal_trials, 0);
}

TEST(SheetAuto, APressedSheetThatDidNotContractIsRefusedNotContracted) {
  // x sheets at AR 10/3 (0.3 wide, 1 across); the old mesh a grid of 0.3
  // cubes: the x edges did not shrink, the hexes grew across x.
  HexMesh h = block_scaled_in_x(0.3);
  Mesh old = test::hex_grid(3, 3, 3);
  for (double& c : old.coords) c *= 0.3;
  AutoOptions o;
  o.size_ratio_meshes = {&old.coords, nullptr};
  const AutoResult r = auto_sheets(h, nullptr, o);
  ASSERT_FALSE(r.operations.empty());
  for (const SheetOperation& op : r.operations) {
    EXPECT_EQ(op.refusal, Refusal::NotContracted) << op.reason;
    EXPECT_NEAR(op.size_ratio, 1.0, 1e-12);
  }
  EXPECT_EQ(h.hexes.size(), 27u);
  ASSERT_EQ(r.left.size(), 3u);
  for (const SheetLeft& l : r.left) EXPECT_NE(l.why.find("did not contract"), std::string::npos) << l.why;
  // Against a unit grid they contracted (0.3): removed as without it.
  HexMesh g = block_scaled_in_x(0.3);
  const Mesh unit = test::hex_grid(3, 3, 3);
  o.size_ratio_meshes = {&unit.coords, nullptr};
  const AutoResult u = auto_sheets(g, nullptr, o);
  EXPECT_EQ(g.hexes.size(), 9u);
  EXPECT_TRUE(u.within_bounds());
}

TEST(SheetAuto, TheSplitCountComesFromTheSizeRatioWhereTheOldMeshGivesIt) {
  // Old: 1.5 wide (AR 0.67, within bounds); now 4.5 (AR 0.22): the size
  // ratio 3 says three layers, the old ones' shape; the AR alone says 5.
  Mesh old = test::hex_grid(3, 3, 3);
  for (std::size_t n = 0; n < old.node_count(); ++n) old.coords[3 * n] *= 1.5;
  AutoOptions o;
  o.size_ratio_meshes = {&old.coords, nullptr};
  HexMesh h = block_scaled_in_x(4.5);
  const AutoResult r = auto_sheets(h, nullptr, o);
  ASSERT_EQ(r.operations.size(), 3u);
  for (const SheetOperation& op : r.operations) {
    EXPECT_EQ(op.kind, "split");
    EXPECT_EQ(op.parts, 3);
    EXPECT_TRUE(op.parts_from_size_ratio);
    EXPECT_NEAR(op.size_ratio, 3.0, 1e-12);
  }
  EXPECT_EQ(h.hexes.size(), 81u);
  HexMesh plain = block_scaled_in_x(4.5);
  const AutoResult p = auto_sheets(plain, nullptr, AutoOptions{});
  ASSERT_EQ(p.operations.size(), 3u);
  for (const SheetOperation& op : p.operations) {
    EXPECT_EQ(op.parts, 5);
    EXPECT_FALSE(op.parts_from_size_ratio);
  }
  EXPECT_EQ(split_parts(0.22, 3.0, o), 3);
  EXPECT_EQ(split_parts(0.22, std::nan(""), o), 5);
  EXPECT_EQ(split_parts(0.9, 4.0, o), 2);  // four layers of 0.9 would pass max_ar
}

TEST(SheetAuto, FiguresThatDifferByRoundingMakeTheSameDecisions) {
  // Three x sheets at AR 1/3 exactly: the lowest id is split first. Moving
  // the far face of the highest-id end slab out by a few ulps makes that
  // sheet's AR smaller by rounding only; it must still go second, not first.
  HexMesh h = block_scaled_in_x(3);
  const SheetSet sheets = whisker_sheets(h);
  std::vector<int> x_sheets;  // ids of the sheets with their axis along x
  for (const Sheet& s : sheets.sheets)
    if (s.hexes.front().direction == 0) x_sheets.push_back(s.id);
  ASSERT_EQ(x_sheets.size(), 3u);
  const auto slab_of = [&](int id) {  // 0, 1, 2 by the x of its first hex's centre
    double x = 0;
    for (Index n : h.hexes[sheets.sheets[id].hexes.front().hex]) x += h.points[n][0];
    return static_cast<int>(x / 8 / 3);
  };
  int end = -1;
  for (int id : x_sheets)
    if (slab_of(id) != 1) end = std::max(end, id);
  ASSERT_GT(end, x_sheets.front());
  const bool far = slab_of(end) == 2;
  HexMesh g = h;
  for (Vec3& p : g.points)
    if (p[0] == (far ? 9.0 : 0.0))
      for (int k = 0; k < 4; ++k) p[0] = std::nextafter(p[0], far ? 100.0 : -100.0);
  const SheetSet moved = whisker_sheets(g);
  ASSERT_LT(moved.sheets[end].aspect_ratio, moved.sheets[x_sheets.front()].aspect_ratio);  // rounding decides, raw
  ASSERT_NEAR(moved.sheets[end].aspect_ratio, moved.sheets[x_sheets.front()].aspect_ratio, 1e-14);  // by rounding only
  const AutoResult a = auto_sheets(h, nullptr, AutoOptions{});
  const AutoResult b = auto_sheets(g, nullptr, AutoOptions{});
  ASSERT_EQ(a.operations.size(), b.operations.size());
  EXPECT_EQ(a.operations.front().sheet, x_sheets.front());
  for (std::size_t i = 0; i < a.operations.size(); ++i) {
    EXPECT_EQ(a.operations[i].sheet, b.operations[i].sheet) << i;
    EXPECT_EQ(a.operations[i].parts, b.operations[i].parts) << i;
  }
  // A half rounds up within the tolerance: 1 / AR = 2.5 less a rounding.
  EXPECT_EQ(split_parts(0.4 * (1 + 1e-15), AutoOptions{}), 3);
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
