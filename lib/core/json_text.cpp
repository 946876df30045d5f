#include "core/json_text.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "core/error.h"

namespace pam {

namespace {

// How much of a JSON error or key a message quotes.
constexpr std::size_t kQuoted = 200;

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
    // It quotes the bytes last read, which may be anything.
    throw_bad_input(what, path, line_of_byte(text, e.byte > 0 ? e.byte - 1 : 0),
                    "not JSON (" +
                        printable(syntax == std::string::npos ? without_prefix(why) : why.substr(syntax), kQuoted) + ")");
  } catch (const nlohmann::json::exception& e) {
    throw_bad_input(what, path, 0, "not JSON (" + printable(without_prefix(e.what()), kQuoted) + ")");
  }
}

std::int32_t json_int(const nlohmann::json& value, const std::string& what, const std::string& path,
                      const std::string& key) {
  constexpr auto lo = std::numeric_limits<std::int32_t>::min(), hi = std::numeric_limits<std::int32_t>::max();
  if (value.is_number_integer()) {  // int64 or uint64, as nlohmann stored it
    if (value.is_number_unsigned() ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)
                                   : value.get<std::int64_t>() >= lo && value.get<std::int64_t>() <= hi)
      return static_cast<std::int32_t>(value.get<std::int64_t>());
  }
  // A number, a boolean or null as JSON prints it (1e+308, false); a
  // string, an array or an object by its kind.
  const std::string found = value.is_primitive() && !value.is_string() ? value.dump()
                            : value.is_string()                        ? "a string"
                            : value.is_array()                         ? "an array"
                                                                       : "an object";
  throw_bad_input(what, path, 0,
                  printable(key, kQuoted) + " must be an integer from " + std::to_string(lo) + " to " +
                      std::to_string(hi) + ", not " + found);
}

}  // namespace pam
