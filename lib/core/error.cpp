#include "core/error.h"

namespace pam {

std::string format_error(const std::string& what, const std::string& path, std::int64_t line,
                         const std::string& why) {
  std::string s = what;
  if (!path.empty()) {
    s += " '" + path + "'";
    if (line > 0) s += ":" + std::to_string(line);
  }
  if (!why.empty()) s += ": " + why;
  return s;
}

std::string printable(std::string_view text, std::size_t at_most) {
  std::string s;
  for (char c : text.substr(0, at_most)) s += (c >= 32 && c < 127) ? c : '?';
  if (text.size() > at_most) s += "...";
  return s;
}

Error::Error(ErrorKind kind, std::string what, std::string path, std::int64_t line, std::string why)
    : std::runtime_error(format_error(what, path, line, why)),
      kind_(kind),
      path_(std::move(path)),
      line_(line),
      why_(std::move(why)) {}

void throw_bad_input(const std::string& what, const std::string& path, std::int64_t line,
                     const std::string& why) {
  throw Error(ErrorKind::BadInput, what, path, line, why);
}

void throw_io(const std::string& what, const std::string& path, const std::string& why) {
  throw Error(ErrorKind::Io, what, path, 0, why);
}

void throw_internal(const std::string& why) {
  throw Error(ErrorKind::Internal, "internal error", "", 0, why);
}

}  // namespace pam
