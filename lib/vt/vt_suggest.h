#pragma once
// A starting mesh model for a design model and a mesh size (vtcopy
// --suggest): faces narrower than the mesh size are merged into composites
// with the neighbours they share their longest boundary with, and the edges
// left meeting at a vertex of valence two between the same faces are chained
// into composite edges (which absorbs most edges shorter than the mesh size).

#include <string>
#include <vector>

#include "model/design_model.h"
#include "vt/virtual_topology.h"

namespace pam {

struct Suggestion {
  VirtualTopology vt;
  // Edges shorter than the mesh size that no composite could take in (a
  // short edge between three or more faces needs a collapse, which virtual
  // topology cannot express).
  std::vector<int> short_edges_left;
};

Suggestion suggest_virtual_topology(const DesignModel& model, double mesh_size);

}  // namespace pam
