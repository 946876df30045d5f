#pragma once
// Parsing the JSON files the tools exchange (.vt.json, .map.json, background
// files) with one rule for what is not JSON: a syntax error (with its line)
// or a number no double can hold (1e400) is bad input naming the file, never
// an internal error.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace pam {

// Throws pam::Error (BadInput): "<what> '<path>':<line>: not JSON (...)".
nlohmann::json parse_json_text(const std::string& text, const std::string& what, const std::string& path);

// An id (or any int) read from a JSON file: an integer number within
// std::int32_t, the type ids and indices have. Anything else (2^40, which a
// cast would wrap to 0; 1.5; 1e308; false; a string) throws pam::Error
// (BadInput): "<what> '<path>': <key> must be an integer from -2147483648
// to 2147483647, not 1e+308". `key` says where in the file the value is
// ("entities[2].id", "old_to_new.faces.7").
std::int32_t json_int(const nlohmann::json& value, const std::string& what, const std::string& path,
                      const std::string& key);

}  // namespace pam
