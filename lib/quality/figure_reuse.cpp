#include "quality/figure_reuse.h"

#include <algorithm>

namespace pam {

std::vector<std::uint8_t> nodes_in_place(const Mesh& mesh, const Mesh& earlier) {
  std::vector<std::uint8_t> in_place(mesh.node_count(), 0);
  const std::size_t shared = std::min(mesh.node_count(), earlier.node_count());
  for (std::size_t n = 0; n < shared; ++n) {
    const double* p = mesh.point(static_cast<Index>(n));
    const double* q = earlier.point(static_cast<Index>(n));
    in_place[n] = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  }
  return in_place;
}

std::vector<std::size_t> figure_sources(const Mesh& mesh, const Mesh& earlier, ElementType t,
                                        const std::vector<std::uint8_t>& in_place) {
  const ElementBlock& block = mesh.block(t);
  const ElementBlock& old_block = earlier.block(t);
  std::vector<std::size_t> source(block.size(), kNotReused);
  if (block.empty() || old_block.empty()) return source;
  const int stride = block.stride();
  auto all_in_place = [&](const Index* nodes) {
    for (int k = 0; k < stride; ++k)
      if (!in_place[static_cast<std::size_t>(nodes[k])]) return false;
    return true;
  };
  if (block.nodes == old_block.nodes) {
    for (std::size_t e = 0; e < block.size(); ++e)
      if (all_in_place(block.element(e))) source[e] = e;
    return source;
  }
  // Earlier elements filed under their lowest node (only nodes in place can
  // match, and those are below both node counts).
  const std::size_t shared = std::min(mesh.node_count(), earlier.node_count());
  auto lowest = [&](const Index* v) { return *std::min_element(v, v + stride); };
  auto valid = [&](const Index* v) {
    return std::all_of(v, v + stride, [&](Index n) { return n >= 0 && static_cast<std::size_t>(n) < shared; });
  };
  std::vector<std::size_t> offsets(shared + 1, 0);
  for (std::size_t e = 0; e < old_block.size(); ++e) {
    const Index* v = old_block.element(e);
    if (valid(v)) ++offsets[static_cast<std::size_t>(lowest(v)) + 1];
  }
  for (std::size_t n = 0; n < shared; ++n) offsets[n + 1] += offsets[n];
  std::vector<std::size_t> filed(offsets.back());
  std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t e = 0; e < old_block.size(); ++e) {
    const Index* v = old_block.element(e);
    if (valid(v)) filed[fill[static_cast<std::size_t>(lowest(v))]++] = e;
  }
  for (std::size_t e = 0; e < block.size(); ++e) {
    const Index* v = block.element(e);
    if (!all_in_place(v)) continue;  // in place implies below `shared`
    const auto low = static_cast<std::size_t>(lowest(v));
    for (std::size_t i = offsets[low]; i < offsets[low + 1]; ++i) {
      const Index* u = old_block.element(filed[i]);
      if (std::equal(v, v + stride, u)) {
        source[e] = filed[i];
        break;
      }
    }
  }
  return source;
}

}  // namespace pam
