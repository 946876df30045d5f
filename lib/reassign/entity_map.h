#pragma once
// The entity map reassign reads (ARCHITECTURE §2.5): old design entity id ->
// new design entity id, per dimension, as `vtcopy` writes it in *.map.json.
// Without a map the ids are the identity (the CAD kept its tags).
//
// Layouts read (the first one present wins):
//   {"entities": [{"dim": 1, "old": 3, "new": 5, ...}, ...]}   (also "matches")
//   {"old_to_new": {"0": {"3": 5}, "1": {...}, ...}}           (dims as "0".."3"
//                  or "vertices", "edges", "faces", "volumes")
// Other keys (schema, how each entity matched, the check results) are ignored.

#include <array>
#include <map>
#include <string>

#include "model/design_model.h"
#include "vt/virtual_topology.h"

namespace pam {

struct EntityMap {
  bool identity = true;                      // no map file: every id maps to itself
  std::array<std::map<int, int>, 4> old_to_new;  // design ids, used when !identity
  std::string path;                          // the file, for messages

  // New design id of an old design entity; throws BadInput naming the map
  // when the entity has no counterpart.
  int to_new(EntityKey old_entity) const;
  // Old design id of a new design entity; throws BadInput when none maps to it.
  int to_old(EntityKey new_entity) const;
};

EntityMap parse_entity_map(const std::string& text, const std::string& path);
EntityMap read_entity_map(const std::string& path);

// Throws BadInput naming the map when it lists an old entity the old model
// lacks, a new entity the new model lacks, two old entities onto one new one,
// or leaves an old entity without a counterpart.
void check_entity_map(const EntityMap& map, const DesignModel& old_model, const DesignModel& new_model);

// The old design model's virtual topology, given the new one: every member
// id taken back through the map. Virtual ids are mesh-model ids and stay.
VirtualTopology virtual_topology_on_old(const VirtualTopology& new_vt, const EntityMap& map);

}  // namespace pam
