#include "transfer/conservative_remap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "core/parallel_chunks.h"
#include "transfer/bucket_grid.h"
#include "transfer/element_locator.h"
#include "transfer/tet_intersection.h"

namespace pam::transfer {

namespace {

Index find_root(std::vector<Index>& parent, Index a) {
  while (parent[static_cast<std::size_t>(a)] != a) {
    parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    a = parent[static_cast<std::size_t>(a)];
  }
  return a;
}

Tet tet_at(const double* coords, const Index* n) {
  Tet t;
  for (int k = 0; k < 4; ++k) t[static_cast<std::size_t>(k)] = to_vec3(coords + 3 * static_cast<std::size_t>(n[k]));
  return t;
}

std::array<double, 6> box_of(const Tet& t) {
  std::array<double, 6> b{};
  for (int d = 0; d < 3; ++d) {
    b[static_cast<std::size_t>(d)] = std::min({t[0][d], t[1][d], t[2][d], t[3][d]});
    b[static_cast<std::size_t>(3 + d)] = std::max({t[0][d], t[1][d], t[2][d], t[3][d]});
  }
  return b;
}

}  // namespace

RemapPlan conservative_plan(const Mesh& old_mesh, const Mesh& new_mesh, std::span<const Index> element_source,
                            std::span<const double> material_points, int threads) {
  const ElementBlock& old_tets = old_mesh.block(ElementType::Tetrahedron);
  const ElementBlock& new_tets = new_mesh.block(ElementType::Tetrahedron);
  if (old_tets.empty() || new_tets.empty())
    throw_bad_input("cannot remap conservatively", "", 0, "--cells conservative remaps tets; a mesh has none");
  const std::size_t new_offset = new_mesh.cell_offset(ElementType::Tetrahedron);
  const std::size_t old_offset = old_mesh.cell_offset(ElementType::Tetrahedron);
  RemapPlan plan;

  // Created tets, and which old tets some new tet keeps.
  std::vector<std::uint8_t> old_kept(old_tets.size(), 0);
  std::vector<Index> created;
  for (std::size_t e = 0; e < new_tets.size(); ++e) {
    const Index s = element_source.empty() ? kNoIndex : element_source[new_offset + e];
    if (s == kNoIndex) {
      created.push_back(static_cast<Index>(e));
    } else if (static_cast<std::size_t>(s) >= old_offset && static_cast<std::size_t>(s) < old_offset + old_tets.size()) {
      old_kept[static_cast<std::size_t>(s) - old_offset] = 1;
    }
  }

  // Cavities: created tets joined across their shared faces within a ref.
  std::vector<Index> parent(created.size());
  std::iota(parent.begin(), parent.end(), 0);
  {
    std::vector<std::array<Index, 4>> faces;  // sorted face nodes, then the created tet's position
    faces.reserve(4 * created.size());
    for (std::size_t i = 0; i < created.size(); ++i) {
      const Index* n = new_tets.element(static_cast<std::size_t>(created[i]));
      for (int skip = 0; skip < 4; ++skip) {
        std::array<Index, 3> f{};
        int at = 0;
        for (int k = 0; k < 4; ++k)
          if (k != skip) f[static_cast<std::size_t>(at++)] = n[k];
        std::sort(f.begin(), f.end());
        faces.push_back({f[0], f[1], f[2], static_cast<Index>(i)});
      }
    }
    std::sort(faces.begin(), faces.end());
    for (std::size_t k = 1; k < faces.size(); ++k) {
      if (faces[k][0] != faces[k - 1][0] || faces[k][1] != faces[k - 1][1] || faces[k][2] != faces[k - 1][2]) continue;
      const Index a = faces[k - 1][3], b = faces[k][3];
      if (new_tets.refs[static_cast<std::size_t>(created[static_cast<std::size_t>(a)])] !=
          new_tets.refs[static_cast<std::size_t>(created[static_cast<std::size_t>(b)])])
        continue;
      const Index ra = find_root(parent, a), rb = find_root(parent, b);
      if (ra != rb) parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  }
  std::vector<Index> cavity_of_root(created.size(), kNoIndex);
  plan.new_tets = created;
  plan.cavity_of.resize(created.size());
  plan.volume.resize(created.size());
  for (std::size_t i = 0; i < created.size(); ++i) {
    const Index r = find_root(parent, static_cast<Index>(i));
    if (cavity_of_root[static_cast<std::size_t>(r)] == kNoIndex) {
      cavity_of_root[static_cast<std::size_t>(r)] = static_cast<Index>(plan.cavities.size());
      plan.cavities.push_back({new_tets.refs[static_cast<std::size_t>(created[i])], {}, 0, 0});
    }
    const Index c = cavity_of_root[static_cast<std::size_t>(r)];
    plan.cavity_of[i] = c;
    plan.volume[i] = tet_volume(tet_at(material_points.data(), new_tets.element(static_cast<std::size_t>(created[i]))));
    plan.cavities[static_cast<std::size_t>(c)].new_volume += plan.volume[i];
  }

  // Each removed old tet into the cavity of the created tet of its ref
  // holding its centroid (in the material frame).
  std::vector<Index> old_cavity(old_tets.size(), kNoIndex);
  std::vector<Ref> refs;
  for (Index e : created) refs.push_back(new_tets.refs[static_cast<std::size_t>(e)]);
  std::sort(refs.begin(), refs.end());
  refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  for (Ref ref : refs) {
    Mesh material;
    material.coords.assign(material_points.begin(), material_points.end());
    material.node_refs.assign(new_mesh.node_count(), 0);
    std::vector<std::size_t> position;  // created-list position of each tet of `material`
    for (std::size_t i = 0; i < created.size(); ++i)
      if (new_tets.refs[static_cast<std::size_t>(created[i])] == ref) {
        material.block(ElementType::Tetrahedron).add(new_tets.element(static_cast<std::size_t>(created[i])), ref);
        position.push_back(i);
      }
    const ElementLocator locator(material, ElementType::Tetrahedron);
    std::vector<Index> removed;
    for (std::size_t o = 0; o < old_tets.size(); ++o)
      if (!old_kept[o] && old_tets.refs[o] == ref) removed.push_back(static_cast<Index>(o));
    parallel_chunks(removed.size(), threads, 1024, [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t i = begin; i < end; ++i) {
        const Index* n = old_tets.element(static_cast<std::size_t>(removed[i]));
        double c[3] = {0, 0, 0};
        for (int k = 0; k < 4; ++k)
          for (int d = 0; d < 3; ++d) c[d] += old_mesh.point(n[k])[d] / 4;
        const Located l = locator.locate(c);
        old_cavity[static_cast<std::size_t>(removed[i])] = plan.cavity_of[position[static_cast<std::size_t>(l.element)]];
      }
    });
  }
  std::vector<std::array<double, 6>> old_boxes;
  std::vector<Index> removed_all;
  for (std::size_t o = 0; o < old_tets.size(); ++o) {
    if (old_kept[o]) continue;
    const Index c = old_cavity[o];
    if (c == kNoIndex) {
      ++plan.old_tets_without_cavity;
      continue;
    }
    RemapPlan::Cavity& cav = plan.cavities[static_cast<std::size_t>(c)];
    cav.old_tets.push_back(static_cast<Index>(o));
    const Tet t = tet_at(old_mesh.coords.data(), old_tets.element(o));
    cav.old_volume += tet_volume(t);
    old_boxes.push_back(box_of(t));
    removed_all.push_back(static_cast<Index>(o));
  }
  if (created.empty()) return plan;

  // The volume each created tet shares with each old tet of its cavity.
  std::vector<std::vector<std::pair<Index, double>>> overlaps(created.size());
  if (!removed_all.empty()) {
    const BucketGrid grid(old_boxes, false);
    parallel_chunks(created.size(), threads, 256, [&](std::size_t begin, std::size_t end, int) {
      std::vector<Index> near;
      for (std::size_t i = begin; i < end; ++i) {
        const Tet t = tet_at(material_points.data(), new_tets.element(static_cast<std::size_t>(created[i])));
        near.clear();
        grid.for_box(box_of(t), [&](Index k) { near.push_back(k); });
        std::sort(near.begin(), near.end());
        near.erase(std::unique(near.begin(), near.end()), near.end());
        for (Index k : near) {
          const Index o = removed_all[static_cast<std::size_t>(k)];
          if (old_cavity[static_cast<std::size_t>(o)] != plan.cavity_of[i]) continue;
          const double v = tet_intersection_volume(t, tet_at(old_mesh.coords.data(), old_tets.element(static_cast<std::size_t>(o))));
          if (v > 0) overlaps[i].push_back({o, v});
        }
      }
    });
  }
  for (const auto& list : overlaps) {
    for (const auto& [o, v] : list) {
      plan.old_tets.push_back(o);
      plan.shared.push_back(v);
    }
    plan.offsets.push_back(static_cast<std::int64_t>(plan.old_tets.size()));
  }
  return plan;
}

DataArray conservative_cell_array(const DataArray& in, const DataArray& inherited, const RemapPlan& plan,
                                  const Mesh& old_mesh, const Mesh& new_mesh, RemapStats* stats) {
  DataArray out = inherited;
  const auto nc = static_cast<std::size_t>(in.components);
  const std::size_t new_offset = new_mesh.cell_offset(ElementType::Tetrahedron);
  const std::size_t old_offset = old_mesh.cell_offset(ElementType::Tetrahedron);
  RemapStats st;
  for (std::size_t c = 0; c < nc; ++c) {
    auto old_value = [&](Index o) { return in.values[(old_offset + static_cast<std::size_t>(o)) * nc + c]; };
    std::vector<double> remapped(plan.new_tets.size());
    for (std::size_t i = 0; i < plan.new_tets.size(); ++i) {
      double sum = 0, weight = 0;
      for (std::int64_t k = plan.offsets[i]; k < plan.offsets[i + 1]; ++k) {
        sum += plan.shared[static_cast<std::size_t>(k)] * old_value(plan.old_tets[static_cast<std::size_t>(k)]);
        weight += plan.shared[static_cast<std::size_t>(k)];
      }
      // No overlap (a cavity with no old tets, or one the intersections
      // missed): the inherited value.
      remapped[i] = weight > 0 ? sum / weight : inherited.values[(new_offset + static_cast<std::size_t>(plan.new_tets[i])) * nc + c];
    }
    // Per cavity: the old integral, the remapped one, and the constant that makes them equal.
    std::vector<double> old_integral(plan.cavities.size(), 0), new_integral(plan.cavities.size(), 0),
        scale(plan.cavities.size(), 0);
    for (std::size_t k = 0; k < plan.cavities.size(); ++k)
      for (Index o : plan.cavities[k].old_tets) {
        const double v =
            tet_volume(tet_at(old_mesh.coords.data(), old_mesh.block(ElementType::Tetrahedron).element(static_cast<std::size_t>(o))));
        old_integral[k] += v * old_value(o);
        scale[k] = std::max(scale[k], std::abs(old_value(o)) * plan.cavities[k].old_volume);
      }
    for (std::size_t i = 0; i < plan.new_tets.size(); ++i)
      new_integral[static_cast<std::size_t>(plan.cavity_of[i])] += plan.volume[i] * remapped[i];
    std::vector<double> shift(plan.cavities.size(), 0);
    for (std::size_t k = 0; k < plan.cavities.size(); ++k) {
      const RemapPlan::Cavity& cav = plan.cavities[k];
      if (cav.old_tets.empty() || !(cav.new_volume > 0)) continue;
      shift[k] = (old_integral[k] - new_integral[k]) / cav.new_volume;
      const double ref = std::max(std::abs(old_integral[k]), scale[k]);
      if (ref > 0) st.largest_correction = std::max(st.largest_correction, std::abs(old_integral[k] - new_integral[k]) / ref);
    }
    std::vector<double> after(plan.cavities.size(), 0);
    for (std::size_t i = 0; i < plan.new_tets.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(plan.cavity_of[i]);
      const double v = remapped[i] + shift[k];
      out.values[(new_offset + static_cast<std::size_t>(plan.new_tets[i])) * nc + c] = v;
      after[k] += plan.volume[i] * v;
    }
    for (std::size_t k = 0; k < plan.cavities.size(); ++k) {
      if (plan.cavities[k].old_tets.empty()) continue;
      const double ref = std::max(std::abs(old_integral[k]), scale[k]);
      if (ref > 0) st.largest_error = std::max(st.largest_error, std::abs(old_integral[k] - after[k]) / ref);
    }
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace pam::transfer
