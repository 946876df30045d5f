#include "reassign/design_id_map.h"

#include <set>

#include "core/error.h"

namespace pam {

namespace {

const char* const kWhat = "bad entity map";

}  // namespace

int DesignIdMap::to_new(EntityKey old_entity) const {
  if (identity) return old_entity.id;
  const auto& m = old_to_new[static_cast<std::size_t>(old_entity.dim)];
  auto it = m.find(old_entity.id);
  if (it == m.end()) throw_bad_input(kWhat, path, 0, "old " + entity_name(old_entity) + " has no counterpart in the map");
  return it->second;
}

int DesignIdMap::to_old(EntityKey new_entity) const {
  if (identity) return new_entity.id;
  for (const auto& [o, n] : old_to_new[static_cast<std::size_t>(new_entity.dim)])
    if (n == new_entity.id) return o;
  throw_bad_input(kWhat, path, 0, "no old entity maps to new " + entity_name(new_entity));
}

DesignIdMap DesignIdMap::from_entity_map(const EntityMap& map, const std::string& path) {
  if (!map.complete)
    throw_bad_input(kWhat, path, 0,
                    "the models' connectivity differs (the map is not complete); reassign needs the same entities "
                    "and incidences in both models");
  DesignIdMap out;
  out.identity = false;
  out.path = path;
  out.old_to_new = map.old_to_new;
  return out;
}

void check_design_id_map(const DesignIdMap& map, const DesignModel& old_model, const DesignModel& new_model) {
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
  }
  for (int dim = 0; dim < 4; ++dim)
    for (int id : old_model.ids(dim)) map.to_new({dim, id});
}

VirtualTopology virtual_topology_on_old(const VirtualTopology& new_vt, const DesignIdMap& map) {
  VirtualTopology old = new_vt;
  for (VirtualEntity& e : old.entities) {
    for (int& member : e.of) member = map.to_old({e.dim, member});
    if (e.split_of) e.split_of = map.to_old({e.dim + 1, *e.split_of});
  }
  for (SuppressedFeature& s : old.suppressed) s.id = map.to_old({s.dim, s.id});
  return old;
}

}  // namespace pam
