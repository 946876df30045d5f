#pragma once
// Parsing the JSON files the tools exchange (.vt.json, .map.json, background
// files) with one rule for what is not JSON: a syntax error (with its line)
// or a number no double can hold (1e400) is bad input naming the file, never
// an internal error.

#include <nlohmann/json.hpp>
#include <string>

namespace pam {

// Throws pam::Error (BadInput): "<what> '<path>':<line>: not JSON (...)".
nlohmann::json parse_json_text(const std::string& text, const std::string& what, const std::string& path);

}  // namespace pam
