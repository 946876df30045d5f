#include "smooth/smooth_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "io/mesh_io.h"
#include "model/design_model.h"
#include "vt/mesh_model.h"

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::grid_node;
using testing::unit_square_model;

constexpr int kN = 4;

// A kN x kN quad grid of the unit square, classified by its file: corners
// 1..4 and edge elements along every side (`sides` of them, in the order of
// the model's edges), with one inner node pulled toward a corner by `pull`
// in x and y: the default folds its quad (a corner past the diagonal), 0.05
// leaves every quad valid.
Mesh classified_square(int sides = 4, Ref first_edge_ref = 1, double pull = 0.15) {
  Mesh m = testing::square_grid(kN, ElementType::Quadrilateral);
  const Index corner[4] = {grid_node(kN, 0, 0), grid_node(kN, kN, 0), grid_node(kN, kN, kN), grid_node(kN, 0, kN)};
  m.corners.assign(corner, corner + 4);
  for (int c = 0; c < 4; ++c) m.node_refs[corner[c]] = c + 1;
  const auto side_node = [](int side, int k) {
    switch (side) {
      case 0: return grid_node(kN, k, 0);
      case 1: return grid_node(kN, kN, k);
      case 2: return grid_node(kN, kN - k, kN);
      default: return grid_node(kN, 0, kN - k);
    }
  };
  for (int side = 0; side < sides; ++side)
    for (int k = 0; k < kN; ++k) {
      const Index e[2] = {side_node(side, k), side_node(side, k + 1)};
      m.block(ElementType::Edge).add(e, first_edge_ref + side);
    }
  double* p = m.point(grid_node(kN, 1, 1));
  p[0] -= pull;
  p[1] -= pull;
  return m;
}

SmoothRunOptions laplace_options() {
  SmoothRunOptions o;
  o.smoothing.method = SmoothMethod::Laplace;
  o.smoothing.iterations = 5;
  return o;
}

struct SquareModel {
  DesignModel design = unit_square_model();
  MeshModel model{design};
  int asked = 0;
  std::function<const MeshModel&()> when_needed() {
    return [this]() -> const MeshModel& {
      ++asked;
      return model;
    };
  }
};

TEST(SmoothRun, SmoothsInTheInputsNumberingAndKeepsTheBoundaryOnItsEntities) {
  SquareModel square;
  const Mesh before = classified_square();
  Mesh mesh = before;
  SmoothRun run(mesh, square.when_needed(), laplace_options());
  EXPECT_EQ(square.asked, 1);
  EXPECT_EQ(run.entities().pinned_boundary, 0u);
  const SmoothReport r = run.smooth(mesh);
  EXPECT_EQ(square.asked, 1);
  EXPECT_GT(r.nodes_moved, 0u);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_GT(r.after.worst_mean_ratio, r.before.worst_mean_ratio);
  ASSERT_EQ(mesh.node_count(), before.node_count());
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) {
      const Index n = grid_node(kN, i, j);
      const double *p = mesh.point(n), *q = before.point(n);
      const bool corner = (i == 0 || i == kN) && (j == 0 || j == kN);
      if (corner) {
        EXPECT_EQ(p[0], q[0]);
        EXPECT_EQ(p[1], q[1]);
      }
      // Side nodes slide along their side only.
      if (i == 0 || i == kN) {
        EXPECT_NEAR(p[0], q[0], 1e-12) << "node " << n;
      }
      if (j == 0 || j == kN) {
        EXPECT_NEAR(p[1], q[1], 1e-12) << "node " << n;
      }
    }
  // The pulled node moved back toward its grid position.
  const double* pulled = mesh.point(grid_node(kN, 1, 1));
  EXPECT_LT(std::hypot(pulled[0] - 0.25, pulled[1] - 0.25), std::hypot(0.15, 0.15));
}

