#include "transfer/region_integrals.h"

#include <gtest/gtest.h>

#include "mesh/generated_meshes_test_support.h"
#include "transfer/node_mixes.h"

namespace pam::transfer {
namespace {

TEST(RegionIntegrals, AConstantIntegratesToEachRegionsVolume) {
  Mesh m = test::tet_grid(2, 2, 2);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tets.size(); ++e) tets.refs[e] = e < tets.size() / 2 ? 1 : 2;
  DataArray one;
  one.values.assign(m.node_count(), 1.0);
  const RegionIntegrals p = point_field_integrals(m, one);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p.at(1)[0] + p.at(2)[0], 8.0, 1e-12);
  DataArray cells;
  cells.values.assign(m.element_count(), 2.0);
  const RegionIntegrals c = cell_field_integrals(m, cells);
  EXPECT_NEAR(c.at(1)[0], 8.0, 1e-12);
  EXPECT_NEAR(c.at(2)[0], 8.0, 1e-12);
}

}  // namespace
}  // namespace pam::transfer
