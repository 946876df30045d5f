#pragma once
// Old design id -> new design id, per dimension, as reassign uses it: the
// identity when no map is given (the CAD kept its tags), else the
// `old_to_new` of vtcopy's entity map (vt/entity_map.h, ARCHITECTURE §2.5).

#include <array>
#include <map>
#include <string>

#include "model/design_model.h"
#include "vt/entity_map.h"
#include "vt/virtual_topology.h"

namespace pam {

struct DesignIdMap {
  bool identity = true;                          // every id maps to itself
  std::array<std::map<int, int>, 4> old_to_new;  // used when !identity
  std::string path;                              // the map file, for messages

  // Throws BadInput naming `path` when the map says the connectivity changed
  // (reassign copies a mesh only between models of the same connectivity).
  static DesignIdMap from_entity_map(const EntityMap& map, const std::string& path);

  // New design id of an old design entity; throws BadInput naming the map
  // when the entity has no counterpart.
  int to_new(EntityKey old_entity) const;
  // Old design id of a new design entity; throws BadInput when none maps to it.
  int to_old(EntityKey new_entity) const;
};

// Throws BadInput naming the map when it lists an old entity the old model
// lacks, a new entity the new model lacks, two old entities onto one new one,
// or leaves an old entity without a counterpart.
void check_design_id_map(const DesignIdMap& map, const DesignModel& old_model, const DesignModel& new_model);

// The old design model's virtual topology, given the new one: every member
// id taken back through the map. Virtual ids are mesh-model ids and stay.
VirtualTopology virtual_topology_on_old(const VirtualTopology& new_vt, const DesignIdMap& map);

}  // namespace pam
