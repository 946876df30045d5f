#include "lineage/lineage_json.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pam::lineage {
namespace {

Lineage example() {
  Lineage l;
  l.stages = {"reassign", "refine"};
  l.input_nodes = 3;
  l.input_elements = 2;
  l.node_fate = {NodeFate::Kept, NodeFate::Moved, NodeFate::Inserted};
  l.node_source = {0, 2, kNoIndex};
  InsertedNode n;
  n.node = 2;
  n.element = 1;
  n.from = {0, 2};
  n.weights = {0.25, 0.75};
  n.kind = InsertionKind::BoundaryEdge;
  n.entity = 7;
  n.projected = true;
  l.inserted = {n};
  l.removed_nodes = {{1, NodeFate::Merged, 0}};
  l.element_source = {1, kNoIndex};
  return l;
}

TEST(LineageJson, ReadsBackWhatItWrites) {
  const Lineage l = example();
  const std::string text = lineage_json_text(l);
  ASSERT_EQ(text.back(), '\n');
  const Lineage back = lineage_from_json_text(text, "x.json");
  EXPECT_EQ(back.stages, l.stages);
  EXPECT_EQ(back.node_fate, l.node_fate);
  EXPECT_EQ(back.node_source, l.node_source);
  ASSERT_EQ(back.inserted.size(), 1u);
  EXPECT_EQ(back.inserted[0].from, l.inserted[0].from);
  EXPECT_EQ(back.inserted[0].weights, l.inserted[0].weights);
  EXPECT_EQ(back.inserted[0].kind, InsertionKind::BoundaryEdge);
  EXPECT_EQ(back.inserted[0].entity, 7);
  EXPECT_TRUE(back.inserted[0].projected);
  EXPECT_EQ(back.removed_nodes[0].fate, NodeFate::Merged);
  EXPECT_EQ(back.element_source, l.element_source);
  EXPECT_EQ(lineage_json_text(back), text);
}

TEST(LineageJson, ToolDataGoesUnderItsKey) {
  const nlohmann::ordered_json extra = {{"displacement", {{0, 0, 0}}}};
  const std::string text = lineage_json_text(example(), "reassign", &extra);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["reassign"]["displacement"][0][2], 0);
  EXPECT_EQ(j["counts"]["nodes"]["merged"], 1);
  EXPECT_EQ(j["counts"]["elements"]["removed"], 1);
}

// The removed nodes' records, written by hand, are the text the JSON
// tree's dump gives: merged and deleted nodes (into -1), and none.
TEST(LineageJson, RemovedNodesAreWhatTheJsonDumpWrites) {
  Lineage l = example();
  l.input_nodes = 5;
  l.removed_nodes = {{1, NodeFate::Merged, 0}, {3, NodeFate::Deleted, kNoIndex}, {4, NodeFate::Merged, 12345}};
  for (const bool none : {false, true}) {
    if (none) l.removed_nodes.clear();
    nlohmann::ordered_json removed = nlohmann::ordered_json::array();
    for (const RemovedNode& r : l.removed_nodes)
      removed.push_back({{"node", r.node}, {"fate", node_fate_name(r.fate)}, {"into", r.into}});
    const std::string expected = "\"removed_nodes\":" + removed.dump() + ",\"element_source\":";
    EXPECT_NE(lineage_json_text(l).find(expected), std::string::npos) << expected;
  }
}

