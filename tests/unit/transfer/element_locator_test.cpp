#include "transfer/element_locator.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "mesh/generated_meshes_test_support.h"
#include "simplex/simplex_test_support.h"

namespace pam::transfer {
namespace {

TEST(ElementLocator, FindsTheTetHoldingAPointAndItsBarycentricCoordinates) {
  const Mesh m = test::displaced_box(4, 0.2, 9);
  const ElementLocator locator(m, ElementType::Tetrahedron);
  ASSERT_TRUE(locator.by_containment());
  const ElementBlock& tets = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < tets.size(); e += 7) {
    const Index* n = tets.element(e);
    double p[3] = {0, 0, 0};
    const double w[4] = {0.1, 0.2, 0.3, 0.4};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) p[d] += w[k] * m.point(n[k])[d];
    const Located l = locator.locate(p);
    EXPECT_TRUE(l.inside);
    EXPECT_EQ(l.element, static_cast<Index>(e));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(l.barycentric[static_cast<std::size_t>(k)], w[k], 1e-12);
  }
  // A node shared by many tets: the first of them.
  const Located at = locator.locate(m.point(tets.element(10)[0]));
  EXPECT_TRUE(at.inside);
  Index first = kNoIndex;
  for (std::size_t e = 0; e < tets.size() && first == kNoIndex; ++e)
    for (int k = 0; k < 4; ++k)
      if (tets.element(e)[k] == tets.element(10)[0]) first = static_cast<Index>(e);
  EXPECT_EQ(at.element, first);
  const double far[3] = {10, 2, 2};
  const Located out = locator.locate(far);
  EXPECT_FALSE(out.inside);
  EXPECT_NE(out.element, kNoIndex);
}

TEST(ElementLocator, TrianglesOfATetMeshByNearestCentroid) {
  const Mesh m = test::tet_grid(2, 2, 2);
  const ElementLocator locator(m, ElementType::Triangle);
  EXPECT_FALSE(locator.by_containment());
  const ElementBlock& tris = m.block(ElementType::Triangle);
  for (std::size_t e = 0; e < tris.size(); ++e) {
    double c[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) c[d] += m.point(tris.element(e)[k])[d] / 3;
    EXPECT_EQ(locator.locate(c).element, static_cast<Index>(e));
  }
  Mesh none = m;
  none.block(ElementType::Hexahedron).clear();
  EXPECT_THROW(ElementLocator(none, ElementType::Hexahedron), Error);
}

TEST(ElementLocator, PlanarTrianglesByContainment) {
  const Mesh m = test::triangle_grid(3, 3);
  const ElementLocator locator(m, ElementType::Triangle);
  ASSERT_TRUE(locator.by_containment());
  const double p[3] = {1.3, 2.6, 0};
  const Located l = locator.locate(p);
  ASSERT_TRUE(l.inside);
  const Index* n = m.block(ElementType::Triangle).element(static_cast<std::size_t>(l.element));
  for (int d = 0; d < 2; ++d) {
    double back = 0;
    for (int k = 0; k < 3; ++k) back += l.barycentric[static_cast<std::size_t>(k)] * m.point(n[k])[d];
    EXPECT_NEAR(back, p[d], 1e-12);
  }
}

}  // namespace
}  // namespace pam::transfer
