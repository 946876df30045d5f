#pragma once
// Candidate positions for moving one node of a tet complex, shared by sliver
// perturbation (sliver_removal.h) and the floor repair (floor_repair.h):
// points drawn uniformly in a ball around the node from a fixed-seed
// generator, the ball's radius a fraction of the node's shortest edge.

#include <random>
#include <vector>

#include "simplex/simplex_geometry.h"
#include "simplex/tet_complex.h"

namespace pam::simplex {

// The length of the shortest edge at node v, over the tets of its star.
double shortest_star_edge(const TetComplex& c, Index v, const std::vector<Index>& star);

// A point uniform in the ball of `radius` around `centre`, by rejection from
// the generator's raw output (so the sequence does not depend on the
// standard library's distributions).
Point point_in_ball(std::mt19937& rng, const Point& centre, double radius);

}  // namespace pam::simplex