TEST(SmoothRun, OnlyBelowARequirementNoElementMeetsMovesNothing) {
  SquareModel square;
  const Mesh before = classified_square(4, 1, 0.05);
  Mesh mesh = before;
  SmoothRunOptions options = laplace_options();
  options.only_below = {parse_requirement("shape<0")};
  SmoothRun run(mesh, square.when_needed(), options);
  const SmoothReport r = run.smooth(mesh);
  EXPECT_EQ(r.elements_selected, 0u);
  EXPECT_EQ(r.nodes_moved, 0u);
  EXPECT_EQ(mesh.coords, before.coords);
}

TEST(SmoothRun, ARegionAlwaysTakesInTheInvertedElements) {
  SquareModel square;
  const Mesh before = classified_square();  // the pulled node's quad folds
  Mesh mesh = before;
  SmoothRunOptions options = laplace_options();
  options.only_below = {parse_requirement("shape<0")};
  SmoothRun run(mesh, square.when_needed(), options);
  const SmoothReport r = run.smooth(mesh);
  EXPECT_EQ(r.before.inverted, 1u);
  EXPECT_EQ(r.elements_selected, 1u);
  EXPECT_EQ(r.after.inverted, 0u);
  // Only the folded quad's inner node is free to move; a node two rings
  // away stays where it was, bit for bit.
  EXPECT_EQ(r.nodes_moved, 1u);
  EXPECT_NE(mesh.point(grid_node(kN, 1, 1))[0], before.point(grid_node(kN, 1, 1))[0]);
  const Index far = grid_node(kN, 3, 3);
  EXPECT_EQ(mesh.point(far)[0], before.point(far)[0]);
  EXPECT_EQ(mesh.point(far)[1], before.point(far)[1]);
}

TEST(SmoothRun, SeveralOnlyBelowRequirementsSelectWhereAnyHolds) {
  SquareModel square;
  const Mesh before = classified_square();
  const auto selected = [&](std::vector<Requirement> region) {
    Mesh mesh = before;
    SmoothRunOptions options = laplace_options();
    options.only_below = std::move(region);
    SmoothRun run(mesh, square.when_needed(), options);
    return run.smooth(mesh).elements_selected;
  };
  const std::size_t poor = selected({parse_requirement("shape<0.9")});
  ASSERT_GT(poor, 0u);
  EXPECT_EQ(selected({parse_requirement("shape<0"), parse_requirement("shape<0.9")}), poor);
  EXPECT_EQ(selected({parse_requirement("shape<0.9"), parse_requirement("shape>=0.9")}),
            before.block(ElementType::Quadrilateral).size());
}

TEST(SmoothRun, ChangedFromSelectsTheElementsThatDifferFromTheReference) {
  SquareModel square;
  const Mesh before = classified_square(4, 1, 0.05);
  const std::string same = ::testing::TempDir() + "/smooth_run_test_same.mesh";
  write_mesh(before, same, WriteOptions{});
  Mesh mesh = before;
  SmoothRunOptions options = laplace_options();
  options.changed_from = same;
  SmoothRun unchanged(mesh, square.when_needed(), options);
  const SmoothReport r = unchanged.smooth(mesh);
  EXPECT_EQ(r.changed_elements, 0u);
  EXPECT_EQ(r.nodes_moved, 0u);
  EXPECT_EQ(mesh.coords, before.coords);

  // In the reference the pulled node stood elsewhere: its four quads changed.
  Mesh reference = before;
  reference.point(grid_node(kN, 1, 1))[0] = 0.25;
  const std::string moved = ::testing::TempDir() + "/smooth_run_test_moved.mesh";
  write_mesh(reference, moved, WriteOptions{});
  options.changed_from = moved;
  SmoothRun changed(mesh, square.when_needed(), options);
  const SmoothReport c = changed.smooth(mesh);
  EXPECT_EQ(c.changed_elements, 4u);
  EXPECT_GT(c.nodes_moved, 0u);
}

