#include "transfer/region_integrals.h"

#include <array>
#include <cmath>

#include "geom/vec3.h"
#include "transfer/cell_tets.h"

namespace pam::transfer {

namespace {

double tet_volume(const Mesh& m, Index a, Index b, Index c, Index d) {
  const Vec3 A = to_vec3(m.point(a));
  return std::abs(det3(to_vec3(m.point(b)) - A, to_vec3(m.point(c)) - A, to_vec3(m.point(d)) - A)) / 6;
}

double triangle_area(const Mesh& m, Index a, Index b, Index c) {
  const Vec3 A = to_vec3(m.point(a));
  return norm(cross(to_vec3(m.point(b)) - A, to_vec3(m.point(c)) - A)) / 2;
}

// Calls f(measure, nodes, count) for each simplex of element e's split.
template <class F>
void for_simplices(const Mesh& m, ElementType t, const Index* n, F&& f) {
  switch (t) {
    case ElementType::Tetrahedron: {
      const std::array<Index, 4> s{n[0], n[1], n[2], n[3]};
      f(tet_volume(m, n[0], n[1], n[2], n[3]), s.data(), 4);
      break;
    }
    case ElementType::Triangle: {
      const std::array<Index, 3> s{n[0], n[1], n[2]};
      f(triangle_area(m, n[0], n[1], n[2]), s.data(), 3);
      break;
    }
    case ElementType::Quadrilateral:
      for (const auto& q : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        const std::array<Index, 3> s{n[q[0]], n[q[1]], n[q[2]]};
        f(triangle_area(m, s[0], s[1], s[2]), s.data(), 3);
      }
      break;
    case ElementType::Hexahedron:
      // The split the conservative remap measures a hex by.
      for (const std::array<int, 4>& q : cell_tet_split(ElementType::Hexahedron)) {
        const std::array<Index, 4> s{n[q[0]], n[q[1]], n[q[2]], n[q[3]]};
        f(tet_volume(m, s[0], s[1], s[2], s[3]), s.data(), 4);
      }
      break;
    case ElementType::Edge: break;
  }
}

std::vector<ElementType> top_types(const Mesh& m) {
  const int dim = m.top_dimension();
  std::vector<ElementType> out;
  for (ElementType t : kAllElementTypes)
    if (element_dimension(t) == dim && !m.block(t).empty()) out.push_back(t);
  return out;
}

}  // namespace

RegionIntegrals point_field_integrals(const Mesh& mesh, const DataArray& field) {
  RegionIntegrals out;
  const auto nc = static_cast<std::size_t>(field.components);
  for (ElementType t : top_types(mesh)) {
    const ElementBlock& b = mesh.block(t);
    for (std::size_t e = 0; e < b.size(); ++e) {
      std::vector<double>& sum = out[b.refs[e]];
      sum.resize(nc, 0.0);
      for_simplices(mesh, t, b.element(e), [&](double measure, const Index* s, int k) {
        for (std::size_t c = 0; c < nc; ++c) {
          double mean = 0;
          for (int i = 0; i < k; ++i) mean += field.values[static_cast<std::size_t>(s[i]) * nc + c];
          sum[c] += measure * mean / k;
        }
      });
    }
  }
  return out;
}

RegionIntegrals cell_field_integrals(const Mesh& mesh, const DataArray& field) {
  RegionIntegrals out;
  const auto nc = static_cast<std::size_t>(field.components);
  for (ElementType t : top_types(mesh)) {
    const ElementBlock& b = mesh.block(t);
    const std::size_t offset = mesh.cell_offset(t);
    for (std::size_t e = 0; e < b.size(); ++e) {
      std::vector<double>& sum = out[b.refs[e]];
      sum.resize(nc, 0.0);
      double measure = 0;
      for_simplices(mesh, t, b.element(e), [&](double m, const Index*, int) { measure += m; });
      for (std::size_t c = 0; c < nc; ++c) sum[c] += measure * field.values[(offset + e) * nc + c];
    }
  }
  return out;
}

}  // namespace pam::transfer
