#pragma once
// Where a node an editing tool inserted came from, in its input mesh's
// terms: the input simplex it was placed in with its barycentric
// coordinates (a tet, or for a triangle mesh the triangle), and for a
// boundary split the model entity and the input triangle or edge under it.
// The tool that inserts fills one per new node; lineage.h turns them into
// interpolation weights on input nodes.

#include <array>
#include <cstdint>

#include "mesh/mesh.h"

namespace pam::lineage {

enum class InsertionKind : std::uint8_t { Interior, BoundaryFace, BoundaryEdge };
// "interior", "boundary_face", "boundary_edge".
const char* insertion_kind_name(InsertionKind k);

struct Insertion {
  Index node = kNoIndex;
  InsertionKind kind = InsertionKind::Interior;
  Ref entity = 0;                    // volume, face or edge ref it lies on
  Index tet = kNoIndex;              // input tet holding (or nearest to) it, in the tet block
  std::array<double, 4> tet_barycentric{};
  Index triangle = kNoIndex;         // BoundaryFace (or a triangle mesh): input triangle under it
  std::array<double, 3> triangle_barycentric{};
  std::array<Index, 2> edge{kNoIndex, kNoIndex};  // BoundaryEdge: input edge's end nodes
  double edge_parameter = 0;         // 0 at edge[0], 1 at edge[1]
  bool projected = false;            // moved onto design geometry
};

}  // namespace pam::lineage
