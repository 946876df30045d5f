#pragma once
// Quality requirements a smoothing move must not break (`smooth --keep
// "radius_edge<=2.5"`). Smoothing optimises one measure (the mean ratio);
// the pipeline's gate asks for others (radius-edge, dihedral angles), and a
// move that improves the first can break the second. With a guard, a move is
// kept only when, for every requirement, among the elements around the moved
// node (every element containing it that the metric applies to, boundary
// triangles and quads included, as `quality --require` measures them; only
// those of its type for a qualified "tet:radius_edge<=2.5"):
//  - no element that met the requirement before the move breaks it after;
//  - where some of them already broke it, the worst value among them (the
//    one furthest on the failing side of the bound) does not get worse.
// So a mesh that passes the requirements still passes them after smoothing,
// and one that fails never fails worse. The metrics are lib/quality's, per
// element (element_metrics()), so the numbers are those the gate sees.
//
// Count requirements (inverted, degenerate) need no guard: every kernel
// already refuses a move that invalidates an element. Untangling is not
// guarded: it must be free to fix inverted elements.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geom/vec3.h"
#include "mesh/mesh.h"
#include "quality/requirement.h"

namespace pam::smooth {

class MoveGuard {
 public:
  // Throws BadInput for a sizing metric (size_max, size_min: smoothing has
  // no target size). A metric that applies to no element of the mesh
  // (min_dihedral on a triangle mesh) guards nothing, as it gates nothing.
  //
  // `movable` (one flag per node, or empty: every node) names the nodes
  // allows() will be asked about; only their elements are looked after. A
  // smoothing after refine moves a small part of the nodes (docs/smooth.md),
  // and a map and a value store over every element cost more than the
  // guarding.
  MoveGuard(const Mesh& mesh, const std::vector<Requirement>& requirements,
            const std::vector<std::uint8_t>& movable = {});

  // No metric requirement: every move is allowed.
  bool empty() const { return requirements_.empty(); }

  // `node` stands at its trial position, having come from `from`: true when
  // the move keeps every requirement as above. Measures the elements around
  // the node at the trial position, and at `from` those not measured yet,
  // and leaves the node where it stands. Counts the refusals.
  //
  // Values are remembered between calls (a kernel's "before" is mostly an
  // earlier "after"), so the caller must keep every move allowed, and no
  // node of a measured element may move otherwise (untangling runs before
  // the first call). A node not among the movable ones is an internal
  // error (its elements are not looked after).
  bool allows(Mesh& mesh, Index node, const Vec3& from);

  // Moves allows() refused so far.
  std::size_t refused() const { return refused_.load(); }

 private:
  struct Cell {
    ElementType type;
    Index index;  // position in mesh.block(type)
    Index slot;   // its place in known_ / is_known_: the elements with a movable node, in block order
  };
  // The guarded metrics' values of element c at the current coordinates:
  // out[r] for requirement r, NaN where its metric does not apply to c's type.
  void measure(const Mesh& mesh, const Cell& c, double* out) const;
  std::size_t cell_id(const Cell& c) const { return static_cast<std::size_t>(c.slot); }

  std::vector<Requirement> requirements_;  // metric requirements only
  // Per element type: the distinct metrics measured on it, and for each
  // requirement its position in that list (-1: does not apply).
  std::array<std::vector<Metric>, kElementTypeCount> metrics_of_type_;
  std::array<std::vector<int>, kElementTypeCount> slot_of_requirement_;
  // Node -> guarded elements containing it (CSR).
  std::vector<std::size_t> node2cells_offsets_;
  std::vector<Cell> node2cells_;
  std::vector<std::uint8_t> guarded_;     // per node: its elements are looked after
  std::vector<double> known_;             // #slots * #requirements values at the current coordinates
  std::vector<std::uint8_t> is_known_;    // #slots
  // Refusals, counted from any thread: allows() may run on nodes whose
  // patches share no element at once (node_colouring.h); its scratch is
  // per thread, and the values it writes are those of the node's patch.
  std::atomic<std::size_t> refused_{0};
};

}  // namespace pam::smooth
