#include "reassign/entity_map.h"

#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "core/file_bytes.h"

namespace pam {

namespace {

const char* const kWhat = "bad entity map";

int dim_of_key(const std::string& key, const std::string& path) {
  static const std::array<const char*, 4> names = {"vertices", "edges", "faces", "volumes"};
  for (int d = 0; d < 4; ++d)
    if (key == names[static_cast<std::size_t>(d)] || key == std::to_string(d)) return d;
  throw_bad_input(kWhat, path, 0, "unknown dimension '" + key + "'; expected 0..3 or vertices, edges, faces, volumes");
}

int integer_field(const nlohmann::json& j, const char* name, const std::string& path) {
  if (!j.contains(name) || !j[name].is_number_integer())
    throw_bad_input(kWhat, path, 0, std::string("an entry lacks the integer field '") + name + "'");
  return j[name].get<int>();
}

void insert(EntityMap& map, int dim, int old_id, int new_id) {
  if (dim < 0 || dim > 3) throw_bad_input(kWhat, map.path, 0, "dimension " + std::to_string(dim) + " is not 0..3");
  auto [it, fresh] = map.old_to_new[static_cast<std::size_t>(dim)].emplace(old_id, new_id);
  if (!fresh && it->second != new_id)
    throw_bad_input(kWhat, map.path, 0, entity_name({dim, old_id}) + " is mapped twice");
}

}  // namespace

int EntityMap::to_new(EntityKey old_entity) const {
  if (identity) return old_entity.id;
  const auto& m = old_to_new[static_cast<std::size_t>(old_entity.dim)];
  auto it = m.find(old_entity.id);
  if (it == m.end()) throw_bad_input(kWhat, path, 0, "old " + entity_name(old_entity) + " has no counterpart in the map");
  return it->second;
}

int EntityMap::to_old(EntityKey new_entity) const {
  if (identity) return new_entity.id;
  for (const auto& [o, n] : old_to_new[static_cast<std::size_t>(new_entity.dim)])
    if (n == new_entity.id) return o;
  throw_bad_input(kWhat, path, 0, "no old entity maps to new " + entity_name(new_entity));
}

EntityMap parse_entity_map(const std::string& text, const std::string& path) {
  EntityMap map;
  map.identity = false;
  map.path = path;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw_bad_input(kWhat, path, 0, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw_bad_input(kWhat, path, 0, "the top level is not an object");
  const char* list_key = j.contains("entities") ? "entities" : j.contains("matches") ? "matches" : nullptr;
  if (list_key) {
    if (!j[list_key].is_array()) throw_bad_input(kWhat, path, 0, std::string("'") + list_key + "' is not an array");
    for (const nlohmann::json& e : j[list_key]) {
      if (!e.is_object()) throw_bad_input(kWhat, path, 0, std::string("an entry of '") + list_key + "' is not an object");
      insert(map, integer_field(e, "dim", path), integer_field(e, "old", path), integer_field(e, "new", path));
    }
  } else if (j.contains("old_to_new")) {
    const nlohmann::json& o = j["old_to_new"];
    if (!o.is_object()) throw_bad_input(kWhat, path, 0, "'old_to_new' is not an object");
    for (auto d = o.begin(); d != o.end(); ++d) {
      const int dim = dim_of_key(d.key(), path);
      if (!d->is_object()) throw_bad_input(kWhat, path, 0, "'old_to_new' of '" + d.key() + "' is not an object");
      for (auto e = d->begin(); e != d->end(); ++e) {
        int old_id = 0;
        try {
          std::size_t used = 0;
          old_id = std::stoi(e.key(), &used);
          if (used != e.key().size()) throw std::invalid_argument(e.key());
        } catch (const std::exception&) {
          throw_bad_input(kWhat, path, 0, "'" + e.key() + "' is not an entity id");
        }
        if (!e->is_number_integer()) throw_bad_input(kWhat, path, 0, "the new id of '" + e.key() + "' is not an integer");
        insert(map, dim, old_id, e->get<int>());
      }
    }
  } else {
    throw_bad_input(kWhat, path, 0, "no 'entities' (or 'matches', 'old_to_new') listing old -> new ids");
  }
  return map;
}

EntityMap read_entity_map(const std::string& path) { return parse_entity_map(read_file_bytes(path), path); }

void check_entity_map(const EntityMap& map, const DesignModel& old_model, const DesignModel& new_model) {
  if (map.identity) return;
  for (int dim = 0; dim < 4; ++dim) {
    std::set<int> targets;
    for (const auto& [o, n] : map.old_to_new[static_cast<std::size_t>(dim)]) {
      if (!old_model.has({dim, o}))
        throw_bad_input(kWhat, map.path, 0,
                        "names old " + entity_name({dim, o}) + ", which '" + old_model.source() + "' does not have");
      if (!new_model.has({dim, n}))
        throw_bad_input(kWhat, map.path, 0,
                        "names new " + entity_name({dim, n}) + ", which '" + new_model.source() + "' does not have");
      if (!targets.insert(n).second)
        throw_bad_input(kWhat, map.path, 0, "maps two old entities onto new " + entity_name({dim, n}));
    }
    for (int id : old_model.ids(dim)) map.to_new({dim, id});
  }
}

VirtualTopology virtual_topology_on_old(const VirtualTopology& new_vt, const EntityMap& map) {
  VirtualTopology old = new_vt;
  for (VirtualEntity& e : old.entities) {
    for (int& member : e.of) member = map.to_old({e.dim, member});
    if (e.split_of) e.split_of = map.to_old({e.dim + 1, *e.split_of});
  }
  for (SuppressedFeature& s : old.suppressed) s.id = map.to_old({s.dim, s.id});
  return old;
}

}  // namespace pam
