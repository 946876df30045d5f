#pragma once
// Sweepable parts found from the mesh (paper §5.2.1): the hexes of one
// volume of the mesh model (a design volume, or a virtual one of the
// .vt.json, by hex ref) form a one-to-one sweep when one of the three
// directions of each hex can be chosen so that the choice agrees across
// every face the part's hexes share (a face across the sweep in one hex is
// across it in the other; a face along it holds the same sweep edges in
// both), the sweep edges can be oriented alike, and they make columns of
// nodes of one length, every one from a node of the source face to one of
// the target face. The layers are then the part's hexes between two levels
// of the columns, the linking faces the part's boundary faces along the
// sweep. A part whose inner sheet turns (no direction agrees everywhere:
// the cube-in-a-cube mesh) is refused with the hex where it turns.
//
// A box has a sweep along each of its three directions; the one whose
// layers are furthest from cubes (layer thickness against the source
// face's edge length) is taken: the direction a parameter change
// stretched or pressed.

#include <array>
#include <string>
#include <vector>

#include "hex/hex_mesh.h"

namespace pam::hex {

struct SweepPart {
  Ref volume = 0;
  bool sweep = false;
  std::string reason;  // why the part is not a sweep, when it is not
  std::vector<Index> hexes;  // the part's hexes, increasing
  int layers = 0;
  // Per hex of the mesh: its sweep direction (kHexEdges) and layer (0 at
  // the source), -1 outside the part.
  std::vector<int> hex_direction, hex_layer;
  // Per column: its nodes from the source (level 0) to the target (level
  // `layers`); columns by their source node, increasing.
  std::vector<std::vector<Index>> columns;
  // Per column, per layer: a hex of the part holding that column's edge.
  std::vector<std::vector<Index>> column_hexes;
  // Per node of the mesh: its column and level, -1 off the part.
  std::vector<int> node_column, node_level;
  // The model faces (quad refs) of the source, target and linking faces,
  // and the volumes (hex refs) of the hexes outside the part sharing a face
  // with each; increasing.
  std::vector<Ref> source_faces, target_faces, linking_faces;
  std::vector<Ref> source_neighbours, target_neighbours, linking_neighbours;
  // The node distribution along the sweep: per level, the mean over the
  // columns of the arc length from the source as a fraction of the
  // column's length (0 ... 1).
  std::vector<double> distribution;
  // The source face's quads (the first layer's faces toward the source).
  std::vector<std::array<Index, 4>> source_quads;
  double length = 0;              // the columns' mean length
  double source_edge_length = 0;  // the mean edge length of the source face's quads
  double layer_thickness() const { return layers > 0 ? length / layers : 0; }
};

// The part of volume `volume` (hexes with that ref) as a sweep, or why not.
SweepPart find_sweep(const HexMesh& h, Ref volume);

// The columns' mean length and the source quads' mean edge length with the
// nodes at `points` (3 per node: another state of the same mesh, such as the
// mesh it was copied from).
double columns_length(const SweepPart& part, const std::vector<double>& points);
double source_edge_length(const SweepPart& part, const std::vector<double>& points);

// The distinct hex refs of `h`, increasing.
std::vector<Ref> hex_volumes(const HexMesh& h);

}  // namespace pam::hex
