#pragma once
// From a mesh's node classification (lib/mesh/classification.h) to the
// mesh-model entity each node moves on (model_constraints.h), with the two
// repairs that keep smoothing from wrecking a mesh whose file says less than
// it should:
// - a node on the boundary or on an interface of the top-dimensional
//   elements that the classification puts inside a volume (or, for a 2D or
//   surface mesh, inside a face) has no boundary element to say where it
//   belongs: it is pinned rather than let loose across the boundary;
// - model edges and vertices the classification derived (the file had no
//   edge elements, or lacked corners) carry ids of its own: a node of a
//   derived edge is matched to the nearest model edge, a derived vertex is
//   pinned.
// Nodes on two entities at once (classification conflicts) are pinned.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/classification.h"
#include "mesh/mesh.h"
#include "vt/mesh_model.h"

namespace pam::smooth {

struct NodeEntities {
  std::vector<EntityKey> entities;   // #nodes; dim -1: pinned
  std::size_t pinned_boundary = 0;   // boundary/interface nodes classified in the interior
  std::size_t pinned_conflicts = 0;  // nodes of classification conflicts
  std::size_t matched_derived = 0;   // nodes of derived edges matched to the nearest model edge
};

// Flags (one per node) of the nodes on the sides of the top-dimensional
// elements that lie on the mesh's boundary (one element), between elements
// of different refs, or that three or more elements share. It needs the
// mesh only: smooth finds them while the model loads. On up to `threads`
// threads; the flags do not depend on how many.
std::vector<std::uint8_t> boundary_nodes(const Mesh& mesh, int threads = 1);

// on_boundary: boundary_nodes(mesh).
NodeEntities node_entities(const Mesh& mesh, const Classification& classification, const MeshModel& model,
                           const std::vector<std::uint8_t>& on_boundary);
NodeEntities node_entities(const Mesh& mesh, const Classification& classification, const MeshModel& model);

}  // namespace pam::smooth
