#pragma once
// The conservative remap of cell values (--cells conservative), in the
// material frame (each new node at its material point: its old node, or
// its mix of old nodes, so a kept tet is its old tet exactly). The tets
// the lineage created form cavities: face-connected, within one region
// (ref). Each removed old tet (one no new tet keeps) belongs to the cavity
// of the created tet of its region holding its centroid. In a cavity each
// new tet takes the mean of the cavity's old values weighted by the volume
// it shares with each old tet (tet_intersection.h; Omega_h's CONSERVE
// does this within each cavity); then one constant per cavity is added to
// its new tets so their integral is the old tets' integral, to rounding:
// the integral over each cavity, and so over each region (kept tets keep
// their values and volumes), is preserved. The constant is what the
// intersections missed (the created tets' material volume against the
// removed ones': a boundary node's mix lies inside the old mesh, not on
// its curved face); the report gives the largest.
//
// Tets only: the other blocks (boundary triangles, edges) inherit
// (cell_sources.h).

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace pam::transfer {

struct RemapPlan {
  // The created tets (tet block indices of the new mesh) and their cavity.
  std::vector<Index> new_tets;
  std::vector<Index> cavity_of;
  std::vector<double> volume;  // material volume of each
  // Per created tet, the old tets (tet block indices) it overlaps and the volume shared (CSR).
  std::vector<std::int64_t> offsets{0};
  std::vector<Index> old_tets;
  std::vector<double> shared;
  struct Cavity {
    Ref ref = 0;
    std::vector<Index> old_tets;  // removed old tets it holds
    double new_volume = 0, old_volume = 0;
  };
  std::vector<Cavity> cavities;
  std::int64_t old_tets_without_cavity = 0;  // removed, in a region where nothing was created
  std::int64_t cavities_without_old_tets() const {
    std::int64_t n = 0;
    for (const Cavity& c : cavities) n += c.old_tets.empty() ? 1 : 0;
    return n;
  }
};

// Throws BadInput when either mesh has no tets. Does not depend on threads.
RemapPlan conservative_plan(const Mesh& old_mesh, const Mesh& new_mesh, std::span<const Index> element_source,
                            std::span<const double> material_points, int threads);

struct RemapStats {
  double largest_correction = 0;  // |old - remapped| / |old| integral of a cavity, before the constant
  double largest_error = 0;       // |old - new| / (|old| or the cavity's largest |value| x volume), after it
};

// The tets' values of `inherited` (the field on the new elements, every
// element inheriting) replaced by the remap of `in` (on the old elements).
DataArray conservative_cell_array(const DataArray& in, const DataArray& inherited, const RemapPlan& plan,
                                  const Mesh& old_mesh, const Mesh& new_mesh, RemapStats* stats = nullptr);

}  // namespace pam::transfer
