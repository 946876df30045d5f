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

std::string map_error(const std::string& text) {
  try {
    (void)parse_entity_map(text, "x.map.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "read: " << text;
  return "";
}

std::string map_with(const std::string& schema, const std::string& faces) {
  return R"({"schema": )" + schema + R"(, "complete": true, "checks": {"passed": true},
            "old_to_new": {"vertices": {}, "edges": {}, "faces": )" + faces + R"(, "volumes": {}}})";
}

// A "schema" of another kind was a JSON type error: an internal error (exit 4).
TEST(EntityMap, ASchemaOfAnotherKindIsTheWrongSchema) {
  for (const char* schema : {"false", "0", "null", "[]", "{}", R"("pam.map/2")"})
    EXPECT_EQ(map_error(map_with(schema, "{}")), R"(bad entity map 'x.map.json': "schema" must be "pam.map/1")")
        << schema;
  EXPECT_EQ(map_error("[1]"), "bad entity map 'x.map.json': the file must hold a JSON object");
}

// New ids wrapped to 32 bits or were truncated: 2^40 was 0, 1.5 was 1,
// false was 0, 1e308 was -2147483648.
TEST(EntityMap, NewIdsOutsideTheIdTypeAreBadInputNamingTheKey) {
  const std::string head = "bad entity map 'x.map.json': old_to_new.faces.7 must be an integer from -2147483648 to "
                           "2147483647, not ";
  EXPECT_EQ(map_error(map_with(R"("pam.map/1")", R"({"7": 1099511627776})")), head + "1099511627776");
  EXPECT_EQ(map_error(map_with(R"("pam.map/1")", R"({"7": 1.5})")), head + "1.5");
  EXPECT_EQ(map_error(map_with(R"("pam.map/1")", R"({"7": false})")), head + "false");
  EXPECT_EQ(map_error(map_with(R"("pam.map/1")", R"({"7": 1e308})")), head + "1e+308");
  const EntityMap map = parse_entity_map(map_with(R"("pam.map/1")", R"({"7": 2147483647, "-3": 4})"), "x.map.json");
  EXPECT_EQ(map.old_to_new[2].at(7), 2147483647);
  EXPECT_EQ(map.old_to_new[2].at(-3), 4);
}

// An old id is the key: only an integer's digits, shown printable when not.
TEST(EntityMap, OldIdsAreIntegersAndShownPrintable) {
  const std::string head = "bad entity map 'x.map.json': old_to_new.faces: '";
  EXPECT_EQ(map_error(map_with(R"("pam.map/1")", R"({"4294967396": 1})")), head + "4294967396' is not an id");
  EXPECT_EQ(map_error(map_with(R"("pam.map/1")", R"({" 5": 1})")), head + " 5' is not an id");
  EXPECT_EQ(map_error(map_with(R"("pam.map/1")", R"({"5\u001b[2J\n": 1})")), head + "5?[2J?' is not an id");
}

}  // namespace
}  // namespace pam
