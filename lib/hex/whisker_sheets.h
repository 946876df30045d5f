#pragma once
// The whisker sheets of a hex mesh (paper §5.2.2, Tautges' spatial twist
// continuum): a sheet is the layer of hexes dual to one class of
// topologically parallel edges, edges related through opposite edges of a
// hex face, transitively (the four parallel edges of a hex are one class's).
// Its axis edges are the edges of that class; the sheet's axis runs along
// them, across the layer (Figure 13). A chord is a column of hexes, the
// intersection of two sheets: hexes related through opposite faces.
//
// Sheets are numbered 0, 1, ... in the order of their first edge (edges in
// the order the hexes first use them), so the same mesh gives the same ids.

#include <vector>

#include "hex/hex_edges.h"
#include "hex/hex_mesh.h"

namespace pam::hex {

// One hex of a sheet and the direction (kHexEdges) of its axis there.
struct SheetHex {
  Index hex = kNoIndex;
  int direction = 0;
};

struct Sheet {
  int id = 0;
  std::vector<SheetHex> hexes;    // by hex id; a hex twice when the sheet crosses itself
  std::vector<Index> axis_edges;  // MeshEdges ids, increasing
  // The entities of the nodes of its hexes (vertices, edges, faces,
  // volumes), increasing.
  std::vector<NodeEntity> entities;
  double aspect_ratio = 0;  // sheet_aspect_ratio.h
  bool self_intersecting = false;  // some hex is in it through two directions
};

struct SheetSet {
  MeshEdges edges;
  std::vector<Sheet> sheets;
  // Per hex, per direction: the sheet of that direction's edges.
  std::vector<std::array<int, 3>> sheet_of_hex;
};

SheetSet whisker_sheets(const HexMesh& h);

struct Chord {
  std::vector<Index> hexes;  // increasing
};
// The columns of hexes; chord_of_hex[e][d] is the chord running along
// direction d through hex e.
struct ChordSet {
  std::vector<Chord> chords;
  std::vector<std::array<int, 3>> chord_of_hex;
};
ChordSet whisker_chords(const HexMesh& h);

}  // namespace pam::hex
