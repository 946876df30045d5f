#pragma once
// The edge length refinement sizes toward (paper §5.1.1's optional sizing):
// none, one H for the whole mesh (refine --size), or one size per node
// (--size-field FILE.sol, --size-array NAME: MMG's isotropic size map),
// taken as linear along each edge, so an edge's target is the mean of its
// end nodes' sizes. An edge is too long past 1.5 times its target, so that
// an edge already near it is not split into pieces well under it. A node
// refinement adds gets its size by interpolation in the input mesh
// (lineage_weights.h): the map is the input's, whatever was inserted.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lineage/insertion_weights.h"
#include "mesh/mesh.h"
#include "size/size_map.h"

namespace pam::sizing {

class SizeField {
 public:
  SizeField() = default;                           // no sizing
  explicit SizeField(double uniform) : uniform_(uniform) {}
  explicit SizeField(std::vector<double> per_node) : node_(std::move(per_node)) {}
  // What refine_tets and refine_triangles aim at: the map when there is one
  // (checked, and graded when it asks; *graded counts the sizes the
  // gradation lowered), else H (0: no sizing). Throws BadInput for a bad map.
  static SizeField of(const Mesh& mesh, double uniform, const SizeMap& map, std::int64_t* graded);

  bool active() const { return uniform_ > 0 || !node_.empty(); }
  bool per_node() const { return !node_.empty(); }

  // The target length of edge (a, b).
  double target(Index a, Index b) const {
    return node_.empty() ? uniform_ : 0.5 * (node_[static_cast<std::size_t>(a)] + node_[static_cast<std::size_t>(b)]);
  }
  // > 1: the edge is too long. With one H this is length / (1.5 H), so the
  // largest over a simplex's edges is its longest edge / (1.5 H) exactly.
  double ratio(double length, Index a, Index b) const { return length / (1.5 * target(a, b)); }
  bool too_long(double length, Index a, Index b) const { return length > 1.5 * target(a, b); }
  // The edge is too short: under `min_length` times its target (coarsen's
  // test; by default 1/sqrt(2), as Omega_h, so that an edge split in two
  // is not short and a short edge contracted is not long). Never without a
  // size (target 0).
  bool too_short(double length, Index a, Index b, double min_length = kDefaultMinLength) const {
    return length < min_length * target(a, b);
  }
  static constexpr double kDefaultMinLength = 0.70710678118654752;

  // Sizes a node just appended (node ids in order); nothing to do for one H.
  void add_node(const lineage::NodeWeights& w) {
    if (!node_.empty()) node_.push_back(lineage::interpolate(w, node_));
  }
  std::span<const double> node_sizes() const { return node_; }
  // The map at every node of an output of `node_count` nodes (empty
  // without a map); Internal when a new node was not sized.
  std::vector<double> output_sizes(std::size_t node_count) const;

 private:
  double uniform_ = 0;
  std::vector<double> node_;
};

// The size map in `mesh`'s point data array `name` (one component), as the
// mesh file at `path` gave it. Throws BadInput (naming the file) when there
// is no such array, it has several components, or a size is not positive.
std::vector<double> size_map_from_point_data(const Mesh& mesh, const std::string& name, const std::string& path);

// A size map for `mesh`: empty, or one positive finite size per node.
// Throws BadInput naming the first node that is not.
void check_node_sizes(const Mesh& mesh, std::span<const double> sizes);

// The sizes to refine `mesh` toward: map.sizes checked, then graded when
// map.gradation > 0 (*graded, when given, counts the sizes it lowered).
// TetGen's engine takes these too.
std::vector<double> sizes_to_meet(const Mesh& mesh, const SizeMap& map, std::int64_t* graded = nullptr);

}  // namespace pam::sizing
