#include "vt/virtual_topology.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "model/box_geometry.h"

namespace pam {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  ADD_FAILURE() << "expected a pam::Error";
  return {};
}

TEST(VirtualTopology, ParsesTheArchitectureExample) {
  VirtualTopology vt = parse_virtual_topology(R"({
    "schema": "pam.vt/1", "mesh_size": 0.8,
    "entities": [
      {"dim": 2, "id": 100, "of": [4, 9, 10]},
      {"dim": 1, "id": 200, "of": [17, 18]},
      {"dim": 2, "id": 300, "split_of": 1, "note": "cut between the two sweeps"}
    ],
    "suppressed": [{"dim": 2, "id": 9, "why": "fillet narrower than the mesh size", "size": 0.3}]
  })", "a.vt.json");
  EXPECT_DOUBLE_EQ(vt.mesh_size, 0.8);
  ASSERT_EQ(vt.entities.size(), 3u);
  EXPECT_EQ(vt.entities[0].of, (std::vector<int>{4, 9, 10}));
  EXPECT_EQ(vt.entities[2].split_of, 1);
  EXPECT_EQ(vt.entities[2].note, "cut between the two sweeps");
  ASSERT_EQ(vt.suppressed.size(), 1u);
  EXPECT_DOUBLE_EQ(vt.suppressed[0].size, 0.3);
  // Written and read back: the same content.
  VirtualTopology again = parse_virtual_topology(virtual_topology_json(vt), "b.vt.json");
  EXPECT_EQ(virtual_topology_json(again), virtual_topology_json(vt));
}

TEST(VirtualTopology, EmptyFileMeansTheDesignModel) {
  VirtualTopology vt = parse_virtual_topology(R"({"schema": "pam.vt/1"})", "e.vt.json");
  EXPECT_TRUE(vt.entities.empty());
  EXPECT_FALSE(vt.has_mesh_size());
}

TEST(VirtualTopology, RejectsWhatIsNotAVirtualTopology) {
  std::string e = error_of([] { parse_virtual_topology("{\n \"schema\": \"pam.vt/1\",\n oops }", "bad.vt.json"); });
  EXPECT_NE(e.find("'bad.vt.json':3"), std::string::npos) << e;
  EXPECT_NE(e.find("not JSON"), std::string::npos) << e;
  e = error_of([] { parse_virtual_topology(R"({"schema": "pam.vt/2"})", "v2.vt.json"); });
  EXPECT_NE(e.find("pam.vt/1"), std::string::npos) << e;
  e = error_of([] {
    parse_virtual_topology(R"({"schema": "pam.vt/1", "entities": [{"dim": 2, "id": 1}]})", "x.vt.json");
  });
  EXPECT_NE(e.find("exactly one of"), std::string::npos) << e;
  e = error_of([] {
    parse_virtual_topology(R"({"schema": "pam.vt/1", "entities": [{"dim": 5, "id": 1, "of": [1]}]})", "x.vt.json");
  });
  EXPECT_NE(e.find("\"dim\""), std::string::npos) << e;
}

// Ids wrapped to 32 bits: 2^40 was id 0, 2^32 + 100 was 100.
TEST(VirtualTopology, IdsOutsideTheIdTypeAreBadInputNamingTheKey) {
  auto error = [](const std::string& entities, const std::string& suppressed = "[]") {
    return error_of([&] {
      parse_virtual_topology(R"({"schema": "pam.vt/1", "mesh_size": 1, "entities": )" + entities +
                                 R"(, "suppressed": )" + suppressed + "}",
                             "x.vt.json");
    });
  };
  const std::string range = " must be an integer from -2147483648 to 2147483647, not ";
  EXPECT_EQ(error(R"([{"dim": 2, "id": 1099511627776, "of": [1]}])"),
            "bad virtual topology 'x.vt.json': entities[0].id" + range + "1099511627776");
  EXPECT_EQ(error(R"([{"dim": 2, "id": 100, "of": [1, 4294967396]}])"),
            "bad virtual topology 'x.vt.json': entities[0].of[1]" + range + "4294967396");
  EXPECT_EQ(error(R"([{"dim": 2, "id": 100, "of": [1]}, {"dim": 2, "id": 101, "split_of": 1e308}])"),
            "bad virtual topology 'x.vt.json': entities[1].split_of" + range + "1e+308");
  EXPECT_EQ(error("[]", R"([{"dim": 2, "id": false}])"),
            "bad virtual topology 'x.vt.json': suppressed[0].id" + range + "false");
  EXPECT_EQ(error("[]", R"([{"dim": 2, "id": 1.5}])"),
            "bad virtual topology 'x.vt.json': suppressed[0].id" + range + "1.5");
  EXPECT_EQ(error(R"([{"dim": 4294967298, "id": 1, "of": [1]}])"),
            "bad virtual topology 'x.vt.json': entities[0].dim" + range + "4294967298");
}

TEST(VirtualTopology, SuppressedFeaturesNeedAMeshSizeFromTheFileOrTheTool) {
  const VirtualTopology none = parse_virtual_topology(R"({"schema": "pam.vt/1", "suppressed": [{"dim": 2, "id": 9}]})",
                                                      "s.vt.json");
  EXPECT_EQ(error_of([&] { suppression_mesh_size(none, 0, "s.vt.json"); }),
            "bad virtual topology 's.vt.json': it suppresses features but gives no \"mesh_size\" to check them "
            "against (add one, or pass --mesh-size H)");
  EXPECT_EQ(suppression_mesh_size(none, 0.5, "s.vt.json"), 0.5);
  VirtualTopology sized = none;
  sized.mesh_size = 0.8;
  EXPECT_EQ(suppression_mesh_size(sized, 0, "s.vt.json"), 0.8);
  EXPECT_EQ(suppression_mesh_size(sized, 0.5, "s.vt.json"), 0.5);
  EXPECT_EQ(suppression_mesh_size(VirtualTopology{}, 0, "e.vt.json"), 0);
}

TEST(VirtualTopology, CheckNamesEntitiesTheDesignDoesNotHave) {
  DesignModel box = DesignModel::from_mesh(test::box_geometry({1, 1, 1}, 2), "box.mesh");
  VirtualTopology vt;
  vt.entities.push_back({2, 100, {1, 42}, {}, ""});
  std::string e = error_of([&] { check_virtual_topology(vt, box, "u.vt.json"); });
  EXPECT_NE(e.find("face 42"), std::string::npos) << e;
  EXPECT_NE(e.find("box.mesh"), std::string::npos) << e;

  vt.entities = {{2, 100, {1, 3}, {}, ""}, {2, 101, {3, 5}, {}, ""}};
  e = error_of([&] { check_virtual_topology(vt, box, "twice.vt.json"); });
  EXPECT_NE(e.find("two composites"), std::string::npos) << e;

  vt.entities.clear();
  vt.suppressed = {{2, 77, "", 0.1}};
  e = error_of([&] { check_virtual_topology(vt, box, "s.vt.json"); });
  EXPECT_NE(e.find("suppressed face 77"), std::string::npos) << e;

  // Adjacent faces and a chain of edges pass.
  vt.suppressed.clear();
  vt.entities = {{2, 100, {1, 3}, {}, ""}};
  EXPECT_NO_THROW(check_virtual_topology(vt, box, "ok.vt.json"));
}

}  // namespace
}  // namespace pam
