#pragma once
// Point location in one block of an old mesh, for --probe and for
// inheriting cell values: in its tetrahedra (or the triangles of a planar
// mesh), the element holding the point, decided by exact orientation
// tests, with the point's barycentric coordinates there; a point outside
// every element gets the nearby element where its smallest barycentric
// coordinate is largest, and its coordinates there unclamped (so a linear
// field is extrapolated exactly). In other blocks (a tet mesh's triangles
// and edges, quads, hexes), the element whose centroid is nearest.
// Ties go to the element listed first.

#include <array>
#include <mutex>
#include <optional>

#include "mesh/mesh.h"
#include "transfer/bucket_grid.h"

namespace pam::transfer {

struct Located {
  Index element = kNoIndex;  // in the block
  bool inside = false;       // the point lies in (or on) the element
  int count = 0;             // nodes with weights: 4 (tet), 3 (triangle), 0 (by centroid)
  std::array<double, 4> barycentric{};
};

class ElementLocator {
 public:
  // Throws BadInput when the block is empty.
  ElementLocator(const Mesh& mesh, ElementType type);
  Located locate(const double* p) const;
  bool by_containment() const { return containment_; }
  // By containment: whether element e (in the block) holds p, by exact
  // orientation tests. Otherwise: p's squared distance to e's centroid.
  bool holds(Index e, const double* p) const;
  double centroid_distance2(Index e, const double* p) const;

 private:
  Located contain(const double* p) const;
  Located nearest_centroid(const double* p) const;
  const BucketGrid& grid() const;  // built on first use
  const Mesh& mesh_;
  const ElementBlock& block_;
  bool containment_ = false;
  bool flat_ = false;
  std::vector<double> centroids_;
  mutable std::vector<std::array<double, 6>> boxes_;
  mutable std::once_flag built_;
  mutable std::optional<BucketGrid> grid_;
};

}  // namespace pam::transfer