void expect_bad(const std::string& text, const std::string& why) {
  try {
    lineage_from_json_text(text, "bad.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.path(), "bad.json");
    EXPECT_NE(e.why().find(why), std::string::npos) << e.why();
  }
}

TEST(LineageJson, RefusesWhatIsNotALineage) {
  std::string text = lineage_json_text(example());
  expect_bad("{}", "no \"schema\"");
  expect_bad("{\"schema\": \"pam.refine-lineage/1\"}", "not a pam.lineage/1 file");
  expect_bad("[1]", "no \"schema\"");
  std::string out_of_range = text;
  out_of_range.replace(out_of_range.find("\"node_source\":[0,2,-1]"), 22, "\"node_source\":[0,9,-1]");
  expect_bad(out_of_range, "a node source 9 out of range");
  std::string unaccounted = text;
  unaccounted.replace(unaccounted.find("\"removed_nodes\":["), 17, "\"removed_nodes\":[],\"x\":[");
  expect_bad(unaccounted, "input node 1 is not accounted for");
}

// The scanned read (plain JSON, as the tools write it) and the whole-document
// parse (any other JSON: here the same text with an escape in a key of its
// own, which the scan leaves to the parse) read the same lineage, and
// refuse the same texts with the same message.
void expect_same(const Lineage& a, const Lineage& b) {
  EXPECT_EQ(a.stages, b.stages);
  EXPECT_EQ(a.input_nodes, b.input_nodes);
  EXPECT_EQ(a.input_elements, b.input_elements);
  EXPECT_EQ(a.node_fate, b.node_fate);
  EXPECT_EQ(a.node_source, b.node_source);
  EXPECT_EQ(a.element_source, b.element_source);
  EXPECT_EQ(lineage_json_text(a), lineage_json_text(b));
}

std::string message_of(const std::string& text) {
  try {
    lineage_from_json_text(text, "x.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string with_escaped_key(std::string text) {
  return text.insert(1, "\"k\\u0041\":1,");
}

TEST(LineageJson, ScannedAndParsedReadsAgree) {
  const nlohmann::ordered_json extra = {{"displacement", {{0.5, -1e-3, 2.0E+10}, {0, 0, 0}}},
                                        {"method", {"keep", "moved"}},
                                        {"flags", {true, false, nullptr}}};
  const std::string text = lineage_json_text(example(), "reassign", &extra);
  const std::string escaped = with_escaped_key(text);
  ASSERT_NE(escaped, text);
  expect_same(lineage_from_json_text(text, "x.json"), lineage_from_json_text(escaped, "x.json"));
  // Spaces and newlines between the tokens read the same.
  std::string spaced;
  for (char c : text) {
    spaced += c;
    if (c == ',' || c == ':' || c == '[') spaced += " \n\t";
  }
  expect_same(lineage_from_json_text(spaced, "x.json"), lineage_from_json_text(text, "x.json"));

  // Wrong in the long arrays, in the members beside them, or not JSON at all.
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  const std::vector<std::string> bad = {
      replaced("\"node_fate\":[0,1,2]", "\"node_fate\":[0,1.0,2]"),
      replaced("\"node_fate\":[0,1,2]", "\"node_fate\":[0,1,7]"),
      replaced("\"node_fate\":[0,1,2]", "\"node_fate\":[0,1]"),
      replaced("\"node_fate\":[0,1,2]", "\"node_fate\":[0,01,2]"),
      replaced("\"node_fate\":[0,1,2]", "\"node_fate\":\"kept\""),
      replaced("\"node_fate\":[0,1,2]", "\"node_fates_gone\":[0,1,2]"),
      replaced("\"element_source\":[1,-1]", "\"element_source\":[1,-2]"),
      replaced("\"element_source\":[1,-1]", "\"element_source\":[1,-1],\"element_source\":[1]"),
      replaced("\"stages\":[\"reassign\",\"refine\"]", "\"stages\":[\"reassign\",3]"),
      replaced("\"flags\":[true,false,null]", "\"flags\":[true,fals,null]"),
      replaced("-0.001", "1e999"),
      text.substr(0, text.size() / 2),
      text + "x",
  };
  for (const std::string& t : bad) {
    const std::string m = message_of(t);
    EXPECT_NE(m, "") << t;
    EXPECT_EQ(m, message_of(with_escaped_key(t))) << t;
  }
}

}  // namespace
}  // namespace pam::lineage
