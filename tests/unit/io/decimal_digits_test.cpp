#include "io/decimal_digits.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace pam {
namespace {

// The digit run a byte at a time: what append_digit_run must agree with.
bool scalar_run(const char** q, const char* end, std::uint64_t* value, int* count, int max_digits) {
  for (; *q < end && **q >= '0' && **q <= '9'; ++*q) {
    if (*count >= max_digits) return false;
    *value = 10 * *value + static_cast<std::uint64_t>(**q - '0');
    ++*count;
  }
  return true;
}

TEST(DecimalDigits, LeadingDigitsOfAWord) {
  using decimal_detail::leading_digits;
  using decimal_detail::load_le;
  EXPECT_EQ(leading_digits(load_le("12345678")), 8);
  EXPECT_EQ(leading_digits(load_le("1234567 ")), 7);
  EXPECT_EQ(leading_digits(load_le("0.123456")), 1);
  EXPECT_EQ(leading_digits(load_le(" 1234567")), 0);
  // Neighbours of '0' and '9' in every byte value: '/', ':', and bytes >= 0x80.
  for (int b = 0; b < 256; ++b) {
    std::string s = "00000000";
    s[3] = static_cast<char>(b);
    EXPECT_EQ(leading_digits(load_le(s.data())), b >= '0' && b <= '9' ? 8 : 3) << b;
  }
}

TEST(DecimalDigits, ValueOfTheFirstDigits) {
  using decimal_detail::first_digits_value;
  using decimal_detail::load_le;
  EXPECT_EQ(first_digits_value(load_le("12345678"), 8), 12345678u);
  EXPECT_EQ(first_digits_value(load_le("99999999"), 8), 99999999u);
  EXPECT_EQ(first_digits_value(load_le("1234567x"), 7), 1234567u);
  EXPECT_EQ(first_digits_value(load_le("5.000000"), 1), 5u);
  EXPECT_EQ(first_digits_value(load_le("00000012"), 8), 12u);
}

TEST(DecimalDigits, AgreesWithAByteAtATimeOnRandomRuns) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> length(0, 25), digit(0, 9), limit(1, 19), slack(0, 9);
  const std::string stops = " .e-\n\t+x";
  for (int trial = 0; trial < 20000; ++trial) {
    std::string s(static_cast<std::size_t>(length(rng)), '0');
    for (char& c : s) c = static_cast<char>('0' + digit(rng));
    if (trial % 3) s += stops[static_cast<std::size_t>(trial) % stops.size()];
    // Bytes after the run but before the buffer's end, or none: the last
    // bytes of a buffer take the byte-at-a-time path.
    for (int k = slack(rng); k > 0; --k) s += static_cast<char>('0' + digit(rng));
    const int max_digits = limit(rng);
    const std::uint64_t start = static_cast<std::uint64_t>(digit(rng));
    const int start_count = start ? 1 : 0;
    const char *q1 = s.data(), *q2 = s.data();
    std::uint64_t v1 = start, v2 = start;
    int c1 = start_count, c2 = start_count;
    const bool ok1 = append_digit_run(&q1, s.data() + s.size(), &v1, &c1, max_digits);
    const bool ok2 = scalar_run(&q2, s.data() + s.size(), &v2, &c2, max_digits);
    ASSERT_EQ(ok1, ok2) << "'" << s << "' max " << max_digits;
    if (!ok1) continue;
    EXPECT_EQ(q1 - s.data(), q2 - s.data()) << s;
    EXPECT_EQ(v1, v2) << s;
    EXPECT_EQ(c1, c2) << s;
  }
}

TEST(DecimalDigits, NineteenDigitsFitAndTwentyAreRefused) {
  const std::string nineteen = "9999999999999999999 ";
  const char* q = nineteen.data();
  std::uint64_t v = 0;
  int count = 0;
  ASSERT_TRUE(append_digit_run(&q, nineteen.data() + nineteen.size(), &v, &count, 19));
  EXPECT_EQ(v, 9999999999999999999ULL);
  EXPECT_EQ(count, 19);
  const std::string twenty = "99999999999999999999 ";
  q = twenty.data();
  v = 0;
  count = 0;
  EXPECT_FALSE(append_digit_run(&q, twenty.data() + twenty.size(), &v, &count, 19));
}

}  // namespace
}  // namespace pam
