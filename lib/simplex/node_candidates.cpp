#include "simplex/node_candidates.h"

#include <algorithm>
#include <cmath>

namespace pam::simplex {

double shortest_star_edge(const TetComplex& c, Index v, const std::vector<Index>& star) {
  double shortest2 = INFINITY;
  for (Index t : star)
    for (int k = 0; k < 4; ++k)
      if (c.tet(t)[k] != v) shortest2 = std::min(shortest2, dist2(c.point(v), c.point(c.tet(t)[k])));
  return std::sqrt(shortest2);
}

Point point_in_ball(std::mt19937& rng, const Point& centre, double radius) {
  auto symmetric_unit = [&] { return static_cast<double>(rng()) / 2147483648.0 - 1.0; };
  double d[3];
  do {
    for (double& di : d) di = symmetric_unit();
  } while (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 1.0);
  return {centre[0] + radius * d[0], centre[1] + radius * d[1], centre[2] + radius * d[2]};
}

}  // namespace pam::simplex
