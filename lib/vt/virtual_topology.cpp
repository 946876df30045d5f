#include "vt/virtual_topology.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "core/file_bytes.h"
#include "core/json_text.h"

namespace pam {

namespace {

constexpr const char* kWhat = "bad virtual topology";
constexpr const char* kSchema = "pam.vt/1";

int int_field(const nlohmann::json& obj, const char* key, const std::string& where, const std::string& path) {
  auto it = obj.find(key);
  if (it == obj.end()) throw_bad_input(kWhat, path, 0, where + " has no \"" + key + "\"");
  return json_int(*it, kWhat, path, where + "." + key);
}

int dim_field(const nlohmann::json& obj, const std::string& where, const std::string& path) {
  int dim = int_field(obj, "dim", where, path);
  if (dim < 0 || dim > 3) throw_bad_input(kWhat, path, 0, where + ": \"dim\" must be 0, 1, 2 or 3");
  return dim;
}

std::string string_field(const nlohmann::json& obj, const char* key, const std::string& where,
                         const std::string& path) {
  auto it = obj.find(key);
  if (it == obj.end()) return {};
  if (!it->is_string()) throw_bad_input(kWhat, path, 0, where + ": \"" + key + "\" must be a string");
  return it->get<std::string>();
}

std::string ids_text(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

}  // namespace

VirtualTopology parse_virtual_topology(const std::string& text, const std::string& path) {
  const nlohmann::json doc = parse_json_text(text, kWhat, path);
  if (!doc.is_object()) throw_bad_input(kWhat, path, 0, "the file must hold a JSON object");
  auto schema = doc.find("schema");
  if (schema == doc.end() || !schema->is_string() || schema->get<std::string>() != kSchema)
    throw_bad_input(kWhat, path, 0, std::string("\"schema\" must be \"") + kSchema + "\"");

  VirtualTopology vt;
  if (auto it = doc.find("mesh_size"); it != doc.end() && !it->is_null()) {
    if (!it->is_number() || !(it->get<double>() > 0))
      throw_bad_input(kWhat, path, 0, "\"mesh_size\" must be a positive number");
    vt.mesh_size = it->get<double>();
  }
  if (auto it = doc.find("entities"); it != doc.end()) {
    if (!it->is_array()) throw_bad_input(kWhat, path, 0, "\"entities\" must be an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& item = (*it)[i];
      std::string where = "entities[" + std::to_string(i) + "]";
      if (!item.is_object()) throw_bad_input(kWhat, path, 0, where + " must be an object");
      VirtualEntity ve;
      ve.dim = dim_field(item, where, path);
      ve.id = int_field(item, "id", where, path);
      ve.note = string_field(item, "note", where, path);
      bool has_of = item.contains("of"), has_split = item.contains("split_of");
      if (has_of == has_split)
        throw_bad_input(kWhat, path, 0, where + " must have exactly one of \"of\" (a composite) and \"split_of\" (a split)");
      if (has_of) {
        const auto& of = item["of"];
        if (!of.is_array() || of.empty())
          throw_bad_input(kWhat, path, 0, where + ": \"of\" must be a non-empty array of design ids");
        for (std::size_t k = 0; k < of.size(); ++k)
          ve.of.push_back(json_int(of[k], kWhat, path, where + ".of[" + std::to_string(k) + "]"));
      } else {
        ve.split_of = int_field(item, "split_of", where, path);
      }
      vt.entities.push_back(std::move(ve));
    }
  }
  if (auto it = doc.find("suppressed"); it != doc.end()) {
    if (!it->is_array()) throw_bad_input(kWhat, path, 0, "\"suppressed\" must be an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& item = (*it)[i];
      std::string where = "suppressed[" + std::to_string(i) + "]";
      if (!item.is_object()) throw_bad_input(kWhat, path, 0, where + " must be an object");
      SuppressedFeature sf;
      sf.dim = dim_field(item, where, path);
      sf.id = int_field(item, "id", where, path);
      sf.why = string_field(item, "why", where, path);
      if (auto s = item.find("size"); s != item.end() && !s->is_null()) {
        if (!s->is_number()) throw_bad_input(kWhat, path, 0, where + ": \"size\" must be a number");
        sf.size = s->get<double>();
      }
      vt.suppressed.push_back(std::move(sf));
    }
  }
  return vt;
}

VirtualTopology read_virtual_topology(const std::string& path) {
  return parse_virtual_topology(read_file_bytes(path), path);
}

double suppression_mesh_size(const VirtualTopology& vt, double given, const std::string& path) {
  if (given > 0) return given;
  if (vt.has_mesh_size()) return vt.mesh_size;
  if (!vt.suppressed.empty())
    throw_bad_input(kWhat, path, 0,
                    "it suppresses features but gives no \"mesh_size\" to check them against (add one, or pass "
                    "--mesh-size H)");
  return 0;
}

void check_virtual_topology(const VirtualTopology& vt, const DesignModel& design, const std::string& path) {
  std::map<EntityKey, int> member_of;  // design entity -> composite id
  std::set<EntityKey> virtual_ids;
  for (const VirtualEntity& ve : vt.entities) {
    std::string name = (ve.split_of ? "split " : "composite ") + entity_name({ve.dim, ve.id});
    if (!virtual_ids.insert({ve.dim, ve.id}).second)
      throw_bad_input(kWhat, path, 0, entity_name({ve.dim, ve.id}) + " is defined twice");
    if (ve.split_of) {
      if (ve.dim >= 3) throw_bad_input(kWhat, path, 0, name + ": only a vertex, edge or face can split an entity");
      if (!design.has({ve.dim + 1, *ve.split_of}))
        throw_bad_input(kWhat, path, 0,
                        name + " splits " + entity_name({ve.dim + 1, *ve.split_of}) + ", which the design model '" +
                            design.source() + "' does not have");
      continue;
    }
    for (int m : ve.of) {
      if (!design.has({ve.dim, m}))
        throw_bad_input(kWhat, path, 0,
                        name + " names " + entity_name({ve.dim, m}) + ", which the design model '" + design.source() +
                            "' does not have");
      auto [it, inserted] = member_of.emplace(EntityKey{ve.dim, m}, ve.id);
      if (!inserted)
        throw_bad_input(kWhat, path, 0,
                        entity_name({ve.dim, m}) + " belongs to two composites (" + std::to_string(it->second) +
                            " and " + std::to_string(ve.id) + ")");
    }
    if (ve.dim == 0 && ve.of.size() > 1)
      throw_bad_input(kWhat, path, 0, name + ": vertices cannot be composed (of: " + ids_text(ve.of) + ")");
    if (ve.dim == 1) {
      // A composite edge is a chain: each piece shares a vertex with the next.
      for (std::size_t i = 0; i + 1 < ve.of.size(); ++i)
        if (!design.adjacent({1, ve.of[i]}, {1, ve.of[i + 1]}))
          throw_bad_input(kWhat, path, 0,
                          name + ": edges " + std::to_string(ve.of[i]) + " and " + std::to_string(ve.of[i + 1]) +
                              " are not adjacent (a composite edge lists its pieces in chain order)");
    } else if (ve.dim >= 2 && ve.of.size() > 1) {
      // Faces (volumes) must be connected through shared edges (faces).
      std::vector<int> reached{ve.of[0]};
      std::vector<bool> done(ve.of.size(), false);
      done[0] = true;
      for (std::size_t k = 0; k < reached.size(); ++k)
        for (std::size_t j = 0; j < ve.of.size(); ++j)
          if (!done[j] && design.adjacent({ve.dim, reached[k]}, {ve.dim, ve.of[j]})) {
            done[j] = true;
            reached.push_back(ve.of[j]);
          }
      std::vector<int> apart;
      for (std::size_t j = 0; j < ve.of.size(); ++j)
        if (!done[j]) apart.push_back(ve.of[j]);
      if (!apart.empty())
        throw_bad_input(kWhat, path, 0,
                        name + ": " + (apart.size() > 1 ? entity_dim_plural(ve.dim) : entity_dim_name(ve.dim)) + " " +
                            ids_text(apart) +
                            " not adjacent to " + entity_dim_name(ve.dim) + " " + std::to_string(ve.of[0]) +
                            " (members of a composite must be connected)");
    }
  }
  for (const SuppressedFeature& sf : vt.suppressed)
    if (!design.has({sf.dim, sf.id}))
      throw_bad_input(kWhat, path, 0,
                      "suppressed " + entity_name({sf.dim, sf.id}) + " is not in the design model '" +
                          design.source() + "'");
}

std::string virtual_topology_json(const VirtualTopology& vt) {
  nlohmann::ordered_json doc;
  doc["schema"] = kSchema;
  if (vt.has_mesh_size()) doc["mesh_size"] = vt.mesh_size;
  doc["entities"] = nlohmann::ordered_json::array();
  for (const VirtualEntity& ve : vt.entities) {
    nlohmann::ordered_json e;
    e["dim"] = ve.dim;
    e["id"] = ve.id;
    if (ve.split_of)
      e["split_of"] = *ve.split_of;
    else
      e["of"] = ve.of;
    if (!ve.note.empty()) e["note"] = ve.note;
    doc["entities"].push_back(e);
  }
  doc["suppressed"] = nlohmann::ordered_json::array();
  for (const SuppressedFeature& sf : vt.suppressed) {
    nlohmann::ordered_json s;
    s["dim"] = sf.dim;
    s["id"] = sf.id;
    if (!sf.why.empty()) s["why"] = sf.why;
    if (std::isfinite(sf.size)) s["size"] = sf.size;
    doc["suppressed"].push_back(s);
  }
  return doc.dump(2) + "\n";
}

}  // namespace pam
