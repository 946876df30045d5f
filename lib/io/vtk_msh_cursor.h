#pragma once
// A cursor over a file that mixes text and raw binary blocks, as VTK legacy
// BINARY (text keywords, big-endian arrays) and MSH binary (text section
// names, native-order arrays) do. TextScanner cannot switch to raw bytes, so
// the VTK and MSH readers share this one. It tracks the line number through
// binary blocks too (counting their newline bytes when a line number is next
// needed), so an error after a block still names the line a text editor
// shows. Every failure throws
// pam::Error(BadInput) naming the file and line.

#include <cstdint>
#include <string>
#include <string_view>

namespace pam {

class MixedCursor {
 public:
  MixedCursor(std::string_view bytes, std::string path);

  bool at_end();                  // after skipping whitespace
  std::string_view next_token();  // throws at end of input
  std::string_view peek_token();  // does not consume
  // The rest of the current line (without '\n' or '\r'), consumed with its newline.
  std::string_view rest_of_line();

  std::int64_t next_int(const char* what_is_expected);
  std::int64_t next_int_in(std::int64_t lo, std::int64_t hi, const char* what_is_expected);
  // A finite double; NaN and Inf are rejected.
  double next_finite(const char* what_is_expected);
  // Any double, NaN and Inf included (data arrays may hold them).
  double next_number(const char* what_is_expected);

  // The next `n` raw bytes; throws "truncated" when fewer remain. A C string
  // for the name: binary MSH reads every value through here, and building a
  // std::string per value was a large part of loading a binary model
  // (docs/pipeline.md).
  const char* take_bytes(std::size_t n, const char* what_is_read);
  // Consumes one line ending ("\n" or "\r\n") if the cursor is at one: a
  // binary block starts right after the newline that ends its keyword line.
  void skip_line_ending();

  std::size_t offset() const { return pos_; }
  std::size_t remaining_bytes() const { return bytes_.size() - pos_; }
  std::int64_t line() const {
    sync_lines();
    return line_;
  }
  const std::string& path() const { return path_; }
  std::string_view bytes() const { return bytes_; }
  // Moves to `offset` (forward only), counting the lines skipped.
  void skip_to(std::size_t offset);

  [[noreturn]] void fail(const std::string& why) const;
  [[noreturn]] void fail_at_line(std::int64_t line, const std::string& why) const;

 private:
  void skip_space();
  // Counts the newlines of the binary bytes taken since the last count.
  void sync_lines() const;
  std::string_view bytes_;
  std::string path_;
  std::size_t pos_ = 0;
  // line_ is the line at byte counted_; take_bytes leaves the newlines of a
  // binary block uncounted until a line number is needed or text resumes
  // (counting them value by value cost a measurable part of the load, as
  // above).
  mutable std::int64_t line_ = 1;
  mutable std::size_t counted_ = 0;
};

// A token shown in an error message: at most 40 printable characters.
std::string printable_token(std::string_view token);

}  // namespace pam
