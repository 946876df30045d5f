#include "transfer/node_mixes.h"

namespace pam::transfer {

DataArray mix_point_array(const DataArray& in, const NodeMixes& mixes) {
  DataArray out;
  out.name = in.name;
  out.components = in.components;
  out.integer = in.integer;
  const auto nc = static_cast<std::size_t>(in.components);
  out.values.assign(static_cast<std::size_t>(mixes.size()) * nc, 0.0);
  for (Index n = 0; n < mixes.size(); ++n) {
    const std::span<const Index> from = mixes.nodes_of(n);
    const std::span<const double> w = mixes.weights_of(n);
    double* to = out.values.data() + static_cast<std::size_t>(n) * nc;
    if (in.integer) {
      std::size_t best = 0;
      for (std::size_t k = 1; k < w.size(); ++k)
        if (w[k] > w[best]) best = k;
      for (std::size_t c = 0; c < nc; ++c) to[c] = in.values[static_cast<std::size_t>(from[best]) * nc + c];
      continue;
    }
    for (std::size_t k = 0; k < from.size(); ++k) {
      const double* v = in.values.data() + static_cast<std::size_t>(from[k]) * nc;
      for (std::size_t c = 0; c < nc; ++c) to[c] += w[k] * v[c];
    }
  }
  return out;
}

std::vector<double> mixed_coordinates(const Mesh& old_mesh, const NodeMixes& mixes) {
  DataArray coords;
  coords.components = 3;
  coords.values = old_mesh.coords;
  return mix_point_array(coords, mixes).values;
}

}  // namespace pam::transfer
