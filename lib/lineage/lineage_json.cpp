#include "lineage/lineage_json.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <vector>

#include "core/error.h"
#include "core/json_text.h"
#include "lineage/lineage_text_scan.h"

namespace pam::lineage {

namespace {

using Json = nlohmann::ordered_json;

// The per-node and per-element arrays are as long as the mesh: written by
// hand, one integer after another, rather than built as a JSON tree first.
template <class T, class F>
void append_int_array(std::string& out, const std::vector<T>& values, F to_int) {
  out += '[';
  char buf[24];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(to_int(values[i])));
    out.append(buf, r.ptr);
  }
  out += ']';
}

[[noreturn]] void bad(const std::string& path, const std::string& why) {
  throw_bad_input("bad lineage file", path, 0, why);
}

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) bad(path, std::string("no \"") + key + "\"");
  return j.at(key);
}

Index index_in(std::int64_t v, Index lo, Index hi, const std::string& path, const char* what);

Index index_of(const nlohmann::json& j, Index lo, Index hi, const std::string& path, const char* what) {
  if (!j.is_number_integer()) bad(path, std::string(what) + " is not an integer");
  return index_in(j.get<std::int64_t>(), lo, hi, path, what);
}

Index index_in(std::int64_t v, Index lo, Index hi, const std::string& path, const char* what) {
  if (v < lo || v >= hi) bad(path, std::string(what) + " " + std::to_string(v) + " out of range");
  return static_cast<Index>(v);
}

// One of the long arrays: a JSON array of the whole-document parse, or the
// integers the scan read (lineage_text_scan.h).
class IntArray {
 public:
  explicit IntArray(const nlohmann::json& json) : json_(&json) {}
  explicit IntArray(const std::vector<std::int64_t>& ints) : ints_(&ints) {}
  bool is_array() const { return ints_ || json_->is_array(); }
  std::size_t size() const { return ints_ ? ints_->size() : json_->size(); }
  Index index(std::size_t i, Index lo, Index hi, const std::string& path, const char* what) const {
    return ints_ ? index_in((*ints_)[i], lo, hi, path, what) : index_of((*json_)[i], lo, hi, path, what);
  }

 private:
  const nlohmann::json* json_ = nullptr;
  const std::vector<std::int64_t>* ints_ = nullptr;
};

Index count_of(const nlohmann::json& j, const char* key, const std::string& path) {
  const nlohmann::json& v = member(j, key, path);
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > std::numeric_limits<Index>::max())
    bad(path, std::string("\"") + key + "\" is not a count");
  return static_cast<Index>(v.get<std::int64_t>());
}

}  // namespace

std::string lineage_json_text(const Lineage& l, const char* tool_data_key, const Json* tool_data) {
  if (tool_data_key && tool_data) return lineage_json_text(l, std::string(tool_data_key), tool_data->dump());
  return lineage_json_text(l, std::string(), std::string());
}

