#pragma once
// Errors the library reports to its callers. The library never prints and
// never exits: it throws pam::Error, and a tool's main turns it into one line
// on stderr and an exit code (ARCHITECTURE §4).

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pam {

enum class ErrorKind {
  BadInput,  // malformed, inconsistent or unreadable input: exit 3
  Io,        // cannot open, read or write a file: exit 3
  Internal,  // a bug: exit 4
};

class Error : public std::runtime_error {
 public:
  // what:  what was being done ("cannot read mesh", "bad vt file")
  // path:  the file concerned, or empty
  // where: a line number (>0), or 0 when unknown/not applicable
  // why:   the reason, phrased for the user
  Error(ErrorKind kind, std::string what, std::string path, std::int64_t line, std::string why);

  ErrorKind kind() const { return kind_; }
  const std::string& path() const { return path_; }
  std::int64_t line() const { return line_; }
  const std::string& why() const { return why_; }

 private:
  ErrorKind kind_;
  std::string path_;
  std::int64_t line_;
  std::string why_;
};

// "<what> '<path>':<line>: <why>" with the parts that are known.
std::string format_error(const std::string& what, const std::string& path, std::int64_t line,
                         const std::string& why);

// Text from a file as an error message shows it: at most `at_most` bytes,
// each byte outside printable ASCII (a control byte, a terminal escape, a
// newline, NUL, a byte of a multi-byte character) as '?', and "..." when
// cut. Every message that quotes a file's bytes goes through it, so an
// error stays one line and writes nothing but text to the terminal.
std::string printable(std::string_view text, std::size_t at_most = 40);

[[noreturn]] void throw_bad_input(const std::string& what, const std::string& path,
                                  std::int64_t line, const std::string& why);
[[noreturn]] void throw_io(const std::string& what, const std::string& path, const std::string& why);
[[noreturn]] void throw_internal(const std::string& why);

}  // namespace pam
