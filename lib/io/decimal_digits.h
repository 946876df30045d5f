#pragma once
// Runs of ASCII decimal digits read eight bytes at a time in one 64-bit word
// ("SWAR"): a design model's coordinates are 16- and 17-digit decimals, and
// reading them a byte at a time (a dozen instructions per digit) was most of
// the MSH reader's time. One word gives how many of its bytes are digits
// (a mask and a count of trailing zeros) and their value (three multiplies),
// so a 17-digit number takes three steps instead of seventeen.

#include <cstdint>
#include <cstring>

namespace pam {

namespace decimal_detail {

// The 8 bytes at p, the first byte lowest (the order text is read in).
inline std::uint64_t load_le(const char* p) {
  unsigned char b[8];
  std::memcpy(b, p, 8);
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | b[i];
  return v;
}

// How many of the word's bytes, from its first, are '0'..'9'. A byte is a
// digit when x = b ^ '0' is below 10: its low 7 bits plus 0x76 reach 0x80
// exactly when they are 10 or more (no carry out of the byte), and x's own
// top bit catches bytes of 0x80 and above.
inline int leading_digits(std::uint64_t w) {
  const std::uint64_t x = w ^ 0x3030303030303030ULL;
  const std::uint64_t not_digit = (((x & 0x7F7F7F7F7F7F7F7FULL) + 0x7676767676767676ULL) | x) & 0x8080808080808080ULL;
  return not_digit == 0 ? 8 : __builtin_ctzll(not_digit) / 8;
}

// The value of 8 digit bytes, the first most significant: digit pairs,
// then quadruples, then the two halves.
inline std::uint64_t eight_digits_value(std::uint64_t w) {
  w -= 0x3030303030303030ULL;
  w = w * 10 + (w >> 8);
  w = (((w & 0x000000FF000000FFULL) * 0x000F424000000064ULL) + (((w >> 16) & 0x000000FF000000FFULL) * 0x0000271000000001ULL)) >> 32;
  return w;
}

// The value of the first k (1..8) bytes of w, all digits: moved to the top
// of the word behind 8 - k '0' bytes.
inline std::uint64_t first_digits_value(std::uint64_t w, int k) {
  if (k == 8) return eight_digits_value(w);
  const int shift = 8 * (8 - k);
  return eight_digits_value(w << shift | (0x3030303030303030ULL >> (8 * k)));
}

constexpr std::uint64_t kPow10[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

}  // namespace decimal_detail

// Appends the run of digits at *q (the buffer ends at `end`) to *value
// (value * 10^k + the run's k digits) and advances *q and *count by k. Stops
// at the first byte that is not a digit. Returns false when *count would pass
// max_digits (at most 19, so *value cannot overflow); *q, *value and *count
// are then unspecified.
inline bool append_digit_run(const char** q, const char* end, std::uint64_t* value, int* count, int max_digits) {
  using namespace decimal_detail;
  for (;;) {
    if (end - *q < 8) {
      // The last bytes of the buffer: one at a time.
      for (; *q < end && **q >= '0' && **q <= '9'; ++*q) {
        if (*count >= max_digits) return false;
        *value = 10 * *value + static_cast<std::uint64_t>(**q - '0');
        ++*count;
      }
      return true;
    }
    const std::uint64_t w = load_le(*q);
    const int k = leading_digits(w);
    if (k == 0) return true;
    if (*count + k > max_digits) return false;
    *value = *value * kPow10[k] + first_digits_value(w, k);
    *q += k;
    *count += k;
    if (k < 8) return true;
  }
}

}  // namespace pam
