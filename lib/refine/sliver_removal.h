#pragma once
// Step 4 of refine: tets with a dihedral angle below the bound are removed
// by flips (Dihedral rule: 2-3, 3-2, then edge removal of their edges),
// then by perturbing their free nodes one after another while they are
// still slivers (a free node is on no constrained triangle or edge, so
// boundaries and region volumes stay exactly as they are): a local search
// over candidate positions from a fixed-seed generator, the first round in
// a ball of 15% of the node's shortest edge, each next round around the
// best position so far (the ball halved after a round without a better
// one), a position better when every tet around the node stays positive
// (exact orient3d), the smallest dihedral there rises, and the worst
// radius-edge there stays at most max(B, its old value); with a floor,
// every tet made or moved must pass it. What this leaves refine_tets takes
// on by insertion (refine_tets.cpp).
// With a model, a sliver none of whose free nodes could be moved (on
// booster, the last ones: all four nodes on the boundary) gets the same
// search for its boundary nodes, each candidate slid onto the node's model
// face or edge (projected onto its design geometry): the boundary stays on
// the model, but on a curved face the region's volume moves by the sag of
// the moved triangles (ARCHITECTURE departures, docs/refine.md). Model
// vertices, nodes where faces or edges of different refs meet, and
// entities without design geometry do not move.

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "simplex/flips.h"
#include "simplex/quality_floor.h"
#include "simplex/tet_complex.h"
#include "simplex/tet_quality_cache.h"
#include "vt/mesh_model.h"

namespace pam::refine {

using simplex::FlipCounts;
using simplex::QualityFloor;
using simplex::TetComplex;
using simplex::TetQualityCache;

// The perturbation searches that found no better place, by node, with the
// star each read (its tets' nodes in node_star's order and their
// positions). A search is a function of exactly that (its generator is
// seeded by the node id; the floor and bounds are the options'), so a node
// whose star reads the same again would find nothing again: each pass over
// the slivers, and each call in one refine run, asks about the nodes of
// every sliver left, most of them unchanged since they were last tried,
// and skipping those gives the same moves in less time (docs/refine.md).
// Valid across calls only with the same options.
class FailedSearches {
 public:
  // search() (the perturbation of v) as it would be; false at once when v's
  // star reads as it did when its last search failed.
  bool run(const TetComplex& c, Index v, std::vector<Index>& star, const std::function<bool()>& search);

 private:
  std::unordered_map<Index, std::vector<double>> failed_;
  std::vector<double> now_;
};

struct SliverOptions {
  double min_dihedral = 5.0;  // degrees
  double radius_edge_bound = 2.0;
  std::uint32_t seed = 1;
  int candidates = 24;  // positions tried per round of a node's search
  // Rounds of a node's search (perturb in sliver_removal.cpp): each from the
  // best position so far, the ball halved after a round without a better one.
  int rounds = 6;
  // Flips and perturbations must keep every tet they make or move above it.
  const QualityFloor* floor = nullptr;
  // Figures already measured, read by the sliver scans and kept up to date
  // as nodes move; nullptr: measure every tet per scan.
  TetQualityCache* quality = nullptr;
  // The mesh model whose geometry boundary nodes may slide on; nullptr:
  // only free nodes move.
  const MeshModel* model = nullptr;
  // Kept across calls with these options (one refine run); nullptr: one
  // call's own.
  FailedSearches* failed = nullptr;
};

struct SliverStats {
  std::int64_t slivers_before = 0;
  std::int64_t slivers_after = 0;
  FlipCounts flips;
  std::int64_t perturbations = 0;
  std::int64_t boundary_perturbations = 0;  // of which nodes slid on the boundary
};

SliverStats remove_slivers(TetComplex& c, const SliverOptions& options);

// The live tets with a dihedral angle below min_dihedral (degrees), worst
// first (ties by index).
std::vector<Index> sliver_tets(const TetComplex& c, TetQualityCache& quality, double min_dihedral);

// Tets with a dihedral angle below min_dihedral (degrees).
std::int64_t count_slivers(const TetComplex& c, double min_dihedral);
std::int64_t count_slivers(const TetComplex& c, TetQualityCache& quality, double min_dihedral);

}  // namespace pam::refine
