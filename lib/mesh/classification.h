#pragma once
// Node classification on model entities (ARCHITECTURE §2.2): a node lies on
// the lowest-dimensional entity it belongs to. Corners (MEDIT Corners, VTK
// vertices) are model vertices with id = node ref; nodes of edge elements
// with ref r are on model edge r; of triangles/quads with ref r on face r; of
// tets/hexes with ref r in volume r. A 2D mesh has no volumes: its triangles
// and quads are faces and its edge elements the boundary curves.
//
// What the file leaves out is derived, deterministically, and said so:
// - model edges, when the file has no edge elements: the sides of the
//   triangles/quads where faces of different refs meet, where the surface
//   has a border (one element on the side) or branches (three or more), and
//   optionally sharp ridges of one face (MMG's -ar). Each chain between
//   model vertices becomes one model edge, ids 1, 2, ... in the order of the
//   chains' first edge (edges ordered by their sorted node pair);
// - model vertices: nodes where edges of two or more ids meet, where a chain
//   ends or branches, and one node (the lowest index) on each closed edge
//   that has none. With consistent input these are exactly the file's
//   corners; any the file lacks are listed as derived, with ids after the
//   largest corner id, in increasing node order.
// A node that lies on two entities of one dimension with no lower-
// dimensional entity between them (two faces meeting where the file has no
// edge) is inconsistent input: it is classified on the lower id and listed
// in `conflicts`, never silently.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace pam {

struct ClassificationOptions {
  // Sharp ridges of one face become model edges where the normals of two
  // neighbouring surface elements differ by more than this angle (degrees),
  // as MMG's -ar. Only when model edges are derived (the file has no edge
  // elements) and only in 3D. 0 or less: off (the default).
  double ridge_angle_degrees = 0.0;
};

// A node on two entities of dimension `dim` (ids first < second, the two
// lowest) and on nothing of lower dimension.
struct NodeConflict {
  Index node = kNoIndex;
  int dim = 0;
  Ref first = 0;
  Ref second = 0;
  bool operator==(const NodeConflict&) const = default;
};

struct Classification {
  // Per node: the entity's dimension (0..3), or -1 for a node that is in no
  // element and no corner; and the entity's id (0 with -1).
  std::vector<std::int8_t> node_dims;
  std::vector<Ref> node_ids;

  // Model vertices the file does not list, in increasing node order, and
  // their ids (parallel).
  std::vector<Index> derived_corners;
  std::vector<Ref> derived_corner_ids;
  // The derived corners chosen on closed edges (a subset of the above).
  std::vector<Index> loop_corners;

  // True when the file had no edge elements and model edges were derived;
  // derived_edges then holds them (type Edge, refs = model edge ids, nodes
  // in the orientation of the first element beside them).
  bool edges_derived = false;
  ElementBlock derived_edges{ElementType::Edge, {}, {}};

  std::vector<NodeConflict> conflicts;  // increasing node order
};

// Throws BadInput when an element or corner refers to a node out of range.
Classification node_classification(const Mesh& mesh, const ClassificationOptions& options = {});

}  // namespace pam
