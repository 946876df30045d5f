#pragma once
// Topological flips on a TetComplex: 2-3 (a face shared by two tets becomes
// three tets around the segment joining their apexes) and 3-2 (an edge with
// exactly three tets around it becomes one face shared by two tets). A flip
// never crosses a constrained face and never removes a constrained edge, so
// region refs and boundary faces stay as they were; every new tet is checked
// positive with exact orient3d, and a flip is applied only when the rule
// accepts the would-be tets and the quality floor admits them. Under the
// Dihedral rule an edge with 4 to kMaxEdgeRemovalRing tets around it can be
// removed too (edge removal, of which 3-2 is the smallest case): its ring
// of nodes is triangulated the best way and each triangle joined to both
// ends of the edge.

#include <cstdint>
#include <functional>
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
  std::int64_t edge_removal = 0;  // edges of 4 or more tets removed (n tets -> 2n - 4)
  std::int64_t total() const { return flip23 + flip32 + edge_removal; }
};

// The largest ring edge removal takes on: 7 tets around the edge, 42
// triangulations of the ring (Shewchuk's "Two discrete optimization
// algorithms for the topological improvement of tetrahedral meshes" goes
// to 7 too; longer rings rarely give a better worst tet).
constexpr int kMaxEdgeRemovalRing = 7;

struct FlipContext {
  FlipRule rule = FlipRule::Delaunay;
  double radius_edge_bound = 2.0;
  double min_dihedral_bound = 0.0;  // degrees; tets below it are slivers (Dihedral rule)
  // Under every rule, a flip is applied only when all its new tets pass this
  // floor (null: no floor).
  const QualityFloor* floor = nullptr;
  // Under every rule, a flip is not applied when this says no to one of its
  // new tets (by nodes; empty: all allowed). coarsen's rule that no element
  // has all its nodes on one boundary entity holds for its flips this way.
  std::function<bool(const std::array<Index, 4>&)> allows_tet;
  // The radius-edge of a live tet as tet_radius_edge_only gives it, from a
  // cache the caller keeps while no node moves (empty: measured): the
  // quality rule compares the new tets against the old ones', and a tet is
  // tried for the flips of each of its faces and edges.
  std::function<double(Index)> radius_edge_of;
  FlipCounts counts;
  std::vector<Index> created;  // tets made by the last successful flip
  // Scratch kept between flips (most are tried and refused, and the
  // allocations cost more than the tests): an edge's star, the new tets.
  std::vector<Index> edge_star;
  std::vector<NewTet> new_tets;
};

// Tries the 2-3 flip of face k of tet t. True when applied.
bool try_flip23(TetComplex& c, Index t, int k, FlipContext& ctx);
// Tries the 3-2 flip of the edge of tet t joining slots i and j.
bool try_flip32(TetComplex& c, Index t, int i, int j, FlipContext& ctx);
// Edge removal of the edge of tet t joining slots i and j (Dihedral rule
// only): the n tets around the edge, 4 <= n <= kMaxEdgeRemovalRing, all in
// t's region with the ring closing through free faces, replaced by the
// 2n - 4 tets over the triangulation of the ring whose worst new tet has
// the largest min dihedral (dynamic programming over the ring polygon).
// Every new tet must be positive (exact orient3d) on its side of the ring,
// which makes them fill the star exactly, pass the floor and keep the worst
// radius-edge at most max(bound, the star's); applied when its worst min
// dihedral beats the star's.
bool try_edge_removal(TetComplex& c, Index t, int i, int j, FlipContext& ctx);
// Tries every flip of tet t until one applies: its four faces, then (Dihedral
// rule) the 3-2 flips of its six edges, then their edge removals.
bool try_flips_of(TetComplex& c, Index t, FlipContext& ctx);

// Work-list pass from the given tets (all live tets when empty): flips until
// none applies or max_flips is reached. With cascade, the tets a flip makes
// join the list (flipping spreads until stable); without, only the listed
// tets are tried. Deterministic (first-in first-out). Returns the flips done.
std::int64_t flip_until_stable(TetComplex& c, std::vector<Index> start, FlipContext& ctx, std::int64_t max_flips,
                               bool cascade = true);

}  // namespace pam::simplex
