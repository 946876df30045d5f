#pragma once
// A field's integral over each region (the ref of the top-dimensional
// elements): a cell field is constant on each element (value x measure), a
// point field linear on each simplex (measure x mean of its nodes' values;
// quads and hexes by their simplex splits). What the transfer report puts
// before and after, per component.

#include <map>
#include <vector>

#include "mesh/mesh.h"

namespace pam::transfer {

// ref -> one integral per component.
using RegionIntegrals = std::map<Ref, std::vector<double>>;

RegionIntegrals point_field_integrals(const Mesh& mesh, const DataArray& field);
RegionIntegrals cell_field_integrals(const Mesh& mesh, const DataArray& field);

}  // namespace pam::transfer
