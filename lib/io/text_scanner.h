#pragma once
// A whitespace tokenizer over an in-memory text buffer that knows the line it
// is on, for fast and safe ASCII readers (std::from_chars, no streams).
// Every failure throws pam::Error(BadInput) naming the file and line.

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace pam {

class TextScanner {
 public:
  TextScanner(std::string_view text, std::string path, std::string what = "cannot read mesh");

  // Skips whitespace and, when comment_char != 0, comments to end of line.
  void set_comment_char(char c) { comment_ = c; }

  bool at_end();                  // after skipping whitespace/comments
  std::string_view next_token();  // throws at end of input ("unexpected end of file")
  std::string_view peek_token();  // does not consume
  // The rest of the current line (not including '\n'), consumed with the newline.
  std::string_view rest_of_line();
  void skip_line();

  std::int64_t next_int(const char* what_is_expected = "an integer");
  // A finite double; NaN or Inf is rejected with "non-finite coordinate".
  double next_double(const char* what_is_expected = "a number");
  // An integer in [lo, hi].
  std::int64_t next_int_in(std::int64_t lo, std::int64_t hi, const char* what_is_expected);

  std::int64_t line() const { return line_; }
  std::size_t offset() const { return pos_; }
  std::size_t remaining_bytes() const { return text_.size() - pos_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& why) const;

 private:
  void skip_space();
  std::string_view text_;
  std::string path_;
  std::string what_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 1;
  char comment_ = 0;
};

// Before allocating `count` items of at least `min_bytes_each` bytes that
// must come from the rest of the input, checks that they can fit: a 10^12
// count in a 1 kB file is rejected before any allocation.
void check_count_fits(std::int64_t count, std::size_t min_bytes_each, std::size_t remaining_bytes,
                      const std::string& path, std::int64_t line, const std::string& what_counted,
                      const std::string& what = "cannot read mesh");

}  // namespace pam
