#pragma once
// Bowyer-Watson insertion of one point into a TetComplex, restricted to the
// region: the cavity (tets whose circumsphere holds the point) grows from
// the tets the caller forces in and never crosses a constrained face, except
// the surface triangles the caller is splitting. The cavity is then shrunk
// until it is star-shaped from the point (every new tet positive by exact
// orient3d and not flat) and keeps every node and constrained edge of the
// tets it removes; a forced tet that would have to go makes the insertion
// fail, leaving the complex unchanged, and so does a tet taken in across a
// forced tet's face that has to go again at once, or any round of the
// shrinking that comes back to a cavity an earlier round had (the
// shrinking would cycle until its guard, and fail there).

#include <span>
#include <vector>

#include "core/loop_check.h"
#include "simplex/quality_floor.h"
#include "simplex/simplex_geometry.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {

struct CavityRequest {
  Point point{};
  // Tets that must be replaced: the one holding the point, for a boundary
  // split the tets on the split triangles and around the split edge.
  std::vector<Index> forced;
  // Surface triangles replaced by the fan from the point (boundary splits).
  std::vector<Index> surface_cavity;
  // The constrained edge being split at the point, or kNoIndex.
  Index split_edge = kNoIndex;
  // When set, every new tet must be admitted by the floor: a cavity tet
  // whose new tet fails is dropped from the cavity (the cavity shrinks
  // around the point), and the insertion fails when a forced one would have
  // to go.
  const QualityFloor* floor = nullptr;
  // The shortest edge the new node may have: the insertion fails when a
  // node of its new tets lies nearer (0: no limit).
  double min_edge = 0;
  // Compute the cavity and its new tets' quality without changing the complex.
  bool dry_run = false;
};

struct CavityResult {
  Index node = kNoIndex;         // the new node
  std::vector<Index> removed;    // tets replaced
  std::vector<Index> created;    // tets appended
  // tet_metrics of each created tet (in its node order), as the floor
  // check measured them: what a TetQualityCache would measure again.
  std::vector<TetMetrics> created_metrics;
  // Worst figures of the new tets (also filled by a dry run).
  double worst_min_dihedral = 180;
  double worst_radius_edge = 0;
};

// Scratch arrays reused between insertions (no allocation per insertion once warm).
struct CavityWorkspace {
  std::vector<std::uint32_t> mark;  // per tet slot: == stamp while in the current cavity
  std::uint32_t stamp = 0;
  std::vector<std::uint32_t> node_mark;  // per node: == node_stamp when a new tet holds it
  std::uint32_t node_stamp = 0;
  std::vector<Index> cavity;
  std::vector<NewTet> new_tets;
  std::vector<Index> new_source;  // the cavity tet each new tet replaces a face of
  std::vector<SurfaceTriangle> new_triangles;
  // Per tet slot, within one insertion (== face_stamp): which of its faces
  // joined to the point were checked (bit k) and gave a valid tet (bit 4 + k).
  std::vector<std::uint32_t> face_mark;
  std::vector<std::uint8_t> face_valid;
  // Per tet slot, within one insertion: which faces' new tets were measured
  // (bit k), and where their figures are in `measured` (4 per slot).
  std::vector<std::uint8_t> face_measured;
  std::vector<std::uint32_t> face_measure;
  std::vector<TetMetrics> measured;
  std::uint32_t face_stamp = 0;
  LoopCheck<std::vector<Index>, std::size_t> rounds;  // insert_point's check of its rounds for a loop
};

// The tets whose circumsphere strictly holds p, grown from `seeds` across
// faces that are not constrained (or carry a triangle of `passable`).
// Output in growth order, seeds first.
void grow_cavity(const TetComplex& c, const double* p, std::span<const Index> seeds,
                 std::span<const Index> passable, CavityWorkspace& ws);

// Inserts the point; false (complex unchanged) when no valid cavity exists.
// A dry run returns what a real one would (except a failure of
// TetComplex::replace) and always leaves the complex unchanged.
bool insert_point(TetComplex& c, const CavityRequest& request, CavityWorkspace& ws, CavityResult& result);

// Smallest |6 V| / L^3 a new tet may have (L its longest edge): below it the
// tet is treated as flat even when orient3d gives it a sign.
constexpr double kFlatTetRatio = 1e-9;

}  // namespace pam::simplex
