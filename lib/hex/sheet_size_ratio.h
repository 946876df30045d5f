#pragma once
// The size ratio of the parameter change (paper §5.2.2, last paragraph: "a
// more advanced application ... using the ratio of the new and original
// sizes to decide which operations to perform and how many times"), read
// per hex along a direction: the length of its four edges of that
// direction now over their length in the mesh the input was copied from.
// The copy placed each node by its entity's parameter on the new model (the
// entity map, vtcopy and reassign), so along a model entity this is the
// entity's length ratio, and between entities its blend; unlike equation
// (3) it tells a layer that contracted along its axis (a removal's case)
// from one whose hexes grew across it (a stretch elsewhere: lshape's leg,
// where a hex 3.25 times longer in x reads AR 2.1 along y and z).
//
// Counts follow the nearest integer in log: a ratio r calls for
// layers_for_size_ratio(r) = k layers where sqrt(k (k - 1)) <= r <
// sqrt(k (k + 1)) (2 from sqrt 2 = 1.414, 3 from sqrt 6 = 2.449, ...), and
// a layer contracted to r <= 1 / sqrt 2 (nearer half its size than its
// size, in log) calls for a removal.

#include <vector>

#include "hex/hex_mesh.h"
#include "hex/whisker_sheets.h"

namespace pam::hex {

// The two meshes a size ratio compares, node for node with the input
// (coordinates, 3 per node): the old mesh, and the copy on the new model
// before any smoothing (the entity map's own placement; null: the mesh's
// positions now).
struct SizeRatioMeshes {
  const std::vector<double>* old_points = nullptr;
  const std::vector<double>* copied_points = nullptr;
};

// Hex e's size ratio along direction d (kHexEdges); NaN when one of its
// nodes is not an input node (made by a split) or there is no old mesh.
double hex_size_ratio(const HexMesh& h, Index e, int direction, const SizeRatioMeshes& m);

// The sheet's: the geometric mean over its hexes that have one; NaN when
// none has.
double sheet_size_ratio(const HexMesh& h, const Sheet& s, const SizeRatioMeshes& m);

// The layers a layer of size ratio r should become (see above); 1 for a
// ratio below sqrt 2 or NaN, at most 64.
int layers_for_size_ratio(double r);

// True when r <= 1 / sqrt 2 (a contraction that calls for a removal).
bool contracted(double r);

}  // namespace pam::hex
