#include "core/json_text.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace pam {
namespace {

// The error parse_json_text throws for `text`.
Error error_for(const std::string& text) {
  try {
    parse_json_text(text, "bad file", "f.json");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return Error(ErrorKind::Internal, "", "", 0, "");
}

TEST(JsonText, ParsesJson) { EXPECT_EQ(parse_json_text(R"({"a": [1, 2.5]})", "x", "f.json")["a"][1], 2.5); }

TEST(JsonText, SyntaxErrorsAreBadInputAtTheirLine) {
  const Error e = error_for("{\n  \"a\": 1,\n  oops\n}");
  EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("'f.json':3: not JSON (syntax error"), std::string::npos) << e.what();
  EXPECT_EQ(error_for("").kind(), ErrorKind::BadInput);
  EXPECT_EQ(error_for("{\"a\": [1, 2").kind(), ErrorKind::BadInput);
}

// nlohmann throws out_of_range, not parse_error, for these: they were
// internal errors (exit 4) until caught here.
TEST(JsonText, NumbersNoDoubleCanHoldAreBadInput) {
  const Error e = error_for(R"({"nodes": 31e400})");
  EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  EXPECT_NE(std::string(e.what()).find("not JSON (number overflow parsing '31e400')"), std::string::npos) << e.what();
  EXPECT_EQ(error_for("[-1e999]").kind(), ErrorKind::BadInput);
}

}  // namespace
}  // namespace pam
