#pragma once
// Carrying fields from an old mesh onto a new one: through the lineage
// between them (pam.lineage/1, the pipeline's OUT/lineage.json), or with
// none by point location (--probe). Point fields through node mixes
// (lineage_mixes.h, probe_mixes.h); cell fields: a kept element keeps its
// value, any other inherits that of the old element holding its centroid
// (cell_sources.h), or, for tets or hexes through a lineage, the
// conservative remap within its cavity (conservative_remap.h). docs/transfer.md.

#include <cstdint>
#include <string>
#include <vector>

#include "lineage/lineage.h"
#include "transfer/conservative_remap.h"
#include "transfer/lineage_mixes.h"
#include "transfer/probe_mixes.h"
#include "transfer/region_integrals.h"

namespace pam::transfer {

// What the elements the lineage did not keep get (conservative_remap.h,
// cell_sources.h).
enum class CellRule { Inherit, Conservative };

struct TransferOptions {
  MergedNodes merged = MergedNodes::Keep;
  CellRule cells = CellRule::Inherit;
  int threads = 1;
};

struct FieldTransfer {
  DataArray field;  // on the new mesh
  bool on_cells = false;
  // Per region; a cell field under CellRule::Conservative is integrated
  // after in the material frame (the new tets at their nodes' material
  // points), where the remap preserves it.
  RegionIntegrals before, after;
  RemapStats remap;  // CellRule::Conservative
};

struct TransferResult {
  std::vector<FieldTransfer> fields;  // point fields, then cell fields, in the order asked
  LineageMixCounts lineage;  // through a lineage
  ProbeCounts probe;         // --probe
  std::int64_t cells_kept = 0, cells_inherited = 0;
  // CellRule::Conservative: cavities, and what could not be conserved.
  std::int64_t cavities = 0, cavities_without_old_cells = 0, old_cells_without_cavity = 0;
  std::int64_t cells_remapped = 0;  // created volume cells given the remap (counted in cells_inherited too)
  ElementType remapped_type = ElementType::Tetrahedron;
};

// `point_fields` and `cell_fields` are arrays on old_mesh's nodes and
// elements (their lengths checked: BadInput naming the array). `l` null:
// --probe (CellRule::Conservative needs a lineage: BadInput). With a lineage that is not the one from old_mesh to new_mesh
// (lineage_misfit), BadInput saying why. Deterministic for any threads.
TransferResult transfer_fields(const Mesh& old_mesh, const Mesh& new_mesh, const lineage::Lineage* l,
                               const std::vector<DataArray>& point_fields, const std::vector<DataArray>& cell_fields,
                               const TransferOptions& options);

}  // namespace pam::transfer
