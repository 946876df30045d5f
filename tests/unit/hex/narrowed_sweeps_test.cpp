#include "hex/narrowed_sweeps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "hex/hex_validity.h"
#include "hex/sweep_detection.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

// A block of 6 x 3 x 4 hexes, `width` x 1.5 x 3 (hexes width/6 x 0.5 x
// 0.75), whose profile has the quad of column (4, 1) collapsed: its hexes
// go and its corners (4, 1) and (5, 2) become one node at its centre, on
// every level. Its layers across z then turn there, so it is a sweep along
// z only (as the crank's board; tests/e2e/hexsheet_collapsed_profile.py
// makes the same block for hexsheet.bats). The nodes and hexes do not
// depend on `width`: a narrower one is a copy of a wider one.
Mesh collapsed_block(double width) {
  const int nx = 6, ny = 3, nz = 4, ci = 4, cj = 1;
  Mesh grid = test::hex_grid(nx, ny, nz);
  const auto node = [&](int i, int j, int k) { return static_cast<Index>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (std::size_t n = 0; n < grid.node_count(); ++n) {
    grid.coords[3 * n] *= width / nx;
    grid.coords[3 * n + 1] *= 0.5;
    grid.coords[3 * n + 2] *= 0.75;
  }
  std::vector<Index> merged(grid.node_count());
  for (std::size_t n = 0; n < merged.size(); ++n) merged[n] = static_cast<Index>(n);
  std::set<std::set<Index>> collapsed_quads;
  for (int k = 0; k <= nz; ++k) {
    const Index a = node(ci, cj, k), c = node(ci + 1, cj + 1, k);
    for (int t = 0; t < 3; ++t) grid.point(a)[t] = (grid.point(a)[t] + grid.point(c)[t]) / 2;
    merged[c] = a;
    collapsed_quads.insert({a, node(ci + 1, cj, k), c, node(ci, cj + 1, k)});
  }
  // The nodes renumbered densely without the merged ones.
  Mesh m;
  std::vector<Index> to_new(grid.node_count(), kNoIndex);
  for (std::size_t n = 0; n < grid.node_count(); ++n)
    if (merged[n] == static_cast<Index>(n))
      to_new[n] = m.add_node(grid.point(n)[0], grid.point(n)[1], grid.point(n)[2], grid.node_refs[n]);
  for (const ElementBlock& b : grid.blocks)
    for (std::size_t e = 0; e < b.size(); ++e) {
      const Index* nodes = b.element(e);
      const int first = b.type == ElementType::Hexahedron ? 4 : b.stride();
      if (b.type == ElementType::Hexahedron || b.type == ElementType::Quadrilateral)
        if (collapsed_quads.count(std::set<Index>(nodes, nodes + std::min(first, 4)))) continue;
      std::vector<Index> renumbered;
      for (int c = 0; c < b.stride(); ++c) renumbered.push_back(to_new[merged[nodes[c]]]);
      m.block(b.type).add(renumbered.data(), b.refs[e]);
    }
  for (Index c : grid.corners) m.corners.push_back(to_new[c]);
  return m;
}

struct AutoRun {
  HexMesh h;
  ResweepsAndRounds result;
  int second_starts = 0;
  std::vector<std::string> events;  // "smoothing" and "second start", in order
};

// --auto on the block `width` wide, copied from the one `old_width` wide
// (with a smoothing that leaves the nodes where they are).
AutoRun run_on(double width, int removal_trials, bool tell_narrowed, double old_width = 3) {
  const Mesh old = collapsed_block(old_width);
  AutoRun run{hex_mesh_from(collapsed_block(width), "block"), {}, 0, {}};
  AutoOptions o;
  o.max_removal_trials = removal_trials;
  o.size_ratio_meshes = {&old.coords, nullptr};
  ResweepsAndRoundsOptions sweeps;
  sweeps.thickness = [&](const SweepPart& p) {
    const double old_edge = source_edge_length(p, old.coords);
    return columns_length(p, old.coords) / p.layers * p.source_edge_length / old_edge;
  };
  if (tell_narrowed) sweeps.old_length = [&](const SweepPart& p) { return columns_length(p, old.coords); };
  ResweepsAndRoundsCallbacks callbacks;
  callbacks.smooth_changed = [&]() { run.events.push_back("smoothing"); };
  callbacks.second_start = [&]() {
    ++run.second_starts;
    run.events.push_back("second start");
  };
  run.result = auto_resweeps_and_rounds(run.h, nullptr, o, sweeps, callbacks);
  return run;
}

TEST(NarrowedSweeps, TheBlockIsASweepAlongZOnlyWithTheSameNodesWhateverItsWidth) {
  const HexMesh h = hex_mesh_from(collapsed_block(2), "block");
  EXPECT_EQ(h.hexes.size(), 68u);
  EXPECT_EQ(hex_mesh_problem(h, std::vector<std::uint8_t>(h.hexes.size(), 1), true), "");
  const SweepPart p = find_sweep(h, 1);
  ASSERT_TRUE(p.sweep) << p.reason;
  EXPECT_EQ(p.layers, 4);
  EXPECT_NEAR(p.length, 3.0, 1e-12);
  EXPECT_EQ(collapsed_block(3).block(ElementType::Hexahedron).nodes,
            collapsed_block(2).block(ElementType::Hexahedron).nodes);
}

TEST(NarrowedSweeps, ANarrowedSweepMendedByARemovalAcrossItIsNotReswept) {
  const AutoRun r = run_on(2, 24, true);
  EXPECT_EQ(r.second_starts, 0);
  EXPECT_FALSE(r.result.second_start);
  EXPECT_TRUE(r.result.unmended.empty());
  ASSERT_EQ(r.result.resweeps.size(), 1u);
  const PartResweep& p = r.result.resweeps[0];
  EXPECT_TRUE(p.narrowed);
  EXPECT_FALSE(p.result.applied);
  EXPECT_TRUE(p.sheet_edits_first.empty());
  ASSERT_FALSE(r.result.rounds.operations.empty());
  const SheetOperation& first = r.result.rounds.operations.front();
  EXPECT_EQ(first.narrowed_part, 1);
  EXPECT_EQ(first.refusal, Refusal::None) << first.reason;
  EXPECT_NEAR(first.size_ratio, 2.0 / 3.0, 1e-9);  // 3 -> 2 wide
  EXPECT_TRUE(r.result.rounds.left.empty());
  EXPECT_EQ(r.h.hexes.size(), 56u);  // one straight layer across x gone: 3 columns of 4 hexes
  EXPECT_EQ(hex_mesh_problem(r.h, std::vector<std::uint8_t>(r.h.hexes.size(), 1), true), "");
}

TEST(NarrowedSweeps, ANarrowedSweepTheSheetEditsCannotMendIsResweptAfterAllFromTheMeshBefore) {
  // No trials: no removal across the sweep is tried, so the second start
  // re-sweeps the part, 4 -> 5 layers (its hexes cubes of the old
  // thickness, 0.75 x 3 / 2: 0.5 deep).
  const AutoRun r = run_on(2, 0, true);
  EXPECT_EQ(r.second_starts, 1);
  EXPECT_TRUE(r.result.second_start);
  EXPECT_EQ(r.result.unmended, (std::vector<Ref>{1}));
  ASSERT_EQ(r.result.resweeps.size(), 1u);
  const PartResweep& p = r.result.resweeps[0];
  EXPECT_FALSE(p.narrowed);
  ASSERT_TRUE(p.result.applied) << p.result.reason;
  EXPECT_EQ(p.result.layers_before, 4);
  EXPECT_EQ(p.result.layers_after, 5);
  EXPECT_EQ(p.sheet_edits_first,
            "left to the sheet edits first (its length per layer did not change): no removal across its sweep tried; "
            "re-swept after all");
  for (const SheetOperation& x : r.result.rounds.operations) EXPECT_EQ(x.narrowed_part, 0);
  EXPECT_EQ(r.h.hexes.size(), 85u);  // 17 columns, 5 layers
  EXPECT_EQ(hex_mesh_problem(r.h, std::vector<std::uint8_t>(r.h.hexes.size(), 1), true), "");
}

TEST(NarrowedSweeps, AFirstStartWithNoRemovalLeftStopsThereAndTheSecondRunsItsRoundsThrough) {
  // Copied from a block as narrow: out of bounds (mean AR along the sweep
  // 0.585) with its length per layer as it was, so narrowed, but no sheet
  // across it contracted. The first start makes no edit (no smoothing
  // before the second start); the second finds the layer count it has (4),
  // so no re-sweep, and the rounds split the stretched layers.
  const AutoRun r = run_on(2, 24, true, 2);
  EXPECT_EQ(r.second_starts, 1);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.front(), "second start");
  EXPECT_EQ(r.result.unmended, (std::vector<Ref>{1}));
  ASSERT_EQ(r.result.resweeps.size(), 1u);
  const PartResweep& p = r.result.resweeps[0];
  EXPECT_FALSE(p.result.applied);
  const std::string head = "left to the sheet edits first (its length per layer did not change): "
                           "no removal across its sweep tried; no sheet across the sweep of volume 1 left to remove";
  EXPECT_EQ(p.sheet_edits_first.substr(0, head.size()), head) << p.sheet_edits_first;
  const std::string tail = "; then not re-swept either (see reason)";
  ASSERT_GT(p.sheet_edits_first.size(), tail.size());
  EXPECT_EQ(p.sheet_edits_first.substr(p.sheet_edits_first.size() - tail.size()), tail);
  EXPECT_TRUE(std::any_of(r.result.rounds.operations.begin(), r.result.rounds.operations.end(),
                          [](const SheetOperation& x) { return x.kind == "split" && x.refusal == Refusal::None; }));
  EXPECT_GT(r.h.hexes.size(), 68u);
}

