#include "lineage/insertion_weights.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace pam::lineage {

namespace {

template <std::size_t N>
NodeWeights clamped(const Index* nodes, const std::array<double, N>& w) {
  NodeWeights out;
  out.count = static_cast<int>(N);
  double sum = 0;
  for (std::size_t k = 0; k < N; ++k) {
    out.nodes[k] = nodes[k];
    out.weights[k] = std::isfinite(w[k]) ? std::max(0.0, w[k]) : 0.0;
    sum += out.weights[k];
  }
  for (std::size_t k = 0; k < N; ++k)
    out.weights[k] = sum > 0 ? out.weights[k] / sum : 1.0 / static_cast<double>(N);
  return out;
}

}  // namespace

NodeWeights input_weights(const Insertion& l, const Mesh& input) {
  if (l.kind == InsertionKind::BoundaryEdge && l.edge[0] != kNoIndex && l.edge[1] != kNoIndex) {
    const double t = std::clamp(std::isfinite(l.edge_parameter) ? l.edge_parameter : 0.5, 0.0, 1.0);
    return clamped<2>(l.edge.data(), std::array<double, 2>{1 - t, t});
  }
  // A tet mesh's boundary-face node by its tet too: a split face piece can
  // span several input triangles (their chord, on a curved face), so the
  // node may lie on none of them, and the tet the walk found holds it more
  // often: a linear field is reproduced at many more face nodes by tet
  // weights than by triangle weights (docs/refine.md).
  const ElementBlock& tets = input.block(ElementType::Tetrahedron);
  if (l.tet != kNoIndex && static_cast<std::size_t>(l.tet) < tets.size())
    return clamped<4>(tets.element(static_cast<std::size_t>(l.tet)), l.tet_barycentric);
  const ElementBlock& tris = input.block(ElementType::Triangle);
  if (l.triangle != kNoIndex && static_cast<std::size_t>(l.triangle) < tris.size())
    return clamped<3>(tris.element(static_cast<std::size_t>(l.triangle)), l.triangle_barycentric);
  throw_internal("new node " + std::to_string(l.node) + " has no input simplex in its lineage");
}

double interpolate(const NodeWeights& w, std::span<const double> values, int components, int component) {
  double v = 0;
  for (int k = 0; k < w.count; ++k)
    v += w.weights[static_cast<std::size_t>(k)] *
         values[static_cast<std::size_t>(w.nodes[static_cast<std::size_t>(k)]) * static_cast<std::size_t>(components) +
                static_cast<std::size_t>(component)];
  return v;
}

void interpolate_point_data(Mesh& out, const Mesh& input, std::span<const Insertion> lineage) {
  if (out.point_data.empty()) return;
  for (const Insertion& l : lineage) {
    const NodeWeights w = input_weights(l, input);
    for (DataArray& a : out.point_data) {
      const std::size_t at = static_cast<std::size_t>(l.node) * static_cast<std::size_t>(a.components);
      if (a.integer) {
        // A label or an id does not blend: the node with the largest weight gives it.
        const int k = static_cast<int>(std::max_element(w.weights.begin(), w.weights.begin() + w.count) - w.weights.begin());
        const std::size_t from = static_cast<std::size_t>(w.nodes[static_cast<std::size_t>(k)]) *
                                 static_cast<std::size_t>(a.components);
        for (int c = 0; c < a.components; ++c)
          a.values[at + static_cast<std::size_t>(c)] = a.values[from + static_cast<std::size_t>(c)];
        continue;
      }
      for (int c = 0; c < a.components; ++c)
        a.values[at + static_cast<std::size_t>(c)] = interpolate(w, a.values, a.components, c);
    }
  }
}

}  // namespace pam::lineage
