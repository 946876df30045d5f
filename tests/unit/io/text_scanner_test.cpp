#include "io/text_scanner.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pam {
namespace {

TEST(TextScanner, ReadsTokensNumbersAndLines) {
  TextScanner s("a 12\n# c\n-3.5e2 +7", "f.mesh");
  s.set_comment_char('#');
  EXPECT_EQ(s.next_token(), "a");
  EXPECT_EQ(s.next_int(), 12);
  EXPECT_DOUBLE_EQ(s.next_double(), -350.0);
  EXPECT_EQ(s.line(), 3);
  EXPECT_EQ(s.next_int(), 7);
  EXPECT_TRUE(s.at_end());
}

TEST(TextScanner, RejectsNonFiniteAndGarbageWithTheLine) {
  TextScanner s("1\nnan", "f.mesh");
  EXPECT_DOUBLE_EQ(s.next_double(), 1.0);
  try {
    s.next_double();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("'f.mesh':2"), std::string::npos);
  }
  TextScanner g("1e999", "f");
  EXPECT_THROW(g.next_double(), Error);
  TextScanner h("12x", "f");
  EXPECT_THROW(h.next_int(), Error);
  TextScanner e("", "f");
  EXPECT_THROW(e.next_token(), Error);
}

TEST(TextScanner, CountMustFitInTheRemainingBytes) {
  EXPECT_THROW(check_count_fits(1000000000000LL, 8, 1024, "f", 3, "vertex"), Error);
  EXPECT_THROW(check_count_fits(-1, 8, 1024, "f", 3, "vertex"), Error);
  EXPECT_NO_THROW(check_count_fits(100, 8, 1024, "f", 3, "vertex"));
}

}  // namespace
}  // namespace pam
