#include "io/text_scanner.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <string>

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

// The one-pass reading of plain numbers and the checked reading of every
// other token agree: the same value, or an error, for each.
TEST(TextScanner, PlainAndOtherTokensReadAsTheirValuesOrErrors) {
  struct IntCase {
    const char* text;
    bool ok;
    std::int64_t value;
  };
  for (const IntCase& c : std::initializer_list<IntCase>{
           {"0", true, 0}, {"7", true, 7}, {"007", true, 7}, {"+7", true, 7}, {"-7", true, -7},
           {"123456789012345678", true, 123456789012345678}, {"1234567890123456789", true, 1234567890123456789},
           {"9223372036854775807", true, 9223372036854775807}, {"9223372036854775808", false, 0},
           {"12x", false, 0}, {"1.5", false, 0}, {"12#", false, 0}, {"x", false, 0}}) {
    for (const char* after : {"", " ", "\n", "\t9"}) {
      const std::string text = std::string(c.text) + after;  // the scanner views it
      TextScanner s(text, "f");
      if (c.ok) {
        EXPECT_EQ(s.next_int(), c.value) << c.text;
      } else {
        EXPECT_THROW(s.next_int(), Error) << c.text;
      }
    }
  }
  struct DoubleCase {
    const char* text;
    bool ok;
    double value;
  };
  for (const DoubleCase& c : std::initializer_list<DoubleCase>{
           {"0", true, 0.0}, {"1.5", true, 1.5}, {"-1.5e-3", true, -1.5e-3}, {"+2.25", true, 2.25},
           {".5", true, 0.5}, {"1e-400", true, 0.0}, {"1e400", false, 0}, {"nan", false, 0}, {"inf", false, 0},
           {"-inf", false, 0}, {"1.5x", false, 0}, {"1.5#", false, 0}, {"e5", false, 0}}) {
    for (const char* after : {"", " ", "\n"}) {
      const std::string text = std::string(c.text) + after;  // the scanner views it
      TextScanner s(text, "f");
      if (c.ok) {
        EXPECT_EQ(s.next_double(), c.value) << c.text;
        EXPECT_TRUE(s.at_end()) << c.text;
      } else {
        EXPECT_THROW(s.next_double(), Error) << c.text;
      }
    }
  }
  // Lines are still counted across numbers read in one pass.
  TextScanner lines("1\n2\n\n3.5\n4", "f");
  EXPECT_EQ(lines.next_int(), 1);
  EXPECT_EQ(lines.next_int(), 2);
  EXPECT_EQ(lines.next_double(), 3.5);
  EXPECT_EQ(lines.line(), 4);
  EXPECT_EQ(lines.next_int(), 4);
  EXPECT_EQ(lines.line(), 5);
}

TEST(TextScanner, CountMustFitInTheRemainingBytes) {
  EXPECT_THROW(check_count_fits(1000000000000LL, 8, 1024, "f", 3, "vertex"), Error);
  EXPECT_THROW(check_count_fits(-1, 8, 1024, "f", 3, "vertex"), Error);
  EXPECT_NO_THROW(check_count_fits(100, 8, 1024, "f", 3, "vertex"));
}

}  // namespace
}  // namespace pam
