#pragma once
// `refine --engine tetgen`: TetGen 1.5's own refinement of an existing tet
// mesh (`-r -q`), as a comparison with and a fallback for refine_tets. The
// mesh goes to TetGen as it is (points, tets with their region refs as tet
// attributes, boundary and interface triangles with their refs as face
// markers, edge elements with their refs as edge markers) and comes back
// with TetGen's Steiner points appended after the input nodes, which TetGen
// keeps in order with -r. TetGen may split boundary faces (its -q does) and
// then projects nothing onto the model: new boundary nodes lie on the
// discrete boundary, exact for polyhedral models only.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "refine/refine_tets.h"

namespace pam::refine {

struct TetgenOptions {
  double radius_edge = 2.0;  // -q B
  double min_dihedral = 0;   // -q B/D when > 0 (TetGen's minimum dihedral bound)
  bool keep_boundary = false;  // -Y: no Steiner points on boundary faces
  // A target edge length per input node (refine's --size H for every node,
  // or a size map), given to TetGen as its point metrics with -m; empty: none.
  std::vector<double> node_size;
  std::string extra_switches;  // appended verbatim (advanced; e.g. "V" for TetGen's own log)
};

// The tet engine's options for `mesh` carried over to TetGen's (refine
// --engine tetgen): radius-edge, and min-dihedral unless slivers are left
// alone (sliver off: 0); a size map becomes the sizes to meet at every node
// (sizes_to_meet, which throws as it does), else a size H the size of every
// node. Swap and insert have no TetGen counterpart.
TetgenOptions tetgen_options(const RefineOptions& tet_options, const Mesh& mesh);

struct TetgenStats {
  std::string switches;  // as passed to tetrahedralize()
  std::int64_t nodes_before = 0, nodes_after = 0;
  std::int64_t inserted = 0;  // TetGen's Steiner points
  std::int64_t tets_before = 0, tets_after = 0;
  std::int64_t triangles_before = 0, triangles_after = 0;
  std::int64_t kept = 0;  // output tets with the node ids of an input tet
  std::int64_t bad_before = 0, bad_after = 0;  // radius-edge over the bound
  double worst_radius_edge_before = 0, worst_radius_edge_after = 0;
  double min_dihedral_before = 0, min_dihedral_after = 0;  // degrees
  std::int64_t inverted_after = 0;  // exact orient3d <= 0
  bool target_met = true;
};

struct TetgenResult {
  Mesh mesh;
  TetgenStats stats;
};

// Throws BadInput for a mesh without tets or with hexes, and when TetGen
// rejects the input (its error code in the message); Internal when TetGen
// reports an internal error.
TetgenResult refine_with_tetgen(const Mesh& mesh, const TetgenOptions& options);

// The refine tool's report ("pam.report/1", engine "tetgen") for a run:
// TetGen's switches, the points it inserted, tets kept, the quality before
// and after, and the volume of each region before and after.
nlohmann::ordered_json tetgen_report(const std::string& input, const std::string& output, int exit_code,
                                     const Mesh& before, const TetgenResult& result, const TetgenOptions& options);

}  // namespace pam::refine
