#include "transfer/transfer.h"

#include <optional>

#include "core/error.h"
#include "transfer/cell_sources.h"
#include "transfer/node_mixes.h"

namespace pam::transfer {

namespace {

void check_length(const DataArray& a, std::size_t tuples, const char* of) {
  if (a.components < 1 || a.values.size() != tuples * static_cast<std::size_t>(a.components))
    throw_bad_input("cannot transfer", "", 0,
                    "field '" + printable(a.name) + "' has " + std::to_string(a.values.size()) + " values; " +
                        std::to_string(tuples) + " " + of + " of " + std::to_string(a.components) +
                        " components need " + std::to_string(tuples * static_cast<std::size_t>(std::max(a.components, 1))));
}

}  // namespace

TransferResult transfer_fields(const Mesh& old_mesh, const Mesh& new_mesh, const lineage::Lineage* l,
                               const std::vector<DataArray>& point_fields, const std::vector<DataArray>& cell_fields,
                               const TransferOptions& options) {
  for (const DataArray& a : point_fields) check_length(a, old_mesh.node_count(), "nodes");
  for (const DataArray& a : cell_fields) check_length(a, old_mesh.element_count(), "elements");
  if (!l && options.cells == CellRule::Conservative && !cell_fields.empty())
    throw_bad_input("cannot remap conservatively", "", 0, "--cells conservative needs a lineage (its cavities)");
  if (l) {
    if (const std::string why = lineage_misfit(*l, old_mesh, new_mesh); !why.empty())
      throw_bad_input("the lineage does not describe these meshes", "", 0, why);
  }
  TransferResult r;
  NodeMixes mixes = l ? lineage_mixes(*l, options.merged, &r.lineage)
                      : probe_mixes(old_mesh, new_mesh, options.threads, &r.probe);
  for (const DataArray& a : point_fields) {
    FieldTransfer f;
    f.field = mix_point_array(a, mixes);
    f.before = point_field_integrals(old_mesh, a);
    f.after = point_field_integrals(new_mesh, f.field);
    r.fields.push_back(std::move(f));
  }
  if (!cell_fields.empty()) {
    // Where the new nodes' values come from in the old mesh: their
    // material points through a lineage, their own positions when probed.
    const std::vector<double> points = l ? mixed_coordinates(old_mesh, mixes) : new_mesh.coords;
    const CellSources sources =
        cell_sources(old_mesh, new_mesh, l ? std::span<const Index>(l->element_source) : std::span<const Index>(), points,
                     options.threads);
    r.cells_kept = sources.kept;
    r.cells_inherited = sources.inherited;
    std::optional<RemapPlan> plan;
    Mesh material;
    if (options.cells == CellRule::Conservative) {
      plan = conservative_plan(old_mesh, new_mesh, l->element_source, points, options.threads);
      r.cavities = static_cast<std::int64_t>(plan->cavities.size());
      r.cavities_without_old_cells = plan->cavities_without_old_cells();
      r.old_cells_without_cavity = plan->old_cells_without_cavity;
      r.cells_remapped = static_cast<std::int64_t>(plan->new_cells.size());
      r.remapped_type = plan->type;
      material = new_mesh;
      material.coords = points;
    }
    for (const DataArray& a : cell_fields) {
      FieldTransfer f;
      f.on_cells = true;
      f.field = cell_array_from(a, sources);
      if (plan) f.field = conservative_cell_array(a, f.field, *plan, old_mesh, new_mesh, &f.remap);
      f.before = cell_field_integrals(old_mesh, a);
      f.after = cell_field_integrals(plan ? material : new_mesh, f.field);
      r.fields.push_back(std::move(f));
    }
  }
  return r;
}

}  // namespace pam::transfer
