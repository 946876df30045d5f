#include "lineage/lineage_text_scan.h"

#include <gtest/gtest.h>

namespace pam::lineage {
namespace {

const std::set<std::string> kParsed = {"schema", "inserted"};

TEST(LineageTextScan, ReadsTheLongArraysAndParsesTheNamedMembers) {
  const auto s = scan_lineage_text(
      R"( {"schema":"pam.lineage/1", "node_fate" : [0, 1,2 ] ,"node_source":[],"element_source":[-1,-0,123456789012345678],)"
      R"("inserted":[{"w":[0.5,1e-3,-2.5E+10]}],"tool":{"a":[true,false,null,"x y"],"b":{}}} )" "\n",
      kParsed);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(*s->node_fate, (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_TRUE(s->node_source->empty());
  EXPECT_EQ(*s->element_source, (std::vector<std::int64_t>{-1, 0, 123456789012345678}));
  EXPECT_EQ(s->members.at("schema"), "pam.lineage/1");
  EXPECT_EQ(s->members.at("inserted")[0]["w"][2], -2.5e10);
  EXPECT_FALSE(s->members.contains("tool"));  // checked, not kept
}

TEST(LineageTextScan, LeavesAbsentArraysAbsent) {
  const auto s = scan_lineage_text(R"({"schema":"x"})", kParsed);
  ASSERT_TRUE(s.has_value());
  EXPECT_FALSE(s->node_fate.has_value());
  EXPECT_FALSE(s->element_source.has_value());
}

// Everything outside the plain subset is left to the whole-document parse.
TEST(LineageTextScan, GivesUpOutsideThePlainSubset) {
  for (const char* text : {
           R"([1])",                                  // not an object
           R"({"a":1,"a":2})",                        // a repeated key
           R"({"a\u0041":1})",                        // an escape in a key
           R"({"a":"\n"})",                           // an escape in a string
           "{\"a\":\"\xc3\xa9\"}",                    // a byte beyond ASCII
           R"({"node_fate":[0,1.0]})",                // a long array with a non-integer
           R"({"node_fate":[0,1234567890123456789]})",  // more digits than kept exact
           R"({"node_fate":[01]})",                   // a leading zero
           R"({"node_fate":"0"})",                    // not an array
           R"({"a":1e999})",                          // an exponent of three digits
           R"({"a":[1,]})",                           // a syntax error
           R"({"a":tru})",                            // a misspelt literal
           R"({"a":1} x)",                            // text after the object
           R"({"a":1)",                               // cut short
           R"({"a":[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]})",
       })
    EXPECT_FALSE(scan_lineage_text(text, kParsed).has_value()) << text;
}

}  // namespace
}  // namespace pam::lineage
