#include "vt/entity_map.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "model/box_geometry.h"
#include "vt/mesh_model.h"
#include "vt/vt_rebase.h"

namespace pam {
namespace {

TEST(EntityMap, WrittenMapReadsBackForReassign) {
  DesignModel a = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "a.mesh");
  DesignModel b = DesignModel::from_mesh(test::box_geometry({5, 2, 1}, 4), "b.mesh");
  VirtualTopology vt;
  vt.mesh_size = 2;
  vt.entities.push_back({2, 100, {1, 3}, {}, "merged"});
  MeshModel mm(a, vt, "a.vt.json");
  EntityMapContent content;
  content.old_model = "a.mesh";
  content.new_model = "b.mesh";
  content.old_vt = "a.vt.json";
  content.correspondence = match_entities(a, b);
  content.mesh_model = rebase_virtual_topology(mm, content.correspondence);
  std::string text = entity_map_json(content);
  EXPECT_NE(text.find("\"schema\": \"pam.map/1\""), std::string::npos);
  EntityMap map = parse_entity_map(text, "m.map.json");
  EXPECT_TRUE(map.complete);
  EXPECT_TRUE(map.passed);
  EXPECT_EQ(map.old_to_new[2], content.correspondence.old_to_new[2]);
  EXPECT_EQ(map.old_to_new[0].size(), 8u);
  ASSERT_EQ(map.mesh_model.entities.size(), 1u);
  EXPECT_EQ(map.mesh_model.entities[0].of, (std::vector<int>{1, 3}));
  // The same content gives the same bytes.
  EXPECT_EQ(entity_map_json(content), text);
}

TEST(EntityMap, RejectsOtherFiles) {
  EXPECT_THROW(parse_entity_map("[1, 2", "x.map.json"), Error);
  EXPECT_THROW(parse_entity_map(R"({"schema": "pam.vt/1"})", "x.map.json"), Error);
  EXPECT_THROW(parse_entity_map(R"({"schema": "pam.map/1", "complete": true, "checks": {"passed": true},
                                    "old_to_new": {"vertices": {"a": 1}, "edges": {}, "faces": {}, "volumes": {}}})",
                                "x.map.json"),
               Error);
}

}  // namespace
}  // namespace pam
