#pragma once
// The packing check (paper §5.1.2): each node p carries the ball
// B(p, gns(p)/2). The set is a beta-packing when
//   - no two balls overlap: here two nodes joined by an edge overlap when
//     they are closer than `overlap` times the sum of their radii (one, the
//     paper's strict test, would take the edges of any real mesh, whose
//     lengths spread around the spacing; the default 1/sqrt(2) is
//     coarsen's short edge, so an overlap is exactly an edge coarsen would
//     contract against gns). In a Delaunay mesh a node's nearest neighbour
//     is one of its edges, so the edges hold the closest pairs. With the
//     original mesh (the copy's node ids), an edge the original had is
//     measured against no more than its length there, as coarsen measures
//     it: what the original's own packing had is no overlap;
//   - there are no big gaps: every point q of the domain has a ball that
//     meets B(q, beta gns(q)/2). The points farthest from the nodes are the
//     circumcentres of the Delaunay simplices, so each simplex witnesses
//     one: its circumcentre c is a gap when its circumradius R is at least
//     max over its nodes of gns(p)/2 plus beta gns(c)/2, gns(c) taken as the
//     mean of its nodes'. beta = 1 (the default) asks that no ball of the
//     spacing's size fits between the balls: the packing is maximal.
// A packing without gaps and overlaps has simplices of radius-edge below
// about 1 / overlap (R < gns, edges over overlap x gns where gns varies
// slowly): the structure theorem of Miller et al. that §5.1.2 cites.

#include <cstdint>
#include <span>

#include "geom/vec3.h"
#include "mesh/mesh.h"

namespace pam::packing {

struct PackingBounds {
  double beta = 1.0;
  double overlap = 0.70710678118654752;
};

// R / (max gns(p)/2 + beta mean gns / 2): a gap above 1.
double triangle_gap_ratio(const Vec3& a, const Vec3& b, const Vec3& c, double ga, double gb, double gc, double beta);
double tet_gap_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const double g[4], double beta);

struct PackingCheck {
  std::int64_t simplices = 0;
  std::int64_t gaps = 0;           // simplices whose circumcentre is a gap
  double worst_gap = 0;            // the largest gap ratio (> 1: a gap)
  std::int64_t edges = 0;
  std::int64_t overlaps = 0;       // edges whose end nodes' balls overlap
  double worst_overlap = 0;        // the smallest length / (overlap x the sum of radii) (< 1: an overlap); 0 without edges
  // The beta reached: the smallest beta for which no simplex witnesses a
  // gap, the largest over simplices of (R - max gns(p)/2) / (mean gns / 2)
  // (0 when every circumradius is under the largest radius).
  double beta_reached = 0;
};

// Over the top-dimension simplices (triangles of a 2D or surface mesh, tets
// of a volume mesh) and their edges; gns one per node. original: the mesh
// the input was copied from, or null; to_original: per node of `mesh` the
// original's node it is (kNoIndex: none), empty for the same ids.
PackingCheck check_packing(const Mesh& mesh, std::span<const double> gns, const PackingBounds& bounds,
                           const Mesh* original = nullptr, std::span<const Index> to_original = {});

}  // namespace pam::packing
