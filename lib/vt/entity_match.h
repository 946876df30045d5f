#pragma once
// Correspondence of design entities between an old and a new design model
// (issue 3, vtcopy step 1; paper §3): ids first, verified by incidences;
// where ids differ, an isomorphism of the two entity graphs (vertices, edges,
// faces, volumes and their bounding relations) guided by geometric hints.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "model/design_model.h"

namespace pam {

enum class MatchHow {
  Id,        // same id, and every incidence agrees under the id map
  Graph,     // the only candidate the graph structure leaves
  Geometry,  // several structurally equal candidates; the nearest in relative position and size
  Tie,       // structurally and geometrically equal candidates (a symmetry); the lowest new id
  Nearest,   // connectivity differs: paired by geometry only, to name what differs
};
// "id", "graph", "geometry", "tie", "nearest".
const char* match_how_name(MatchHow how);

struct EntityMatch {
  EntityKey old_entity;
  int new_id = 0;
  MatchHow how = MatchHow::Id;
};

struct EntityCorrespondence {
  // True when the map is a bijection in every dimension that preserves every
  // incidence (the paper's requirement for copying the mesh).
  bool complete = false;
  bool by_ids = false;                      // the identity map was verified
  std::vector<EntityMatch> matches;         // sorted by old (dim, id)
  std::vector<EntityKey> new_entities;      // new entities nothing old maps to
  std::vector<EntityKey> missing_entities;  // old entities with no new counterpart
  std::vector<std::string> differences;     // incidences that disagree, phrased for the user
  std::array<std::map<int, int>, 4> old_to_new;
};

// Matches old_model's entities to new_model's. Never throws for models that
// differ; `complete` says whether they have the same connectivity.
EntityCorrespondence match_entities(const DesignModel& old_model, const DesignModel& new_model);

}  // namespace pam
