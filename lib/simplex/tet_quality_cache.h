#pragma once
// The quality of every tet slot of a TetComplex, measured once and kept
// while the tet does not change. refine's whole-mesh passes (the floor, the
// bad-tet and sliver scans, the counts, the report's before/after figures and
// region volumes) read it instead of measuring each tet again per pass.
//
// Tets never change in place (a changed tet is a new slot), so a slot's
// figures stay right until one of its nodes moves; whoever moves a node
// (sliver perturbation) must forget the tets around it. Slots appended to
// the complex are measured on first use, unless the insertion that made
// them hands over the figures it measured (set).

#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

#include "quality/mesh_quality.h"
#include "quality/simplex_metrics.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {

// The figures of tet_metrics refine uses, exactly as it gives them.
struct TetFigures {
  double radius_edge = 0;
  double min_dihedral = 0;
  double max_dihedral = 0;
  double mean_ratio = 0;
  double scaled_jacobian = 0;
  double volume = 0;  // signed
  Validity validity = Validity::Valid;

  static TetFigures of(const TetMetrics& m) {
    return {m.radius_edge, m.min_dihedral, m.max_dihedral, m.mean_ratio, m.scaled_jacobian, m.volume, m.validity};
  }
};

class TetQualityCache {
 public:
  // Measures every live tet of c now.
  // Measures every live tet of c, on up to `threads` threads (the figures do
  // not depend on the count).
  explicit TetQualityCache(const TetComplex& c, int threads = 1);

  // The current figures of live slot t (measured now when not known).
  const TetFigures& at(Index t);
  // Live slot t's figures, measured elsewhere from the same four points in
  // the slot's node order (cavity insertion's floor check): kept as at()
  // would have measured them.
  void set(Index t, const TetMetrics& m);
  // Tet t's nodes are about to move (or have moved): measure it again on
  // next use. For an input tet the figures it had are kept for input().
  void forget(Index t);
  // The figures input tet t had when the cache was built.
  const TetFigures& input(Index t) const;

 private:
  void grow();  // room for every slot of the complex

  const TetComplex& c_;
  std::vector<TetFigures> q_;
  std::vector<std::uint8_t> known_;
  std::unordered_map<Index, TetFigures> input_before_move_;  // lookups only, never iterated
  Index input_tets_ = 0;
};

// The report's figures of a tet block: what lib/quality's mesh_quality()
// and stats() give for radius-edge, min/max dihedral, mean ratio and scaled
// Jacobian, and each ref's volume summed in element order in long double,
// so the report need not measure the block again.
struct TetBlockQuality {
  bool known = false;
  std::size_t count = 0, inverted = 0, degenerate = 0;
  Stats radius_edge, min_dihedral, max_dihedral, mean_ratio, scaled_jacobian;  // argmin/argmax unset
  std::map<Ref, long double> volume_by_ref;
};

// Collects a block's tets in element order, then summarises them; after
// finish() it starts over for another block, reusing its memory.
class TetBlockQualityBuilder {
 public:
  explicit TetBlockQualityBuilder(std::size_t count);
  void reserve(std::size_t count);
  void add(const TetFigures& q, Ref ref);
  // The five metrics are summarised on up to `threads` threads, each on its
  // own column: the figures are the same for any count.
  TetBlockQuality finish(int threads = 1);

 private:
  TetBlockQuality out_;
  std::vector<double> columns_[5];
  Ref last_ref_ = 0;
  long double* last_volume_ = nullptr;  // out_.volume_by_ref[last_ref_] (map nodes do not move)
};

}  // namespace pam::simplex
