#pragma once
// Private to lib/model: the trees and walk adjacency of each design entity,
// shared by projection (entity_projection.cpp), which builds them on first
// use, and the compiled model (compiled_model.cpp), which stores them and
// hands them back built.

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "model/closest_point_tree.h"

namespace pam {

// Each built once, on first use, by whichever thread needs it first.
struct EdgeTree {
  std::once_flag built;
  ClosestPointTree tree;  // over the polyline's segments
};
struct FaceTree {
  std::once_flag built, walkable;
  ClosestPointTree tree;  // over the face's triangles
  MappedArray<std::array<Index, 3>> neighbours;  // for walks; built on the first one
};

// Projection is a const operation that may run on several threads at once
// (smoothing's coloured sweeps, node_colouring.h). The cache has a slot for
// every entity from the start, so finding a slot only reads; each slot's
// tree is built under its own once-flag. Threads needing different entities
// build their trees at the same time, and a built tree costs a projection
// no lock (one mutex for the whole cache had every projection take it).
struct ProjectionCache {
  std::map<int, std::unique_ptr<EdgeTree>> edges;
  std::map<int, std::unique_ptr<FaceTree>> faces;
};

// The slots of `impl`'s entities, each built now (the edge's tree; the
// face's tree and its walk adjacency) unless it was already.
const EdgeTree& built_edge_tree(const DesignModel::Impl& impl, int edge);
const FaceTree& built_face_tree(const DesignModel::Impl& impl, int face);

}  // namespace pam
