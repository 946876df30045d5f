// The tet engine's options carried over to the triangle engine's and
// TetGen's (lib/refine/engine_options.cpp).

#include <gtest/gtest.h>

#include <vector>

#include "mesh/generated_meshes_test_support.h"
#include "refine/refine_triangles.h"
#include "refine/tetgen_engine.h"
#include "size/size_field.h"

namespace pam::refine {
namespace {

RefineOptions tet_options() {
  RefineOptions ro;
  ro.radius_edge = 1.3;
  ro.min_dihedral = 11;
  ro.size = 0.25;
  ro.swap = false;
  ro.insert = false;
  ro.max_insertions = 77;
  ro.min_split_fraction = 2e-3;
  ro.seed = 9;
  ro.quality_floor = false;
  ro.threads = 3;
  return ro;
}

TEST(EngineOptions, TheTriangleEngineTakesTheSharedOptionsAndKeepsItsFoldAngle) {
  RefineOptions ro = tet_options();
  ro.size_map.sizes = {0.5, 0.6};
  ro.size_map.source = "s.sol";
  ro.size_map.gradation = 1.4;
  const RefineTriangleOptions to = triangle_refine_options(ro);
  EXPECT_EQ(to.radius_edge, 1.3);
  EXPECT_EQ(to.size, 0.25);
  EXPECT_EQ(to.size_map.sizes, ro.size_map.sizes);
  EXPECT_EQ(to.size_map.source, "s.sol");
  EXPECT_EQ(to.size_map.gradation, 1.4);
  EXPECT_FALSE(to.swap);
  EXPECT_FALSE(to.insert);
  EXPECT_EQ(to.max_insertions, 77);
  EXPECT_EQ(to.min_split_fraction, 2e-3);
  EXPECT_EQ(to.fold_angle, RefineTriangleOptions{}.fold_angle);
  // The defaults carry over to the triangle engine's defaults.
  const RefineTriangleOptions d = triangle_refine_options(RefineOptions{});
  const RefineTriangleOptions e;
  EXPECT_EQ(d.radius_edge, e.radius_edge);
  EXPECT_EQ(d.size, e.size);
  EXPECT_EQ(d.swap, e.swap);
  EXPECT_EQ(d.insert, e.insert);
  EXPECT_EQ(d.max_insertions, e.max_insertions);
  EXPECT_EQ(d.min_split_fraction, e.min_split_fraction);
}

TEST(EngineOptions, TetgenTakesTheBoundsAndOneSizePerNode) {
  const Mesh mesh = test::tet_grid(2, 2, 2);
  const TetgenOptions tg = tetgen_options(tet_options(), mesh);
  EXPECT_EQ(tg.radius_edge, 1.3);
  EXPECT_EQ(tg.min_dihedral, 11);
  EXPECT_EQ(tg.node_size, std::vector<double>(mesh.node_count(), 0.25));
  EXPECT_FALSE(tg.keep_boundary);
  EXPECT_EQ(tg.extra_switches, "");
}

TEST(EngineOptions, TetgenWithoutSliverRemovalHasNoDihedralBound) {
  RefineOptions ro = tet_options();
  ro.sliver = false;
  EXPECT_EQ(tetgen_options(ro, test::tet_grid(1, 1, 1)).min_dihedral, 0);
}

TEST(EngineOptions, TetgenWithoutASizeHasNoPointMetrics) {
  RefineOptions ro = tet_options();
  ro.size = 0;
  EXPECT_TRUE(tetgen_options(ro, test::tet_grid(1, 1, 1)).node_size.empty());
}

TEST(EngineOptions, ASizeMapGoesToTetgenAsTheSizesToMeet) {
  const Mesh mesh = test::tet_grid(2, 2, 2);
  RefineOptions ro = tet_options();
  for (std::size_t n = 0; n < mesh.node_count(); ++n) ro.size_map.sizes.push_back(n % 2 ? 0.1 : 2.0);
  ro.size_map.gradation = 1.2;
  const TetgenOptions tg = tetgen_options(ro, mesh);
  // The map wins over H, graded as the pam engine grades it.
  EXPECT_EQ(tg.node_size, sizing::sizes_to_meet(mesh, ro.size_map));
  EXPECT_NE(tg.node_size, ro.size_map.sizes);
}

}  // namespace
}  // namespace pam::refine
