#pragma once
// The conservative remap of cell values (--cells conservative), in the
// material frame (each new node at its material point: its old node, or
// its mix of old nodes, so a kept cell is its old cell exactly). The
// volume cells (tets, or hexes: the mesh's volume block) the lineage
// created form cavities: face-connected, within one region (ref). Each
// removed old cell (one no new cell keeps) belongs to the cavity of the
// created cell of its region holding its centroid. In a cavity each new
// cell takes the mean of the cavity's old values weighted by the volume it
// shares with each old cell (their tet splits intersected, cell_tets.h,
// tet_intersection.h; Omega_h's CONSERVE does this within each cavity);
// then one constant per cavity is added to its new cells so their integral
// is the old cells' integral, to rounding: the integral over each cavity,
// and so over each region (kept cells keep their values and volumes), is
// preserved. The constant is what the intersections missed (the created
// cells' material volume against the removed ones': a boundary node's mix
// lies inside the old mesh, not on its curved face; a hex face split along
// two diagonals); the report gives the largest.
//
// The volume block only: the other blocks (boundary triangles or quads,
// edges) inherit (cell_sources.h).

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace pam::transfer {

struct RemapPlan {
  ElementType type = ElementType::Tetrahedron;  // the volume block remapped
  // The created cells (block indices of the new mesh) and their cavity.
  std::vector<Index> new_cells;
  std::vector<Index> cavity_of;
  std::vector<double> volume;  // material volume of each
  // Per created cell, the old cells (block indices) it overlaps and the volume shared (CSR).
  std::vector<std::int64_t> offsets{0};
  std::vector<Index> old_cells;
  std::vector<double> shared;
  struct Cavity {
    Ref ref = 0;
    std::vector<Index> old_cells;  // removed old cells it holds
    double new_volume = 0, old_volume = 0;
  };
  std::vector<Cavity> cavities;
  std::int64_t old_cells_without_cavity = 0;  // removed, in a region where nothing was created
  std::int64_t cavities_without_old_cells() const {
    std::int64_t n = 0;
    for (const Cavity& c : cavities) n += c.old_cells.empty() ? 1 : 0;
    return n;
  }
};

// The volume block is the new mesh's tets, or its hexes when it has no
// tets. Throws BadInput when either mesh has no cell of that type. Does not
// depend on threads.
RemapPlan conservative_plan(const Mesh& old_mesh, const Mesh& new_mesh, std::span<const Index> element_source,
                            std::span<const double> material_points, int threads);

struct RemapStats {
  double largest_correction = 0;  // |old - remapped| / |old| integral of a cavity, before the constant
  double largest_error = 0;       // |old - new| / (|old| or the cavity's largest |value| x volume), after it
};

// The created cells' values of `inherited` (the field on the new elements,
// every element inheriting) replaced by the remap of `in` (on the old
// elements).
DataArray conservative_cell_array(const DataArray& in, const DataArray& inherited, const RemapPlan& plan,
                                  const Mesh& old_mesh, const Mesh& new_mesh, RemapStats* stats = nullptr);

}  // namespace pam::transfer
