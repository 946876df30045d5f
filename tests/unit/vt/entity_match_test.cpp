#include "vt/entity_match.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "model/box_geometry.h"

namespace pam {
namespace {

// A box geometry mesh whose refs are permuted in every dimension (faces,
// edges and corner ids reversed), as gmsh renumbers after booleans.
Mesh renumbered_box(std::array<double, 3> size) {
  Mesh g = test::box_geometry(size, 4);
  auto reverse = [](std::vector<Ref>& refs, Ref lo, Ref hi) {
    for (Ref& r : refs)
      if (r >= lo && r <= hi) r = lo + hi - r;
  };
  reverse(g.block(ElementType::Triangle).refs, 1, 6);
  reverse(g.block(ElementType::Edge).refs, 1, 12);
  std::vector<Ref> corner_refs;
  for (Index c : g.corners) corner_refs.push_back(g.node_refs[c]);
  reverse(corner_refs, 1, 8);
  for (std::size_t i = 0; i < g.corners.size(); ++i) g.node_refs[g.corners[i]] = corner_refs[i];
  return g;
}

TEST(EntityMatch, SameIdsAreVerifiedAndKept) {
  DesignModel a = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "a");
  DesignModel b = DesignModel::from_mesh(test::box_geometry({6, 2, 1.5}, 4), "b");
  EntityCorrespondence c = match_entities(a, b);
  EXPECT_TRUE(c.complete);
  EXPECT_TRUE(c.by_ids);
  for (const auto& m : c.matches) {
    EXPECT_EQ(m.new_id, m.old_entity.id);
    EXPECT_EQ(m.how, MatchHow::Id);
  }
  EXPECT_EQ(c.matches.size(), 8u + 12u + 6u + 1u);
}

TEST(EntityMatch, RenumberedTagsAreRecoveredByGraphAndGeometry) {
  // A stretched box (no two faces alike in size) with every tag reversed.
  DesignModel a = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "a");
  DesignModel b = DesignModel::from_mesh(renumbered_box({6, 2.5, 1.2}), "b");
  EntityCorrespondence c = match_entities(a, b);
  ASSERT_TRUE(c.complete);
  EXPECT_FALSE(c.by_ids);
  for (int f = 1; f <= 6; ++f) EXPECT_EQ(c.old_to_new[2].at(f), 7 - f) << "face " << f;
  for (int e = 1; e <= 12; ++e) EXPECT_EQ(c.old_to_new[1].at(e), 13 - e) << "edge " << e;
  // Every incidence is preserved by the map.
  for (int dim = 1; dim <= 3; ++dim)
    for (int id : a.ids(dim)) {
      std::vector<int> mapped;
      for (int x : a.boundary({dim, id})) mapped.push_back(c.old_to_new[dim - 1].at(x));
      std::sort(mapped.begin(), mapped.end());
      EXPECT_EQ(mapped, b.boundary({dim, c.old_to_new[dim].at(id)}));
    }
  // A box is symmetric: structure alone cannot tell its faces apart.
  EXPECT_TRUE(std::any_of(c.matches.begin(), c.matches.end(),
                          [](const EntityMatch& m) { return m.how == MatchHow::Geometry; }));
}

TEST(EntityMatch, AgreeingIdsWinHoweverFarTheChangeMovesTheEntities) {
  // The same box turned half a turn about z: every id, dimension and
  // incidence agrees, but face x- now lies where x+ was. Matched by graph and
  // positions, the symmetric faces swapped and the copy came out mirrored
  // (every tet inverted); agreeing ids are the map.
  const std::array<double, 3> size{4, 2, 1};
  Mesh turned = test::box_geometry(size, 4);
  for (std::size_t n = 0; n < turned.node_count(); ++n) {
    turned.coords[3 * n] = size[0] - turned.coords[3 * n];
    turned.coords[3 * n + 1] = size[1] - turned.coords[3 * n + 1];
  }
  DesignModel a = DesignModel::from_mesh(test::box_geometry(size, 4), "a");
  DesignModel b = DesignModel::from_mesh(turned, "b");
  const EntityCorrespondence c = match_entities(a, b);
  ASSERT_TRUE(c.complete);
  EXPECT_TRUE(c.by_ids);
  for (const auto& m : c.matches) {
    EXPECT_EQ(m.new_id, m.old_entity.id) << entity_name(m.old_entity);
    EXPECT_EQ(m.how, MatchHow::Id);
  }
}

TEST(EntityMatch, AddedFaceIsNamedAsNew) {
  DesignModel a = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 8), "a");
  DesignModel b = DesignModel::from_mesh(
      test::box_geometry({4, 2, 1}, 8, [](int axis, int side, double u, double) {
        return axis == 2 && side == 1 && u > 0.75 ? 7 : 1 + 2 * axis + side;
      }),
      "b");
  EntityCorrespondence c = match_entities(a, b);
  EXPECT_FALSE(c.complete);
  EXPECT_NE(std::find(c.new_entities.begin(), c.new_entities.end(), EntityKey{2, 7}), c.new_entities.end());
  EXPECT_EQ(std::count_if(c.new_entities.begin(), c.new_entities.end(), [](EntityKey e) { return e.dim == 0; }), 2);
  EXPECT_TRUE(c.missing_entities.empty());
  EXPECT_FALSE(c.differences.empty());
}

}  // namespace
}  // namespace pam
