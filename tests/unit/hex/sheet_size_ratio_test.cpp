#include "hex/sheet_size_ratio.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/generated_meshes_test_support.h"

namespace pam::hex {
namespace {

std::vector<double> coords_scaled(const Mesh& m, double sx) {
  std::vector<double> c = m.coords;
  for (std::size_t n = 0; n < m.node_count(); ++n) c[3 * n] *= sx;
  return c;
}

TEST(SheetSizeRatio, LayerCountsAreTheNearestIntegerInLog) {
  EXPECT_EQ(layers_for_size_ratio(1.0), 1);
  EXPECT_EQ(layers_for_size_ratio(1.41), 1);   // below sqrt 2
  EXPECT_EQ(layers_for_size_ratio(1.415), 2);
  EXPECT_EQ(layers_for_size_ratio(2.44), 2);   // below sqrt 6
  EXPECT_EQ(layers_for_size_ratio(2.45), 3);
  EXPECT_EQ(layers_for_size_ratio(3.0), 3);
  EXPECT_EQ(layers_for_size_ratio(3.47), 4);   // past sqrt 12
  EXPECT_EQ(layers_for_size_ratio(1e6), 64);
  EXPECT_EQ(layers_for_size_ratio(std::nan("")), 1);
  EXPECT_TRUE(contracted(0.5));
  EXPECT_TRUE(contracted(0.707));
  EXPECT_FALSE(contracted(0.708));
  EXPECT_FALSE(contracted(1.0));
  EXPECT_FALSE(contracted(std::nan("")));
}

TEST(SheetSizeRatio, AHexStretchedInXGrewThreeTimesAlongXAndNotAcross) {
  const Mesh old = test::hex_grid(3, 3, 3);
  Mesh now = old;
  now.coords = coords_scaled(old, 3);
  const HexMesh h = hex_mesh_from(now, "block");
  const SizeRatioMeshes m{&old.coords, nullptr};
  for (Index e = 0; e < 27; ++e) {
    EXPECT_NEAR(hex_size_ratio(h, e, 0, m), 3.0, 1e-12);  // direction 0: along 0-1, x
    EXPECT_NEAR(hex_size_ratio(h, e, 1, m), 1.0, 1e-12);
    EXPECT_NEAR(hex_size_ratio(h, e, 2, m), 1.0, 1e-12);
  }
  // The copy before smoothing, when given, is what is measured, not the mesh now.
  const std::vector<double> copy = coords_scaled(old, 2);
  EXPECT_NEAR(hex_size_ratio(h, 0, 0, SizeRatioMeshes{&old.coords, &copy}), 2.0, 1e-12);
  // No old mesh: unknown.
  EXPECT_TRUE(std::isnan(hex_size_ratio(h, 0, 0, SizeRatioMeshes{})));
  const SheetSet sheets = whisker_sheets(h);
  for (const Sheet& s : sheets.sheets) {
    const double r = sheet_size_ratio(h, s, m);
    EXPECT_TRUE(std::fabs(r - 3.0) < 1e-12 || std::fabs(r - 1.0) < 1e-12) << r;
  }
}

TEST(SheetSizeRatio, AHexWithANodeMadeByASplitHasNoRatio) {
  const Mesh old = test::hex_grid(1, 1, 1);
  HexMesh h = hex_mesh_from(old, "cube");
  const Index n = h.add_node({0.5, 0, 0}, NodeEntity{}, NodeOrigin{});
  h.hexes[0][1] = n;
  EXPECT_TRUE(std::isnan(hex_size_ratio(h, 0, 0, SizeRatioMeshes{&old.coords, nullptr})));
  EXPECT_TRUE(std::isnan(sheet_size_ratio(h, whisker_sheets(h).sheets[0], SizeRatioMeshes{&old.coords, nullptr})));
}

}  // namespace
}  // namespace pam::hex