TEST(SmoothRun, ChangedCellsGivenDirectlySelectThoseElements) {
  // The cells an editing stage flags (hexsheet's sheet operations), in the
  // input's cell order: the edges first, then the quads.
  SquareModel square;
  const Mesh before = classified_square(4, 1, 0.05);
  const std::size_t quad_offset = before.cell_offset(ElementType::Quadrilateral);
  Mesh mesh = before;
  SmoothRunOptions options = laplace_options();
  options.changed_cells.assign(before.element_count(), 0);
  options.changed_cells[quad_offset + 5] = 1;  // the quad of the pulled node (1, 1)
  options.changed_cells[quad_offset + 15] = 1; // the far corner's quad
  SmoothRun run(mesh, square.when_needed(), options);
  const SmoothReport r = run.smooth(mesh);
  EXPECT_EQ(r.changed_elements, 2u);
  EXPECT_EQ(r.elements_selected, 2u);
  // A node of neither quad keeps its position bit for bit.
  const Index off = grid_node(kN, 3, 1);
  EXPECT_EQ(mesh.point(off)[0], before.point(off)[0]);
  EXPECT_EQ(mesh.point(off)[1], before.point(off)[1]);
}

TEST(SmoothRun, AReferenceErrorComesAfterTheModels) {
  const Mesh mesh = classified_square();
  SmoothRunOptions options = laplace_options();
  options.changed_from = ::testing::TempDir() + "/smooth_run_test_no_such_file.mesh";
  const auto bad_model = []() -> const MeshModel& { throw_bad_input("bad model", "model.msh", 0, "broken"); };
  try {
    SmoothRun run(mesh, bad_model, options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), "model.msh");
  }
  SquareModel square;
  try {
    SmoothRun run(mesh, square.when_needed(), options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), options.changed_from);
  }
}

TEST(SmoothRun, PinnedNodesAreKnownBeforeTheConstraints) {
  // Edge elements on the bottom side only: the inner nodes of the three
  // other sides have nothing to classify them on their side.
  SquareModel square;
  Mesh mesh = classified_square(1);
  SmoothRun run(mesh, square.when_needed(), laplace_options());
  EXPECT_EQ(run.entities().pinned_boundary, 3u * (kN - 1));
  const SmoothReport r = run.smooth(mesh);
  EXPECT_EQ(r.after.inverted, 0u);
}

// A quad turned inside out, left so (no untangling sweeps): the report
// names it, and every element it lists, in the input's numbering (the run
// works in its own).
TEST(SmoothRun, ReportsTheInvertedElementsInTheInputsNumbering) {
  SquareModel square;
  Mesh mesh = classified_square();
  Index* q = mesh.block(ElementType::Quadrilateral).element(9);
  std::swap(q[1], q[3]);
  SmoothRunOptions o = laplace_options();
  o.smoothing.untangling_iterations = 0;
  SmoothRun run(mesh, square.when_needed(), o);
  const SmoothReport r = run.smooth(mesh);
  ASSERT_GT(r.after.inverted, 0u);
  ASSERT_EQ(r.inverted.size(), r.after.inverted);
  const FreeExceptListed free({});
  const SmoothingDomain d(mesh, free);
  bool names_the_flipped_one = false;
  for (const InvertedElement& e : r.inverted) {
    ASSERT_EQ(e.type, ElementType::Quadrilateral);
    ElementView v;
    v.type = e.type;
    v.nodes = mesh.block(e.type).element(e.index);
    EXPECT_FALSE(is_valid(mesh, OrientationFrame::Plane, v)) << e.index;
    names_the_flipped_one |= e.index == 9;
  }
  EXPECT_TRUE(names_the_flipped_one);
  EXPECT_EQ(testing::inverted_count(mesh, d), r.after.inverted);
}

TEST(SmoothRun, ConstrainRejectsAnEntityTheModelLacks) {
  // The sides' edge elements name edges 5..8; the model has 1..4.
  SquareModel square;
  Mesh mesh = classified_square(4, 5);
  SmoothRun run(mesh, square.when_needed(), laplace_options());
  EXPECT_THROW(run.constrain(), Error);
}

}  // namespace
}  // namespace pam::smooth
