#include "simplex/tet_walk.h"

#include <gtest/gtest.h>

#include "simplex/flips.h"
#include "simplex/simplex_test_support.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {
namespace {

// A displaced box after Delaunay flips: many input tets are gone and the
// survivors next to them have new neighbours.
struct Flipped {
  TetComplex input, flipped;
};

Flipped flipped_box() {
  Flipped f;
  f.input = TetComplex::from_mesh(test::displaced_box(4, 0.35, 11));
  f.flipped = f.input;
  f.flipped.remember_input_adjacency();
  FlipContext ctx;
  ctx.rule = FlipRule::Delaunay;
  flip_until_stable(f.flipped, {}, ctx, 100000);
  EXPECT_GT(ctx.counts.total(), 0);
  return f;
}

TEST(TetWalkInput, InputNeighboursSurviveFlips) {
  const Flipped f = flipped_box();
  int changed = 0;
  for (Index t = 0; t < f.input.tet_slots(); ++t)
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(f.flipped.input_neighbor(t, k), f.input.neighbor(t, k)) << t << " " << k;
      if (f.flipped.alive(t) && f.flipped.neighbor(t, k) != f.input.neighbor(t, k)) ++changed;
    }
  EXPECT_GT(changed, 0);
}

TEST(TetWalkInput, WalksTheInputMeshAsACopyOfItWould) {
  const Flipped f = flipped_box();
  for (Index start = 0; start < f.input.tet_slots(); start += 7) {
    const double p[3] = {0.3 + 0.11 * (start % 29), 0.2 + 0.13 * (start % 23), 0.4 + 0.07 * (start % 41)};
    const WalkResult want = walk_to(f.input, start, p);
    const WalkResult got = walk_input(f.flipped, start, p);
    EXPECT_EQ(got.tet, want.tet);
    EXPECT_EQ(got.blocked_tet, want.blocked_tet);
    EXPECT_EQ(got.path, want.path);
  }
}

}  // namespace
}  // namespace pam::simplex