std::string lineage_json_text(const Lineage& l, const std::string& tool_data_key, const std::string& tool_data_text) {
  const LineageCounts c = counts(l);
  Json head;
  head["schema"] = "pam.lineage/1";
  head["stages"] = l.stages;
  head["input"] = {{"nodes", l.input_nodes}, {"elements", l.input_elements}};
  head["output"] = {{"nodes", l.output_nodes()}, {"elements", l.output_elements()}};
  Json nodes;
  for (int k = 0; k < kNodeFateCount; ++k) nodes[node_fate_name(static_cast<NodeFate>(k))] = c.nodes[k];
  head["counts"] = {{"nodes", nodes},
                    {"elements", {{"kept", c.elements_kept}, {"created", c.elements_created}, {"removed", c.elements_removed}}}};
  head["node_fates"] = {"kept", "moved", "inserted"};
  std::string out = head.dump();
  out.pop_back();  // the closing brace: the long arrays follow
  out += ",\"node_fate\":";
  append_int_array(out, l.node_fate, [](NodeFate f) { return static_cast<int>(f); });
  out += ",\"node_source\":";
  append_int_array(out, l.node_source, [](Index n) { return n; });
  Json inserted = Json::array();
  for (const InsertedNode& n : l.inserted)
    inserted.push_back({{"node", n.node},
                        {"element", n.element},
                        {"from", n.from},
                        {"weights", n.weights},
                        {"kind", insertion_kind_name(n.kind)},
                        {"entity", n.entity},
                        {"projected", n.projected}});
  out += ",\"inserted\":" + inserted.dump();
  // One record per node a coarsening removed (a hundred thousand at 1M
  // tets), written by hand as the arrays are: the text the JSON tree's dump
  // gives (the fate names need no escaping).
  out += ",\"removed_nodes\":[";
  char buf[24];
  for (std::size_t i = 0; i < l.removed_nodes.size(); ++i) {
    const RemovedNode& r = l.removed_nodes[i];
    if (i) out += ',';
    out += "{\"node\":";
    out.append(buf, std::to_chars(buf, buf + sizeof buf, static_cast<long long>(r.node)).ptr);
    out += ",\"fate\":\"";
    out += node_fate_name(r.fate);
    out += "\",\"into\":";
    out.append(buf, std::to_chars(buf, buf + sizeof buf, static_cast<long long>(r.into)).ptr);
    out += '}';
  }
  out += ']';
  out += ",\"element_source\":";
  append_int_array(out, l.element_source, [](Index e) { return e; });
  if (!tool_data_key.empty()) {
    out += ",\"";
    out += tool_data_key;
    out += "\":";
    out += tool_data_text;
  }
  out += "}\n";
  return out;
}

