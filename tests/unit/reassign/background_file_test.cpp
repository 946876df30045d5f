#include "reassign/background_file.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace pam {
namespace {

// A "schema" of another kind (false, 0, ...) was a JSON type error: an
// internal error (exit 4). It is the wrong schema, as any other.
TEST(BackgroundFile, ASchemaOrFingerprintOfAnotherKindIsBadInput) {
  Mesh mesh;
  mesh.add_node(0, 0, 0, 0);
  for (const char* schema : {"false", "0", "null", "[]", "{}"}) {
    try {
      (void)parse_background(std::string(R"({"schema": )") + schema + "}", "b.json", mesh);
      ADD_FAILURE() << schema;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_EQ(std::string(e.what()), R"(bad background mesh 'b.json': not a "pam.background/1" file)");
    }
  }
  try {
    (void)parse_background(R"({"schema": "pam.background/1", "nodes": 1, "fingerprint": 7})", "b.json", mesh);
    ADD_FAILURE() << "a numeric fingerprint was taken";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("built for another mesh"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pam
