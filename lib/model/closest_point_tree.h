#pragma once
// A bounding-box hierarchy over the pieces (triangles or segments) of one
// design entity, for closest-point queries.
//
// It replaces CGAL's AABB tree here for its cost of construction: every tool
// of the pipeline loads the design model afresh and projects onto all of its
// faces, so each builds a tree over every face triangle of the model, and a
// fine model has many. CGAL's build recomputes the box of each
// node's primitive range from the triangles at every level and adds a
// kd-tree of first guesses for unbounded queries; this one sorts the pieces
// once along a Z-order curve of their box centres and needs no first guess,
// since it descends nearer child first: it builds faster, and its queries
// are faster too (docs/model.md gives the figures).
//
// Pieces are numbered 0..n-1 by the caller, who also measures them: the
// tree knows only their boxes.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mapped_array.h"
#include "mesh/mesh.h"
#include "model/design_model.h"

namespace pam {

struct PieceBox {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
};

// The indices of `points` in order along the Z-order curve of their bounding
// box (ties by index), the curve the trees are cut along: queries made in
// this order walk nearby tree nodes one after another, where in an arbitrary
// order each one waits on memory at every level of a tree too large for the
// cache (a large face of a fine model; docs/reassign.md). For callers whose
// results do not depend on the order of their queries.
std::vector<Index> curve_order(const std::vector<Vec3>& points);

class ClosestPointTree {
 public:
  ClosestPointTree() = default;
  explicit ClosestPointTree(const std::vector<PieceBox>& boxes);

  bool empty() const { return nodes_.empty(); }
  std::size_t node_count() const { return nodes_.size(); }

  // count > 0: a leaf holding order()[first, first + count); count == 0: an
  // inner node whose children are this node + 1 and nodes()[first].
  struct Node {
    double lo[3], hi[3];
    std::int32_t first = 0;
    std::int32_t count = 0;
  };
  // The parts a compiled model stores (compiled_model.cpp), and the tree
  // made from them again. from_parts checks what a query relies on, so a
  // crafted file cannot send one outside its arrays: the piece indices
  // (each piece once), the leaf ranges, children after their parent and one
  // parent per node, the depth within the query's stack, boxes that are boxes. It returns false, with the reason in *why,
  // and leaves *tree alone when the parts are not such a tree over `pieces`.
  // The parts may borrow memory (a mapped compiled model): the tree then
  // lives no longer than it.
  const MappedArray<Node>& nodes() const { return nodes_; }
  const MappedArray<Index>& order() const { return order_; }
  static bool from_parts(MappedArray<Node> nodes, MappedArray<Index> order, std::size_t pieces,
                         ClosestPointTree* tree, std::string* why);

  // The piece closest to p by `squared_distance(piece)` among those strictly
  // closer than *best_d2 (INFINITY: any). Returns kNoIndex when none is, and
  // otherwise lowers *best_d2 to its squared distance. A piece replaces the
  // best so far only when strictly closer, and the visiting order is fixed,
  // so ties go the same way on every run.
  template <class SquaredDistance>
  Index closest(const Vec3& p, double* best_d2, SquaredDistance&& squared_distance) const;

 private:
  // The deepest a tree may be: a child holds at most 3/4 of its parent's
  // pieces, so a built tree is at most log base 4/3 of its count deep (68
  // for the 2^30 pieces allowed); each level leaves at most one entry
  // behind on the query's stack of kStackSize.
  static constexpr int kStackSize = 96;
  static constexpr int kMaxDepth = kStackSize - 2;
  static double box_distance2(const Node& n, const Vec3& p) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double below = n.lo[k] - p[k], above = p[k] - n.hi[k];
      const double d = below > 0 ? below : (above > 0 ? above : 0);
      d2 += d * d;
    }
    return d2;
  }

  MappedArray<Node> nodes_;
  MappedArray<Index> order_;  // piece indices, leaf by leaf
};

template <class SquaredDistance>
Index ClosestPointTree::closest(const Vec3& p, double* best_d2, SquaredDistance&& squared_distance) const {
  Index best = kNoIndex;
  if (nodes_.empty()) return best;
  struct Pending {
    std::int32_t node;
    double d2;
  };
  Pending stack[kStackSize];
  int top = 0;
  stack[top++] = {0, box_distance2(nodes_[0], p)};
  while (top > 0) {
    const Pending at = stack[--top];
    if (!(at.d2 < *best_d2)) continue;
    const Node& n = nodes_[static_cast<std::size_t>(at.node)];
    if (n.count > 0) {
      for (std::int32_t i = n.first; i < n.first + n.count; ++i) {
        const Index piece = order_[static_cast<std::size_t>(i)];
        const double d2 = squared_distance(piece);
        if (d2 < *best_d2) {
          *best_d2 = d2;
          best = piece;
        }
      }
      continue;
    }
    const std::int32_t left = at.node + 1, right = n.first;
    const double dl = box_distance2(nodes_[static_cast<std::size_t>(left)], p);
    const double dr = box_distance2(nodes_[static_cast<std::size_t>(right)], p);
    // The nearer child on top, so it is searched first; ties go left.
    if (dl <= dr) {
      stack[top++] = {right, dr};
      stack[top++] = {left, dl};
    } else {
      stack[top++] = {left, dl};
      stack[top++] = {right, dr};
    }
  }
  return best;
}

}  // namespace pam