namespace {

// The lineage in `j` (its members other than the long arrays) and `ints`
// (the long array under a key, or BadInput "no" it), checked in one order
// whichever way the text was read.
template <class Ints>
Lineage lineage_from(const nlohmann::json& j, Ints&& ints, const std::string& path) {
  const nlohmann::json& schema = member(j, "schema", path);
  if (!schema.is_string() || schema.get<std::string>() != "pam.lineage/1")
    bad(path, "not a pam.lineage/1 file (\"schema\" is " + schema.dump(-1, ' ', true) + ")");
  Lineage l;
  const nlohmann::json& stages = member(j, "stages", path);
  if (!stages.is_array()) bad(path, "\"stages\" is not a list");
  for (const auto& s : stages) {
    if (!s.is_string()) bad(path, "a stage is not a name");
    l.stages.push_back(s.get<std::string>());
  }
  const nlohmann::json& input = member(j, "input", path);
  const nlohmann::json& output = member(j, "output", path);
  l.input_nodes = count_of(input, "nodes", path);
  l.input_elements = count_of(input, "elements", path);
  const Index output_nodes = count_of(output, "nodes", path);
  const Index output_elements = count_of(output, "elements", path);

  const IntArray fates = ints("node_fate");
  const IntArray sources = ints("node_source");
  if (!fates.is_array() || fates.size() != static_cast<std::size_t>(output_nodes))
    bad(path, "\"node_fate\" does not have one entry per output node");
  if (!sources.is_array() || sources.size() != static_cast<std::size_t>(output_nodes))
    bad(path, "\"node_source\" does not have one entry per output node");
  for (std::size_t n = 0; n < fates.size(); ++n) {
    const NodeFate f = static_cast<NodeFate>(fates.index(n, 0, 3, path, "a node fate"));
    l.node_fate.push_back(f);
    l.node_source.push_back(f == NodeFate::Inserted ? sources.index(n, -1, 0, path, "an inserted node's source")
                                                    : sources.index(n, 0, l.input_nodes, path, "a node source"));
  }
  const nlohmann::json& inserted = member(j, "inserted", path);
  if (!inserted.is_array()) bad(path, "\"inserted\" is not a list");
  for (const auto& r : inserted) {
    InsertedNode n;
    n.node = index_of(member(r, "node", path), 0, output_nodes, path, "an inserted node");
    n.element = index_of(member(r, "element", path), -1, l.input_elements, path, "an inserted node's element");
    const nlohmann::json& from = member(r, "from", path);
    const nlohmann::json& weights = member(r, "weights", path);
    if (!from.is_array() || !weights.is_array() || from.size() != weights.size() || from.empty())
      bad(path, "inserted node " + std::to_string(n.node) + ": \"from\" and \"weights\" are not lists of one length");
    for (std::size_t k = 0; k < from.size(); ++k) {
      n.from.push_back(index_of(from[k], 0, l.input_nodes, path, "an inserted node's input node"));
      if (!weights[k].is_number() || !std::isfinite(weights[k].get<double>()))
        bad(path, "inserted node " + std::to_string(n.node) + " has a weight that is not a number");
      n.weights.push_back(weights[k].get<double>());
    }
    const nlohmann::json& kind = member(r, "kind", path);
    bool known = false;
    for (InsertionKind k : {InsertionKind::Interior, InsertionKind::BoundaryFace, InsertionKind::BoundaryEdge})
      if (kind.is_string() && kind.get<std::string>() == insertion_kind_name(k)) {
        n.kind = k;
        known = true;
      }
    if (!known) bad(path, "inserted node " + std::to_string(n.node) + " has an unknown kind");
    n.entity = index_of(member(r, "entity", path), std::numeric_limits<Ref>::min(), std::numeric_limits<Ref>::max(),
                        path, "an entity");
    const nlohmann::json& projected = member(r, "projected", path);
    if (!projected.is_boolean()) bad(path, "\"projected\" is not true or false");
    n.projected = projected.get<bool>();
    l.inserted.push_back(std::move(n));
  }
  const nlohmann::json& removed = member(j, "removed_nodes", path);
  if (!removed.is_array()) bad(path, "\"removed_nodes\" is not a list");
  for (const auto& r : removed) {
    RemovedNode n;
    n.node = index_of(member(r, "node", path), 0, l.input_nodes, path, "a removed node");
    const nlohmann::json& fate = member(r, "fate", path);
    const std::optional<NodeFate> f = fate.is_string() ? node_fate_from_name(fate.get<std::string>()) : std::nullopt;
    if (!f || (*f != NodeFate::Merged && *f != NodeFate::Deleted))
      bad(path, "removed node " + std::to_string(n.node) + " is neither merged nor deleted");
    n.fate = *f;
    n.into = index_of(member(r, "into", path), -1, output_nodes, path, "a merged node's target");
    l.removed_nodes.push_back(n);
  }
  const IntArray elements = ints("element_source");
  if (!elements.is_array() || elements.size() != static_cast<std::size_t>(output_elements))
    bad(path, "\"element_source\" does not have one entry per output element");
  for (std::size_t e = 0; e < elements.size(); ++e)
    l.element_source.push_back(elements.index(e, -1, l.input_elements, path, "an element source"));
  if (const std::string why = inconsistency(l); !why.empty()) bad(path, why);
  return l;
}

}  // namespace

Lineage lineage_from_json_text(const std::string& text, const std::string& path) {
  // Most of a lineage file is its long arrays: scanned straight into
  // integers when the text is plain JSON, as every tool writes it (at 1M
  // tets the tree of a whole-document parse took most of a read); any
  // other text is parsed whole, which reads it or says what is wrong.
  static const std::set<std::string> used = {"schema", "stages", "input", "output", "inserted", "removed_nodes"};
  if (std::optional<ScannedLineage> scanned = scan_lineage_text(text, used)) {
    const ScannedLineage& sl = *scanned;
    return lineage_from(
        sl.members,
        [&](const char* key) {
          const std::optional<std::vector<std::int64_t>>& v = std::string(key) == "node_fate"     ? sl.node_fate
                                                              : std::string(key) == "node_source" ? sl.node_source
                                                                                                  : sl.element_source;
          if (!v) bad(path, std::string("no \"") + key + "\"");
          return IntArray(*v);
        },
        path);
  }
  const nlohmann::json j = parse_json_text(text, "bad lineage file", path);
  return lineage_from(j, [&](const char* key) { return IntArray(member(j, key, path)); }, path);
}

}  // namespace pam::lineage
