#include "io/vtk_msh_cursor.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/error.h"

namespace pam {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

std::string printable_token(std::string_view t) { return printable(t); }

MixedCursor::MixedCursor(std::string_view bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}

namespace {

// Newlines in [b, e), eight bytes at a time: the number loops skip whole
// node and element blocks ahead of the line count, which then catches up
// over megabytes at once (a byte at a time it was an eighth of reading a
// design model). In x = word ^ "\n\n..", a newline is a zero byte; adding
// 0x7F to each byte's low 7 bits sets its top bit unless they are all zero
// (no carry leaves the byte), and or-ing x keeps bytes of 0x80 and above
// out: the top bits left clear are exactly the newlines.
std::int64_t count_newlines(const char* b, const char* e) {
  std::int64_t n = 0;
  for (; e - b >= 8; b += 8) {
    std::uint64_t w;
    std::memcpy(&w, b, 8);
    const std::uint64_t x = w ^ 0x0A0A0A0A0A0A0A0AULL;
    const std::uint64_t t = ((x & 0x7F7F7F7F7F7F7F7FULL) + 0x7F7F7F7F7F7F7F7FULL) | x;
    // One bit per newline byte, summed into the top byte by a multiply (no
    // popcount instruction in the baseline x86-64 the build targets).
    n += static_cast<std::int64_t>((((~t & 0x8080808080808080ULL) >> 7) * 0x0101010101010101ULL) >> 56);
  }
  for (; b < e; ++b) n += *b == '\n';
  return n;
}

}  // namespace

void MixedCursor::sync_lines() const {
  if (counted_ < pos_) line_ += count_newlines(bytes_.data() + counted_, bytes_.data() + pos_);
  counted_ = std::max(counted_, pos_);
}

void MixedCursor::fail(const std::string& why) const { throw_bad_input("cannot read mesh", path_, line(), why); }

void MixedCursor::fail_at_line(std::int64_t line, const std::string& why) const {
  throw_bad_input("cannot read mesh", path_, line, why);
}

void MixedCursor::skip_space() {
  sync_lines();
  while (pos_ < bytes_.size() && is_space(bytes_[pos_])) {
    if (bytes_[pos_] == '\n') ++line_;
    ++pos_;
  }
  counted_ = pos_;
}

bool MixedCursor::at_end() {
  skip_space();
  return pos_ >= bytes_.size();
}

std::string_view MixedCursor::peek_token() {
  skip_space();
  std::size_t end = pos_;
  while (end < bytes_.size() && !is_space(bytes_[end])) ++end;
  return bytes_.substr(pos_, end - pos_);
}

std::string_view MixedCursor::next_token() {
  std::string_view t = peek_token();
  if (t.empty()) fail("unexpected end of file");
  pos_ += t.size();
  return t;
}

std::string_view MixedCursor::rest_of_line() {
  sync_lines();
  std::size_t start = pos_;
  while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
  std::string_view s = bytes_.substr(start, pos_ - start);
  if (pos_ < bytes_.size()) {
    ++pos_;
    ++line_;
  }
  counted_ = pos_;
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

std::int64_t MixedCursor::next_int(const char* what_is_expected) {
  std::string_view t = next_token();
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (*b == '+') ++b;
  std::int64_t v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range)
    fail(std::string(what_is_expected) + " out of range: '" + printable_token(t) + "'");
  if (ec != std::errc() || p != e) fail(std::string("expected ") + what_is_expected + ", found '" + printable_token(t) + "'");
  return v;
}

std::int64_t MixedCursor::next_int_in(std::int64_t lo, std::int64_t hi, const char* what_is_expected) {
  std::int64_t v = next_int(what_is_expected);
  if (v < lo || v > hi)
    fail(std::string(what_is_expected) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  return v;
}

double MixedCursor::next_number(const char* what_is_expected) {
  std::string_view t = next_token();
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (*b == '+') ++b;
  double v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range && p == e) {
    // from_chars reports both overflow and underflow this way; an underflow
    // (a negative exponent) is a harmless zero, an overflow is infinite.
    bool negative_exponent = t.find("e-") != std::string_view::npos || t.find("E-") != std::string_view::npos;
    v = negative_exponent ? 0.0 : HUGE_VAL;
    ec = std::errc();
  }
  if (ec != std::errc() || p != e) fail(std::string("expected ") + what_is_expected + ", found '" + printable_token(t) + "'");
  return v;
}

double MixedCursor::next_finite(const char* what_is_expected) {
  double v = next_number(what_is_expected);
  if (!std::isfinite(v)) fail(std::string("non-finite ") + what_is_expected);
  return v;
}

const char* MixedCursor::take_bytes(std::size_t n, const char* what_is_read) {
  if (n > remaining_bytes())
    fail(std::string("truncated ") + what_is_read + ": needs " + std::to_string(n) + " bytes at byte offset " +
         std::to_string(pos_) + ", only " + std::to_string(remaining_bytes()) + " left");
  const char* p = bytes_.data() + pos_;
  pos_ += n;
  return p;
}

void MixedCursor::skip_line_ending() {
  sync_lines();
  if (pos_ < bytes_.size() && bytes_[pos_] == '\r') ++pos_;
  if (pos_ < bytes_.size() && bytes_[pos_] == '\n') {
    ++pos_;
    ++line_;
  }
  counted_ = pos_;
}

void MixedCursor::skip_to(std::size_t offset) {
  if (offset <= pos_) return;
  offset = std::min(offset, bytes_.size());
  pos_ = offset;
  sync_lines();
}

}  // namespace pam
