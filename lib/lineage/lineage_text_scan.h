#pragma once
// A lineage file's text read in one pass, without a JSON tree of its long
// arrays. The top-level object's integer arrays (node_fate, node_source,
// element_source: one entry per node or element, most of the file) are read
// straight into vectors; the members a reader uses besides are parsed as
// JSON texts of their own; every other member (counts, a tool's own data)
// is checked against the JSON grammar and skipped.
//
// Only for text that a whole-document parse would read the same way: the
// scan gives up (nullopt) on anything outside a plain subset of JSON (a
// key that repeats or holds an escape, a string with a byte outside
// printable ASCII, a number of more than 18 digits or an exponent of more
// than two, nesting deeper than 64, a long array holding anything but
// integers, a syntax error), and the caller then parses the whole text,
// which reads it or names what is wrong with it as it always has.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace pam::lineage {

struct ScannedLineage {
  // The members named in `parsed`, each parsed alone, under its key.
  nlohmann::json members = nlohmann::json::object();
  // The long arrays; present when the text has the key.
  std::optional<std::vector<std::int64_t>> node_fate, node_source, element_source;
};

// `parsed`: the keys (other than the three long arrays) whose values are
// wanted as JSON.
std::optional<ScannedLineage> scan_lineage_text(std::string_view text, const std::set<std::string>& parsed);

}  // namespace pam::lineage
