#include "transfer/cell_sources.h"

#include <memory>

#include "core/error.h"
#include "core/parallel_chunks.h"
#include "transfer/element_locator.h"

namespace pam::transfer {

CellSources cell_sources(const Mesh& old_mesh, const Mesh& new_mesh, std::span<const Index> element_source,
                         std::span<const double> node_points, int threads) {
  CellSources out;
  out.source.assign(new_mesh.element_count(), kNoIndex);
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& b = new_mesh.block(t);
    const std::size_t offset = new_mesh.cell_offset(t);
    std::vector<std::size_t> pending;
    for (std::size_t e = 0; e < b.size(); ++e) {
      const Index s = element_source.empty() ? kNoIndex : element_source[offset + e];
      if (s != kNoIndex) {
        out.source[offset + e] = s;
        ++out.kept;
      } else {
        pending.push_back(e);
      }
    }
    if (pending.empty()) continue;
    if (old_mesh.block(t).empty())
      throw_bad_input("cannot inherit cell values", "", 0,
                      std::string("the new mesh has ") + element_type_plural(t) + " the lineage did not keep, and the old mesh has none");
    const ElementLocator locator(old_mesh, t);
    const std::size_t old_offset = old_mesh.cell_offset(t);
    const int k = b.stride();
    parallel_chunks(pending.size(), threads, 2048, [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t i = begin; i < end; ++i) {
        const Index* en = b.element(pending[i]);
        double c[3] = {0, 0, 0};
        for (int j = 0; j < k; ++j)
          for (int d = 0; d < 3; ++d) c[d] += node_points[3 * static_cast<std::size_t>(en[j]) + static_cast<std::size_t>(d)] / k;
        out.source[offset + pending[i]] = static_cast<Index>(old_offset + static_cast<std::size_t>(locator.locate(c).element));
      }
    });
    out.inherited += static_cast<std::int64_t>(pending.size());
  }
  return out;
}

DataArray cell_array_from(const DataArray& in, const CellSources& sources) {
  DataArray out;
  out.name = in.name;
  out.components = in.components;
  out.integer = in.integer;
  const auto nc = static_cast<std::size_t>(in.components);
  out.values.resize(sources.source.size() * nc);
  for (std::size_t e = 0; e < sources.source.size(); ++e)
    for (std::size_t c = 0; c < nc; ++c)
      out.values[e * nc + c] = in.values[static_cast<std::size_t>(sources.source[e]) * nc + c];
  return out;
}

}  // namespace pam::transfer
