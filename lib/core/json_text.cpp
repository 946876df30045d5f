#include "core/json_text.h"

#include <algorithm>
#include <cstdint>

#include "core/error.h"

namespace pam {

namespace {

std::int64_t line_of_byte(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n');
}

// nlohmann's messages start with "[json.exception.<kind>.<id>] ".
std::string without_prefix(const std::string& why) {
  const std::size_t end = why.find("] ");
  return why.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? why.substr(end + 2) : why;
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& what, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Its message reads "parse error at line L, column C: syntax error ...".
    const std::string why = e.what();
    const std::size_t syntax = why.find("syntax error");
    throw_bad_input(what, path, line_of_byte(text, e.byte > 0 ? e.byte - 1 : 0),
                    "not JSON (" + (syntax == std::string::npos ? without_prefix(why) : why.substr(syntax)) + ")");
  } catch (const nlohmann::json::exception& e) {
    throw_bad_input(what, path, 0, "not JSON (" + without_prefix(e.what()) + ")");
  }
}

}  // namespace pam
