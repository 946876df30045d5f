#include "packing/spacing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "mesh/topology.h"
#include "packing/local_feature_size.h"
#include "size/local_edge_length.h"
#include "size/size_field.h"
#include "size/size_gradation.h"

namespace pam::packing {

std::vector<double> own_spacing(const Mesh& mesh) {
  const ElementSet top = top_elements(mesh);
  if (top.empty() || top.dimension() < 2)
    throw_bad_input("cannot measure the mesh's spacing", "", 0, "it has no triangles or tetrahedra");
  std::vector<double> h = sizing::local_edge_length_along_boundary(mesh);
  double total = 0;
  std::size_t measured = 0;
  for (double s : h)
    if (s > 0 && std::isfinite(s)) total += s, ++measured;
  if (measured == 0) throw_bad_input("cannot measure the mesh's spacing", "", 0, "all its edges have length 0");
  // A node on no element (a construction point) bounds no edge: any size does.
  for (double& s : h)
    if (!(s > 0) || !std::isfinite(s)) s = total / static_cast<double>(measured);
  return h;
}

Spacing spacing(const Mesh& mesh, const MeshModel* model, const SpacingSource& source) {
  const int given = (source.size > 0) + !source.size_map.empty() + (source.size_from != nullptr);
  if (given == 0)
    throw_bad_input("cannot pack", "", 0, "no spacing: give --size, --size-field, --size-array or --size-from");
  if (given > 1) throw_bad_input("cannot pack", "", 0, "give one spacing: --size, a size map or --size-from");
  Spacing s;
  if (source.size > 0) {
    s.numerical.assign(mesh.node_count(), source.size);
  } else if (!source.size_map.empty()) {
    s.numerical = sizing::sizes_to_meet(mesh, source.size_map);
  } else {
    if (source.size_from->node_count() != mesh.node_count())
      throw_bad_input("cannot pack", "", 0,
                      "the mesh to take the spacing from has " + std::to_string(source.size_from->node_count()) +
                          " nodes and the mesh " + std::to_string(mesh.node_count()) +
                          "; --size-from needs the mesh the input was copied from (the same node ids)");
    s.numerical = own_spacing(*source.size_from);
  }
  s.feature.assign(mesh.node_count(), std::numeric_limits<double>::infinity());
  if (model) {
    const LocalFeatureSize lfs(*model);
    s.feature_samples = static_cast<std::int64_t>(lfs.samples().size());
    // Past nsf_e(x), lfs(x) leaves min(lfs, nsf_e) at x as it is, and the
    // Lipschitz limit from x starts from that minimum: the search stops there.
    s.feature = local_feature_size_at_boundary(mesh, lfs, s.numerical);
  }
  s.gns.resize(mesh.node_count());
  for (std::size_t n = 0; n < s.gns.size(); ++n) {
    s.gns[n] = std::min(s.numerical[n], s.feature[n]);
    if (s.feature[n] < s.numerical[n]) ++s.feature_bound;
  }
  s.limited = sizing::limit_size_gradation(mesh, 2.0, s.gns);
  return s;
}

}  // namespace pam::packing
