#pragma once
// Why a collapse candidate was not applied, in the order coarsen checks
// (collapse_rules.h, collapse_topology.h, collapse_qualities.h): the
// classification rules first, then the link condition, then the would-be
// elements. The report counts candidates by the reason of the direction
// that got furthest.

#include <cstdint>

namespace pam::coarsen {

enum class Rejection : std::uint8_t {
  None,               // admitted
  Unclassified,       // the removed node lies on no entity the mesh names (two faces meet with no edge between)
  Vertex,             // the removed node is a model vertex: it never moves
  DifferentEntities,  // the ends lie on different entities of one dimension
  OffEdge,            // an edge node would leave its model edge
  OffFace,            // a face node would leave its face
  Exposure,           // a new element would have all its nodes on one boundary entity
  Link,               // the link condition fails: the collapse would change the topology
  LongEdge,           // a new edge would be longer than its target over min_length (a short edge
                      // contracted must not make a long one: Omega_h's max length)
  Inverted,           // a new element would be inverted or flat
  Fold,               // a new surface triangle would turn against its face (surface meshes)
  Quality,            // the new elements would be worse than the old worst figure and the bounds
};
constexpr int kRejectionCount = 12;

// "none", "unclassified", "vertex", "different_entities", "off_edge",
// "off_face", "exposure", "link", "long_edge", "inverted", "fold", "quality".
const char* rejection_name(Rejection r);

}  // namespace pam::coarsen
