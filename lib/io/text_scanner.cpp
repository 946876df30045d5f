#include "io/text_scanner.h"

#include <cmath>

#include "core/error.h"

namespace pam {

TextScanner::TextScanner(std::string_view text, std::string path, std::string what)
    : text_(text), path_(std::move(path)), what_(std::move(what)) {}

void TextScanner::fail(const std::string& why) const { throw_bad_input(what_, path_, line_, why); }

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

void TextScanner::skip_space() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (is_space(c)) {
      ++pos_;
    } else if (comment_ && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

bool TextScanner::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

std::string_view TextScanner::peek_token() {
  skip_space();
  std::size_t end = pos_;
  while (end < text_.size()) {
    if (is_space(text_[end])) break;
    ++end;
  }
  return text_.substr(pos_, end - pos_);
}

std::string_view TextScanner::next_token() {
  std::string_view t = peek_token();
  if (t.empty()) fail("unexpected end of file");
  pos_ += t.size();
  return t;
}

std::string_view TextScanner::rest_of_line() {
  std::size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::string_view s = text_.substr(start, pos_ - start);
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  return s;
}

void TextScanner::skip_line() { (void)rest_of_line(); }

// next_int and next_double first try the common token in one pass: plain
// digits (a number) ending at whitespace or the end. Anything else (a sign,
// a long or bad token, NaN, an underflow) takes the checked path below,
// which gives the same value or the same error. Finding the token and then
// parsing it was two passes over every byte of a large mesh's text
// (BENCHMARKS.md).
std::int64_t TextScanner::next_int(const char* what_is_expected) {
  skip_space();
  {
    const char* const first = text_.data() + pos_;
    const char* const end = text_.data() + text_.size();
    std::int64_t quick = 0;
    const char* at = first;
    // At most 18 digits: no overflow.
    while (at < end && at - first < 18 && static_cast<unsigned char>(*at - '0') < 10) quick = 10 * quick + (*at++ - '0');
    if (at > first && (at == end || is_space(*at))) {
      pos_ += static_cast<std::size_t>(at - first);
      return quick;
    }
  }
  std::string_view t = next_token();
  std::int64_t v = 0;
  const char* b = t.data();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) fail(std::string(what_is_expected) + " out of range: '" + printable(t) + "'");
  if (ec != std::errc() || p != t.data() + t.size())
    fail(std::string("expected ") + what_is_expected + ", found '" + printable(t) + "'");
  return v;
}

double TextScanner::next_double(const char* what_is_expected) {
  skip_space();
  {
    const char* const first = text_.data() + pos_;
    const char* const end = text_.data() + text_.size();
    double quick = 0;
    if (first < end && *first != '+') {
      const auto [at, ec] = std::from_chars(first, end, quick);
      if (ec == std::errc() && at > first && (at == end || is_space(*at)) && std::isfinite(quick)) {
        pos_ += static_cast<std::size_t>(at - first);
        return quick;
      }
    }
  }
  std::string_view t = next_token();
  double v = 0;
  const char* b = t.data();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) {
    // Underflow to a denormal/zero is harmless; overflow is not finite.
    if (t.find_first_of("eE") != std::string_view::npos && t.find("e-") == std::string_view::npos &&
        t.find("E-") == std::string_view::npos)
      fail(std::string("non-finite ") + what_is_expected + " '" + printable(t) + "'");
    v = 0.0;
    p = t.data() + t.size();
    ec = std::errc();
  }
  if (ec != std::errc() || p != t.data() + t.size())
    fail(std::string("expected ") + what_is_expected + ", found '" + printable(t) + "'");
  if (!std::isfinite(v)) fail(std::string("non-finite ") + what_is_expected + " '" + printable(t) + "'");
  return v;
}

std::int64_t TextScanner::next_int_in(std::int64_t lo, std::int64_t hi, const char* what_is_expected) {
  std::int64_t v = next_int(what_is_expected);
  if (v < lo || v > hi)
    fail(std::string(what_is_expected) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) +
         ", " + std::to_string(hi) + "]");
  return v;
}

void check_count_fits(std::int64_t count, std::size_t min_bytes_each, std::size_t remaining_bytes,
                      const std::string& path, std::int64_t line, const std::string& what_counted,
                      const std::string& what) {
  if (count < 0)
    throw_bad_input(what, path, line, "negative " + what_counted + " count " + std::to_string(count));
  if (min_bytes_each == 0) min_bytes_each = 1;
  if (static_cast<std::uint64_t>(count) > remaining_bytes / min_bytes_each)
    throw_bad_input(what, path, line,
                    what_counted + " count " + std::to_string(count) + " does not fit in the " +
                        std::to_string(remaining_bytes) + " bytes left in the file (truncated or wrong count)");
}

}  // namespace pam
