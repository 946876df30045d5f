#include "smooth/smoothing_domain.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "mesh/topology.h"
#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::cube_grid;
using testing::grid_node;
using testing::sphere_mesh;
using testing::square_grid;

TEST(SmoothSmoothingDomain, HexGridAdjacency) {
  const Mesh m = cube_grid(2, ElementType::Hexahedron);
  const FreeExceptListed all_free({});
  const SmoothingDomain d(m, all_free);
  EXPECT_EQ(d.frame(), OrientationFrame::Volume);
  EXPECT_EQ(d.element_count(), 8u);
  std::size_t count = 0;
  const Index centre = grid_node(2, 1, 1, 1);
  d.elements_of(centre, &count);
  EXPECT_EQ(count, 8u);
  const Index* nbrs = d.neighbours_of(centre, &count);
  ASSERT_EQ(count, 6u);
  for (std::size_t i = 1; i < count; ++i) EXPECT_LT(nbrs[i - 1], nbrs[i]);
  d.elements_of(grid_node(2, 0, 0, 0), &count);
  EXPECT_EQ(count, 1u);
}

TEST(SmoothSmoothingDomain, NeighboursAreTheEdgeNeighboursOfTheTopology) {
  // Every node of a mixed-valence tet grid against lib/mesh's independent
  // count of unique edges, also where the boundary cuts the rings short.
  const Mesh m = cube_grid(3, ElementType::Tetrahedron);
  const FreeExceptListed all_free({});
  const SmoothingDomain d(m, all_free);
  const ElementSet tets = volume_elements(m);
  const Csr expected = nodes2nodes(unique_edges(tets, static_cast<Index>(m.node_count())), static_cast<Index>(m.node_count()));
  const Csr elements = nodes2elements(tets, static_cast<Index>(m.node_count()));
  for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
    std::size_t count = 0;
    const Index* nbrs = d.neighbours_of(n, &count);
    EXPECT_EQ(std::vector<Index>(nbrs, nbrs + count),
              std::vector<Index>(expected.row(n).begin(), expected.row(n).end())) << "node " << n;
    const Index* around = d.elements_of(n, &count);
    EXPECT_EQ(std::vector<Index>(around, around + count),
              std::vector<Index>(elements.row(n).begin(), elements.row(n).end())) << "node " << n;
  }
}

TEST(SmoothSmoothingDomain, RestrictedAdjacencyIsTheWholeOnesForTheFlaggedNodes) {
  // The flagged nodes get the very lists the whole-mesh domain gives them
  // (element order, ascending neighbours); the others none; the element
  // list is the whole mesh's either way.
  const Mesh m = cube_grid(3, ElementType::Tetrahedron);
  const FreeExceptListed all_free({});
  const SmoothingDomain whole(m, all_free);
  std::vector<std::uint8_t> flagged(m.node_count(), 0);
  for (Index n : {grid_node(3, 1, 1, 1), grid_node(3, 2, 1, 1), grid_node(3, 0, 0, 0), grid_node(3, 3, 3, 2)})
    flagged[static_cast<std::size_t>(n)] = 1;
  SmoothingDomain part(m, all_free, flagged);
  auto lists_match = [&](const SmoothingDomain& d, const std::vector<std::uint8_t>& on) {
    EXPECT_EQ(d.element_count(), whole.element_count());
    for (Index n = 0; n < static_cast<Index>(m.node_count()); ++n) {
      std::size_t count = 0, whole_count = 0;
      const Index* around = d.elements_of(n, &count);
      const Index* whole_around = whole.elements_of(n, &whole_count);
      const Index* nbrs = nullptr;
      std::size_t nbr_count = 0, whole_nbr_count = 0;
      nbrs = d.neighbours_of(n, &nbr_count);
      const Index* whole_nbrs = whole.neighbours_of(n, &whole_nbr_count);
      if (on[static_cast<std::size_t>(n)]) {
        EXPECT_EQ(std::vector<Index>(around, around + count),
                  std::vector<Index>(whole_around, whole_around + whole_count)) << "node " << n;
        EXPECT_EQ(std::vector<Index>(nbrs, nbrs + nbr_count),
                  std::vector<Index>(whole_nbrs, whole_nbrs + whole_nbr_count)) << "node " << n;
      } else {
        EXPECT_EQ(count, 0u) << "node " << n;
        EXPECT_EQ(nbr_count, 0u) << "node " << n;
      }
    }
  };
  lists_match(part, flagged);
  // Restricted again to other nodes: the earlier lists are gone.
  std::vector<std::uint8_t> others(m.node_count(), 0);
  others[static_cast<std::size_t>(grid_node(3, 2, 2, 2))] = 1;
  part.restrict_adjacency(m, others);
  lists_match(part, others);
  // Every node flagged: the whole-mesh adjacency.
  part.restrict_adjacency(m, std::vector<std::uint8_t>(m.node_count(), 1));
  lists_match(part, std::vector<std::uint8_t>(m.node_count(), 1));
  EXPECT_THROW(part.restrict_adjacency(m, std::vector<std::uint8_t>(3, 1)), pam::Error);
}

TEST(SmoothSmoothingDomain, FramesFollowTheMesh) {
  const FreeExceptListed all_free({});
  EXPECT_EQ(SmoothingDomain(square_grid(2, ElementType::Triangle), all_free).frame(), OrientationFrame::Plane);
  EXPECT_EQ(SmoothingDomain(cube_grid(1, ElementType::Tetrahedron), all_free).frame(), OrientationFrame::Volume);
  EXPECT_EQ(SmoothingDomain(sphere_mesh(2), testing::SphereConstraints()).frame(), OrientationFrame::Surface);
}

TEST(SmoothSmoothingDomain, TetsAreMeasuredNotTheirBoundaryTriangles) {
  Mesh m = cube_grid(1, ElementType::Tetrahedron);
  const Index face[3] = {0, 1, 2};
  m.block(ElementType::Triangle).add(face, 5);
  const SmoothingDomain d(m, FreeExceptListed({}));
  EXPECT_EQ(d.element_count(), 6u);
  for (std::size_t e = 0; e < d.element_count(); ++e) EXPECT_EQ(d.element(e).type, ElementType::Tetrahedron);
}

struct InwardSphere : testing::SphereConstraints {
  Vec3 direction(Index, const Vec3& p) const override { return -1.0 * normalized(p); }
};

TEST(SmoothSmoothingDomain, SurfaceNormalsAgreeWithMostElements) {
  Mesh m = sphere_mesh(3);
  // Flip one triangle: with an outward sphere normal field it must be the
  // only one found inverted, whichever sign the normal field has.
  Index* t = m.block(ElementType::Triangle).element(4);
  std::swap(t[1], t[2]);
  const SmoothingDomain d(m, testing::SphereConstraints());
  EXPECT_EQ(testing::inverted_count(m, d), 1u);
  EXPECT_FALSE(is_valid(m, d.frame(), d.view(m, 4)));
  const SmoothingDomain inward(m, InwardSphere());
  EXPECT_EQ(testing::inverted_count(m, inward), 1u);
  EXPECT_FALSE(is_valid(m, inward.frame(), inward.view(m, 4)));
}

TEST(SmoothSmoothingDomain, MeshWithoutCellsIsBadInput) {
  Mesh m;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  const Index e[2] = {0, 1};
  m.block(ElementType::Edge).add(e, 1);
  EXPECT_THROW(SmoothingDomain(m, FreeExceptListed({})), pam::Error);
}

}  // namespace
}  // namespace pam::smooth
