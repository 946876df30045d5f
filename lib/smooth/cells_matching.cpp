#include "smooth/cells_matching.h"

#include <algorithm>

#include "quality/mesh_quality.h"

namespace pam::smooth {

std::vector<std::uint8_t> cells_matching(const Mesh& mesh, const Requirement& requirement) {
  QualityOptions q;
  q.metrics = {requirement.metric};
  const MeshQuality quality = mesh_quality(mesh, q);
  std::vector<std::uint8_t> cells(mesh.element_count(), 0);
  for (ElementType t : kAllElementTypes) {
    if (requirement.type && *requirement.type != t) continue;  // "hex:..." says nothing of tets
    const std::vector<double>* values = quality.of(t).find(requirement.metric);
    if (!values) continue;
    const std::size_t offset = mesh.cell_offset(t);
    for (std::size_t e = 0; e < values->size(); ++e)
      cells[offset + e] = compare((*values)[e], requirement.op, requirement.bound);
  }
  return cells;
}

std::vector<std::uint8_t> cells_matching_any(const Mesh& mesh, const std::vector<Requirement>& requirements,
                                             int threads, const EarlierFigures* earlier) {
  std::vector<std::uint8_t> cells(mesh.element_count(), 0);
  for (ElementType t : kAllElementTypes) {
    if (mesh.block(t).empty()) continue;
    QualityOptions q;
    q.threads = threads;
    q.types = {t};
    std::vector<const Requirement*> applying;
    for (const Requirement& r : requirements) {
      if (r.type && *r.type != t) continue;
      applying.push_back(&r);
      if (std::find(q.metrics.begin(), q.metrics.end(), r.metric) == q.metrics.end()) q.metrics.push_back(r.metric);
    }
    if (applying.empty()) continue;
    const std::size_t offset = mesh.cell_offset(t);
    const std::size_t count = mesh.block(t).size();
    // Figures of this very mesh (the input's own, as smooth --figures
    // gives them) are compared where they lie: copying them into a
    // MeshQuality first gives the same values.
    std::vector<const double*> in_place;
    for (const Requirement* r : applying)
      if (const double* v = earlier ? figures_in_place(*earlier, mesh, t, r->metric) : nullptr) in_place.push_back(v);
    if (in_place.size() == applying.size()) {
      for (std::size_t k = 0; k < applying.size(); ++k)
        for (std::size_t e = 0; e < count; ++e)
          if (compare(in_place[k][e], applying[k]->op, applying[k]->bound)) cells[offset + e] = 1;
      continue;
    }
    const MeshQuality quality = mesh_quality(mesh, q, "", earlier);
    for (const Requirement* r : applying) {
      const std::vector<double>* values = quality.of(t).find(r->metric);
      if (!values) continue;
      for (std::size_t e = 0; e < values->size(); ++e)
        if (compare((*values)[e], r->op, r->bound)) cells[offset + e] = 1;
    }
  }
  return cells;
}

}  // namespace pam::smooth
