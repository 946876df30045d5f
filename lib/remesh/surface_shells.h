#pragma once
// A closed triangulated surface split into its closed shells (triangles
// joined through the sides they share), with the volume each shell
// encloses as its triangles are turned: the sum of their signed volumes
// with one point (orientation.h), positive where a part on the triangles'
// positive side lies inside it. The shell that encloses the most is the
// outer one: a part on its faces' positive side has it enclosing a positive
// volume and every other shell, a cavity, a negative one. fill_hole gives
// TetGen a point in each cavity; model_surface turns the model's shells to
// that rule.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace pam::remesh {

struct SurfaceShells {
  std::vector<int> shell;      // per triangle: its shell, numbered by first triangle
  std::vector<double> volume;  // per shell
  std::size_t outer = 0;       // the shell of the largest |volume| (the first of ties)
};

SurfaceShells surface_shells(const Mesh& mesh, std::span<const std::array<Index, 3>> triangles);

}  // namespace pam::remesh
