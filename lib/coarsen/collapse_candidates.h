#pragma once
// Which edges are candidates for contraction: those shorter than
// `min_length` (default 1/sqrt(2), as Omega_h) times their target length.
// The target of an edge is the size at its ends (size/size_field.h: one H,
// or the mean of its nodes' sizes in a map). With the original mesh the
// copy came from (--size-from), the sizes are the original's own
// (size/local_edge_length.h, along the boundary), and an edge the original had is measured
// against the shorter of that size and its own length there: an edge that
// did not shrink is never short, so where the model did not change the
// mesh is left exactly as it was, however short its edges are against the
// mean. The same targets bound the edges a collapse makes
// (makes_long_edge).

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "coarsen/collapse_topology.h"
#include "coarsen/node_marks.h"
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "simplex/tet_complex.h"
#include "simplex/tri_complex.h"
#include "size/size_field.h"

namespace pam::coarsen {

struct CoarsenOptions;

class EdgeTargets {
 public:
  EdgeTargets(sizing::SizeField size, double min_length)
      : size_(std::move(size)), min_length_(min_length), max_ratio_(1.0 / min_length) {}
  // The same, with the edges of `original` and their lengths there; the
  // copy's node n is original's node to_original[n] (empty: the same id;
  // kNoIndex: no original node).
  EdgeTargets(sizing::SizeField size, double min_length, const Mesh& original, std::vector<Index> to_original = {});

  // Length over target: the edge is short below min_length().
  double ratio(double length, Index a, Index b) const;
  // The same for the original's edge e of original_edge_nodes(), on a copy
  // with the original's node ids: ratio(length, its ends) without looking
  // the edge up.
  double ratio_of_original_edge(double length, Index e) const {
    const std::size_t k = static_cast<std::size_t>(e);
    return length / std::min(size_.target(original_ev2v_[2 * k], original_ev2v_[2 * k + 1]), original_length_[k]);
  }
  // The original's edge e's length there.
  double original_length(Index e) const { return original_length_[static_cast<std::size_t>(e)]; }
  // The target is at most the size at the ends, so an edge that is not
  // short against that is not short at all: only the others look up the
  // original's edges.
  bool is_short(double length, Index a, Index b) const {
    double r = 0;
    return is_short(length, a, b, r);
  }
  // The same, leaving the ratio in `r` when it was computed (the candidate
  // lists keep it).
  bool is_short(double length, Index a, Index b, double& r) const {
    if (!(length < min_length_ * size_.target(a, b))) return false;
    r = ratio(length, a, b);
    return r < min_length_;
  }
  double min_length() const { return min_length_; }
  // The longest a new edge may be, over its target: 1 / min_length (a short
  // edge contracted is not long), or with an original mesh the longest
  // edge it had, over the size at its ends, when that is more (booster's
  // original has edges up to 1.96 times its local mean: docs/coarsen.md).
  double max_ratio() const { return max_ratio_; }
  const sizing::SizeField& size() const { return size_; }
  // The original's edges as unique_edge_nodes gives them (empty without an
  // original): a copy with the original's elements has these edges.
  const std::vector<Index>& original_edge_nodes() const { return original_ev2v_; }

 private:
  sizing::SizeField size_;
  double min_length_;
  double max_ratio_;
  std::vector<Index> original_ev2v_;     // empty without an original
  // Per original node a, the first of original_ev2v_'s edges (a, b) with a < b
  // (they are sorted by their ends): a lookup searches a's few edges, not
  // the whole list.
  std::vector<Index> first_edge_;
  Index original_edge(Index a, Index b) const;
  std::vector<Index> to_original_;       // empty: the identity
  std::vector<double> original_length_;  // per edge of original_ev2v_
};

struct ShortEdge {
  double ratio = 0;
  Index a = kNoIndex, b = kNoIndex;  // a < b
  bool operator<(const ShortEdge& o) const {
    if (ratio != o.ratio) return ratio < o.ratio;
    return a != o.a ? a < o.a : b < o.b;
  }
};

// What the options ask edges to be measured against (checked; BadInput for
// a missing or bad size, as coarsen_size_field).
EdgeTargets coarsen_targets(const Mesh& mesh, const CoarsenOptions& options);

// The short edges of the live elements (around: only edges at those nodes;
// empty: all), shortest relative to their target first, ties by nodes. The
// tets' are measured on up to `threads` threads (the same list for any count).
std::vector<ShortEdge> short_edges(const simplex::TetComplex& c, const EdgeTargets& targets,
                                   std::span<const Index> around = {}, int threads = 1);
std::vector<ShortEdge> short_edges(const simplex::TriComplex& c, const EdgeTargets& targets,
                                   std::span<const Index> around = {});

// True when the collapse would join `kept` to a node it had no edge to by
// an edge longer than max_ratio() times its target (Omega_h's overshoot
// guard: a short edge contracted must not leave a long one).
bool makes_long_edge(const simplex::TetComplex& c, const TetCollapse& col, const EdgeTargets& targets);
// The same with the caller's scratch.
bool makes_long_edge(const simplex::TetComplex& c, const TetCollapse& col, const EdgeTargets& targets,
                     NodeMarks& scratch);
bool makes_long_edge(const simplex::TriComplex& c, const TriCollapse& col, const EdgeTargets& targets);
// With the survivor moved to `at` (a relocated collapse, collapse_relocation.h):
// true when one of its edges to `neighbours` would be longer than
// max_ratio() times its target and longer than it is now.
bool makes_long_edge(const simplex::TetComplex& c, Index kept, const double* at, std::span<const Index> neighbours,
                     const EdgeTargets& targets);

}  // namespace pam::coarsen