TEST(NarrowedSweeps, WithoutTheOldLengthsTheNarrowedSweepIsResweptAtOnce) {
  const AutoRun r = run_on(2, 24, false);
  EXPECT_EQ(r.second_starts, 0);
  EXPECT_FALSE(r.result.second_start);
  ASSERT_EQ(r.result.resweeps.size(), 1u);
  EXPECT_FALSE(r.result.resweeps[0].narrowed);
  EXPECT_TRUE(r.result.resweeps[0].result.applied);
  EXPECT_TRUE(r.result.resweeps[0].sheet_edits_first.empty());
  EXPECT_EQ(r.h.hexes.size(), 85u);
}

SheetOperation removal_across(Ref part, Refusal refusal, const std::string& reason) {
  SheetOperation x;
  x.kind = "remove";
  x.narrowed_part = part;
  x.refusal = refusal;
  x.reason = reason;
  return x;
}

TEST(NarrowedSweeps, UnmendedPartsSayWhatTheSheetEditsDidOnThem) {
  RoundsResult rounds;
  rounds.operations.push_back(removal_across(2, Refusal::NoGain, "not better"));
  rounds.operations.push_back(removal_across(2, Refusal::NoGain, "not better either"));
  rounds.operations.push_back(removal_across(3, Refusal::None, ""));
  rounds.operations.push_back(removal_across(0, Refusal::NoGain, "a pressed-hexes trial"));
  rounds.narrowed_unmended = {{1, "no sheet across it left to remove"}, {1, "said twice"}};
  // Every sheet within bounds: part 3, with a removal applied, is mended.
  std::vector<NarrowedUnmended> u = unmended_narrowed_parts({1, 2, 3, 4}, rounds);
  ASSERT_EQ(u.size(), 3u);
  EXPECT_EQ(u[0].volume, 1);
  EXPECT_EQ(u[0].why, "no removal across its sweep tried; no sheet across it left to remove");
  EXPECT_EQ(u[1].volume, 2);
  EXPECT_EQ(u[1].why, "2 removals across its sweep tried, none applied (the first: not better)");
  EXPECT_EQ(u[2].volume, 4);
  EXPECT_EQ(u[2].why, "no removal across its sweep tried");
  // A sheet left out of bounds: part 3 is not mended either.
  rounds.left.push_back(SheetLeft{7, 2.5, 12, "refused"});
  u = unmended_narrowed_parts({3}, rounds);
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].why, "1 removals across its sweep applied, but 1 sheets left out of bounds");
  EXPECT_TRUE(unmended_narrowed_parts({}, rounds).empty());
}

}  // namespace
}  // namespace pam::hex
