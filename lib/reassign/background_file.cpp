#include "reassign/background_file.h"

#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/json_text.h"

namespace pam {

namespace {

const char* const kWhat = "bad background mesh";

class Fnv1a {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 1099511628211ULL;
    }
  }
  template <class T>
  void add(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    add(&n, sizeof n);
    if (!v.empty()) add(v.data(), v.size() * sizeof(T));
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

std::uint64_t mesh_fingerprint(const Mesh& mesh) {
  Fnv1a h;
  h.add(mesh.coords);
  h.add(mesh.node_refs);
  h.add(mesh.corners);
  for (const ElementBlock& b : mesh.blocks) {
    h.add(b.nodes);
    h.add(b.refs);
  }
  return h.value();
}

std::string background_json(const VolumeBackground& background, const Mesh& old_mesh) {
  nlohmann::ordered_json j;
  j["schema"] = "pam.background/1";
  j["nodes"] = old_mesh.node_count();
  j["fingerprint"] = hex(mesh_fingerprint(old_mesh));
  nlohmann::ordered_json tets = nlohmann::ordered_json::array();
  for (const auto& t : background.tets) tets.push_back({t[0], t[1], t[2], t[3]});
  j["tets"] = std::move(tets);
  nlohmann::ordered_json placements = nlohmann::ordered_json::array();
  for (const BarycentricPlacement& p : background.placements)
    placements.push_back({p.node, p.of[0], p.of[1], p.of[2], p.of[3], p.weights[0], p.weights[1], p.weights[2],
                          p.weights[3]});
  j["placements"] = std::move(placements);
  return j.dump() + "\n";
}

VolumeBackground parse_background(const std::string& text, const std::string& path, const Mesh& old_mesh) {
  nlohmann::json j = parse_json_text(text, kWhat, path);
  // A string member, or "" when it is missing or not a string (json::value
  // would throw for a "schema" of false or 0).
  auto text_of = [&](const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
  };
  if (!j.is_object() || text_of("schema") != "pam.background/1")
    throw_bad_input(kWhat, path, 0, "not a \"pam.background/1\" file");
  const Index node_count = static_cast<Index>(old_mesh.node_count());
  if (!j.contains("nodes") || !j["nodes"].is_number_unsigned() || j["nodes"].get<std::size_t>() != old_mesh.node_count() ||
      text_of("fingerprint") != hex(mesh_fingerprint(old_mesh)))
    throw_bad_input(kWhat, path, 0,
                    "it was built for another mesh (node count or fingerprint differ); delete it to rebuild it");
  auto node_in_range = [&](const nlohmann::json& v) {
    if (!v.is_number_integer()) return false;
    const long long n = v.get<long long>();
    return n >= 0 && n < node_count;
  };
  VolumeBackground out;
  try {
    for (const nlohmann::json& t : j.at("tets")) {
      if (!t.is_array() || t.size() != 4) throw_bad_input(kWhat, path, 0, "a tet is not four node indices");
      std::array<Index, 4> tet{};
      for (std::size_t k = 0; k < 4; ++k) {
        if (!node_in_range(t[k])) throw_bad_input(kWhat, path, 0, "a tet names a node out of range");
        tet[k] = t[k].get<Index>();
      }
      out.tets.push_back(tet);
    }
    for (const nlohmann::json& p : j.at("placements")) {
      if (!p.is_array() || p.size() != 9) throw_bad_input(kWhat, path, 0, "a placement is not [node, 4 nodes, 4 weights]");
      BarycentricPlacement b;
      for (std::size_t k = 0; k < 5; ++k)
        if (!node_in_range(p[k])) throw_bad_input(kWhat, path, 0, "a placement names a node out of range");
      b.node = p[0].get<Index>();
      for (std::size_t k = 0; k < 4; ++k) {
        b.of[k] = p[1 + k].get<Index>();
        if (!p[5 + k].is_number()) throw_bad_input(kWhat, path, 0, "a placement weight is not a number");
        b.weights[k] = p[5 + k].get<double>();
      }
      out.placements.push_back(b);
    }
  } catch (const nlohmann::json::exception& e) {
    throw_bad_input(kWhat, path, 0, e.what());
  }
  return out;
}

}  // namespace pam
