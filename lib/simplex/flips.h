#pragma once
// Topological flips on a TetComplex: 2-3 (a face shared by two tets becomes
// three tets around the segment joining their apexes) and 3-2 (an edge with
// exactly three tets around it becomes one face shared by two tets). A flip
// never crosses a constrained face and never removes a constrained edge, so
// region refs and boundary faces stay as they were; every new tet is checked
// positive with exact orient3d, and a flip is applied only when the rule
// accepts the would-be tets and the quality floor admits them. Edge removal on edges of degree 4 and more (the
// 4-4 flip and beyond) is not done; refinement and perturbation cover what
// it would.

#include <cstdint>
#include <vector>

#include "simplex/quality_floor.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {

enum class FlipRule : std::uint8_t {
  // Step 1: flip faces that are not locally Delaunay (2-3 flips, and the 3-2
  // flip of the edge a reflex face leans on), which makes the mesh
  // (constrained) Delaunay where flips can reach, so that circumcentre
  // insertion afterwards behaves as the theory says. Ends because every
  // such flip lowers the lifted triangulation.
  Delaunay,
  // Step 1: flip only when the worst radius-edge of the touched tets drops
  // (by 1e-9 relative), so good tets away from the bad ones stay as they
  // are; ends because each flip lowers a finite lexicographic measure.
  Quality,
  // Sliver removal: raise the smallest dihedral angle of the touched tets
  // while their worst radius-edge stays at most max(bound, its old value).
  Dihedral,
};

struct FlipCounts {
  std::int64_t flip23 = 0;
  std::int64_t flip32 = 0;
  std::int64_t total() const { return flip23 + flip32; }
};

struct FlipContext {
  FlipRule rule = FlipRule::Delaunay;
  double radius_edge_bound = 2.0;
  double min_dihedral_bound = 0.0;  // degrees; tets below it are slivers (Dihedral rule)
  // Under every rule, a flip is applied only when all its new tets pass this
  // floor (null: no floor).
  const QualityFloor* floor = nullptr;
  FlipCounts counts;
  std::vector<Index> created;  // tets made by the last successful flip
};

// Tries the 2-3 flip of face k of tet t. True when applied.
bool try_flip23(TetComplex& c, Index t, int k, FlipContext& ctx);
// Tries the 3-2 flip of the edge of tet t joining slots i and j.
bool try_flip32(TetComplex& c, Index t, int i, int j, FlipContext& ctx);
// Tries every flip of tet t until one applies: its four faces, then (Dihedral
// rule) its six edges.
bool try_flips_of(TetComplex& c, Index t, FlipContext& ctx);

// Work-list pass from the given tets (all live tets when empty): flips until
// none applies or max_flips is reached. With cascade, the tets a flip makes
// join the list (flipping spreads until stable); without, only the listed
// tets are tried. Deterministic (first-in first-out). Returns the flips done.
std::int64_t flip_until_stable(TetComplex& c, std::vector<Index> start, FlipContext& ctx, std::int64_t max_flips,
                               bool cascade = true);

}  // namespace pam::simplex
