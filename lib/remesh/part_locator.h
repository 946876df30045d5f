#pragma once
// The old tet a new node of a remeshed part lies in, for its lineage: the
// positive tet of the part whose smallest barycentric weight at the point
// is largest (the point's own tet, or the nearest where the old tets do not
// cover it), with its weights clamped to [0, 1] and summing to 1.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace pam::remesh {

class PartLocator {
 public:
  // The part's tets (element ids of mesh's tetrahedron block, in the order
  // ties are settled: the first found wins); measured once here.
  PartLocator(const Mesh& mesh, std::span<const Index> tets);

  // The tet (an element id from `tets`) and its weights for point p.
  void locate(const double* p, Index& tet, std::array<double, 4>& w) const;

  // locate through a scan of every tet's box, without the grid: the
  // reference the grid must agree with (tests).
  void locate_by_scan(const double* p, Index& tet, std::array<double, 4>& w) const;

 private:
  void build_grid();
  int cell_of(double x, std::size_t k) const;
  std::size_t cell_index(int x, int y, int z) const;
  void scan(const double* p, bool positive_only, bool boxed, double& best, Index& tet, std::array<double, 4>& w) const;
  void scan_cell(const double* p, double& best, Index& tet, std::array<double, 4>& w) const;
  // The part's tet i tried for p: kept when p's smallest weight in it is the
  // largest so far.
  void try_tet(std::size_t i, const double* p, double& best, Index& tet, std::array<double, 4>& w) const;
  void finish(const double* p, bool grid, Index& tet, std::array<double, 4>& w) const;

  const Mesh& mesh_;
  std::vector<Index> tets_;
  std::vector<std::uint8_t> positive_;
  std::vector<double> box_;  // per tet: min x y z, max x y z, widened
  std::array<double, 3> lo_{};
  std::array<double, 3> hi_{};
  std::array<int, 3> cells_{1, 1, 1};
  std::array<double, 3> scale_{};
  std::vector<std::size_t> start_;  // per cell, its first entry in listed_ (one more at the end); empty: no grid
  std::vector<Index> listed_;       // positions in tets_, cell by cell, each cell's in ascending order
};

}  // namespace pam::remesh
