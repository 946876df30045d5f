#include "model/model_report.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model/box_geometry.h"

namespace pam {
namespace {

std::vector<std::string> keys(const nlohmann::ordered_json& j) {
  std::vector<std::string> out;
  for (const auto& [k, v] : j.items()) out.push_back(k);
  return out;
}

TEST(ModelReport, EntityCountsPerDimensionInOrder) {
  const DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "box");
  const nlohmann::ordered_json j = entity_counts_json(m);
  EXPECT_EQ(keys(j), (std::vector<std::string>{"vertices", "edges", "faces", "volumes"}));
  for (int dim = 0; dim <= 3; ++dim) EXPECT_EQ(j[entity_dim_plural(dim)], m.ids(dim).size());
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["edges"], 12);
  EXPECT_EQ(j["faces"], 6);
}

TEST(ModelReport, CompileReportCountsTheGeometry) {
  // n = 4 cells a side: each of the 12 edges is a polyline of 4 segments,
  // each of the 6 faces 4 x 4 squares of 2 triangles.
  const DesignModel m = DesignModel::from_mesh(test::box_geometry({4, 2, 1}, 4), "box");
  const nlohmann::ordered_json j = compile_report(m, 12345, {"a note"});
  EXPECT_EQ(keys(j), (std::vector<std::string>{"counts", "nodes", "segments", "triangles", "bytes", "notes"}));
  EXPECT_EQ(j["counts"], entity_counts_json(m));
  EXPECT_EQ(j["nodes"], m.node_count());
  EXPECT_EQ(j["nodes"], 6 * 4 * 4 + 2);  // a box surface of n x n squares a side: 6 n^2 + 2 nodes
  EXPECT_EQ(j["segments"], 12 * 4);
  EXPECT_EQ(j["triangles"], 6 * 4 * 4 * 2);
  EXPECT_EQ(j["bytes"], 12345);
  EXPECT_EQ(j["notes"], (std::vector<std::string>{"a note"}));
  EXPECT_TRUE(compile_report(m, 0, {})["notes"].is_array());
}

}  // namespace
}  // namespace pam
