#include "vt/vt_rebase.h"

#include <set>

#include "core/error.h"

namespace pam {

VirtualTopology rebase_virtual_topology(const MeshModel& old_mm, const EntityCorrespondence& c) {
  if (!c.complete) throw_internal("rebase_virtual_topology needs a complete correspondence");
  const VirtualTopology& old_vt = old_mm.virtual_topology();
  const DesignModel& old_design = old_mm.design();
  auto to_new = [&](int dim, int id) { return c.old_to_new[dim].at(id); };
  VirtualTopology vt;
  vt.mesh_size = old_vt.mesh_size;
  std::set<EntityKey> named;
  for (const VirtualEntity& ve : old_vt.entities) {
    VirtualEntity ne = ve;
    if (ve.split_of) {
      ne.split_of = to_new(ve.dim + 1, *ve.split_of);
    } else {
      for (int& m : ne.of) {
        named.insert({ve.dim, m});
        m = to_new(ve.dim, m);
      }
    }
    vt.entities.push_back(std::move(ne));
  }
  for (int dim = 0; dim <= 3; ++dim)
    for (int id : old_design.ids(dim)) {
      EntityKey key{dim, id};
      if (named.count(key) || old_mm.absorbed_into(key) != key) continue;
      int new_id = to_new(dim, id);
      if (new_id != id)
        vt.entities.push_back({dim, id, {new_id}, {}, std::string("design ") + entity_dim_name(dim) + " " + std::to_string(new_id) +
                                                          " of the new model"});
    }
  for (const SuppressedFeature& sf : old_vt.suppressed) {
    SuppressedFeature ns = sf;
    ns.id = to_new(sf.dim, sf.id);
    vt.suppressed.push_back(ns);
  }
  return vt;
}

}  // namespace pam
