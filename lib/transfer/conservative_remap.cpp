#include "transfer/conservative_remap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "core/parallel_chunks.h"
#include "mesh/topology.h"
#include "transfer/bucket_grid.h"
#include "transfer/cell_tets.h"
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

using Box = std::array<double, 6>;

Box box_of(const Tet& t) {
  Box b{};
  for (int d = 0; d < 3; ++d) {
    b[static_cast<std::size_t>(d)] = std::min({t[0][d], t[1][d], t[2][d], t[3][d]});
    b[static_cast<std::size_t>(3 + d)] = std::max({t[0][d], t[1][d], t[2][d], t[3][d]});
  }
  return b;
}

Box merged(const Box& a, const Box& b) {
  return {std::min(a[0], b[0]), std::min(a[1], b[1]), std::min(a[2], b[2]),
          std::max(a[3], b[3]), std::max(a[4], b[4]), std::max(a[5], b[5])};
}

bool overlap(const Box& a, const Box& b) {
  for (int d = 0; d < 3; ++d)
    if (a[static_cast<std::size_t>(d)] > b[static_cast<std::size_t>(3 + d)] ||
        b[static_cast<std::size_t>(d)] > a[static_cast<std::size_t>(3 + d)])
      return false;
  return true;
}

// A cell as its split tets with their boxes, and the box of all.
struct SplitCell {
  std::vector<Tet> tets;
  std::vector<Box> boxes;
  Box box{};
};

SplitCell split_cell(ElementType type, const double* coords, const Index* n) {
  SplitCell c;
  const int count = static_cast<int>(cell_tet_split(type).size());
  for (int k = 0; k < count; ++k) {
    c.tets.push_back(cell_tet(type, coords, n, k));
    c.boxes.push_back(box_of(c.tets.back()));
    c.box = k == 0 ? c.boxes.back() : merged(c.box, c.boxes.back());
  }
  return c;
}

double shared_volume(const SplitCell& a, const SplitCell& b) {
  double v = 0;
  for (std::size_t i = 0; i < a.tets.size(); ++i)
    for (std::size_t j = 0; j < b.tets.size(); ++j)
      if (overlap(a.boxes[i], b.boxes[j])) v += tet_intersection_volume(a.tets[i], b.tets[j]);
  return v;
}

// The new mesh's volume block: its tets, else its hexes.
ElementType volume_type(const Mesh& m) {
  return m.block(ElementType::Tetrahedron).empty() && !m.block(ElementType::Hexahedron).empty() ? ElementType::Hexahedron
                                                                                                : ElementType::Tetrahedron;
}

}  // namespace

RemapPlan conservative_plan(const Mesh& old_mesh, const Mesh& new_mesh, std::span<const Index> element_source,
                            std::span<const double> material_points, int threads) {
  const ElementType type = volume_type(new_mesh);
  const ElementBlock& old_cells = old_mesh.block(type);
  const ElementBlock& new_cells = new_mesh.block(type);
  if (old_cells.empty() || new_cells.empty())
    throw_bad_input("cannot remap conservatively", "", 0,
                    "--cells conservative remaps tets or hexes; the old mesh and the new one need cells of the same type");
  const std::size_t new_offset = new_mesh.cell_offset(type);
  const std::size_t old_offset = old_mesh.cell_offset(type);
  const auto per_cell = static_cast<std::size_t>(nodes_per_element(type));
  RemapPlan plan;
  plan.type = type;

  // Created cells, and which old cells some new cell keeps.
  std::vector<std::uint8_t> old_kept(old_cells.size(), 0);
  std::vector<Index> created;
  for (std::size_t e = 0; e < new_cells.size(); ++e) {
    const Index s = element_source.empty() ? kNoIndex : element_source[new_offset + e];
    if (s == kNoIndex) {
      created.push_back(static_cast<Index>(e));
    } else if (static_cast<std::size_t>(s) >= old_offset && static_cast<std::size_t>(s) < old_offset + old_cells.size()) {
      old_kept[static_cast<std::size_t>(s) - old_offset] = 1;
    }
  }

  // Cavities: created cells joined across their shared faces within a ref.
  std::vector<Index> parent(created.size());
  std::iota(parent.begin(), parent.end(), 0);
  {
    // Sorted face nodes (a triangle's fourth kNoIndex), then the created cell's position.
    std::vector<std::array<Index, 5>> faces;
    faces.reserve(static_cast<std::size_t>(local_side_count(type)) * created.size());
    for (std::size_t i = 0; i < created.size(); ++i) {
      const Index* n = new_cells.element(static_cast<std::size_t>(created[i]));
      for (int k = 0; k < local_side_count(type); ++k) {
        const std::array<std::int8_t, 4>& side = local_side(type, k);
        std::array<Index, 4> f{kNoIndex, kNoIndex, kNoIndex, kNoIndex};
        for (int j = 0; j < 4; ++j)
          if (side[static_cast<std::size_t>(j)] >= 0) f[static_cast<std::size_t>(j)] = n[side[static_cast<std::size_t>(j)]];
        std::sort(f.begin(), f.end());
        faces.push_back({f[0], f[1], f[2], f[3], static_cast<Index>(i)});
      }
    }
    std::sort(faces.begin(), faces.end());
    for (std::size_t k = 1; k < faces.size(); ++k) {
      if (!std::equal(faces[k].begin(), faces[k].begin() + 4, faces[k - 1].begin())) continue;
      const Index a = faces[k - 1][4], b = faces[k][4];
      if (new_cells.refs[static_cast<std::size_t>(created[static_cast<std::size_t>(a)])] !=
          new_cells.refs[static_cast<std::size_t>(created[static_cast<std::size_t>(b)])])
        continue;
      const Index ra = find_root(parent, a), rb = find_root(parent, b);
      if (ra != rb) parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  }
  std::vector<Index> cavity_of_root(created.size(), kNoIndex);
  plan.new_cells = created;
  plan.cavity_of.resize(created.size());
  plan.volume.resize(created.size());
  for (std::size_t i = 0; i < created.size(); ++i) {
    const Index r = find_root(parent, static_cast<Index>(i));
    if (cavity_of_root[static_cast<std::size_t>(r)] == kNoIndex) {
      cavity_of_root[static_cast<std::size_t>(r)] = static_cast<Index>(plan.cavities.size());
      plan.cavities.push_back({new_cells.refs[static_cast<std::size_t>(created[i])], {}, 0, 0});
    }
    const Index c = cavity_of_root[static_cast<std::size_t>(r)];
    plan.cavity_of[i] = c;
    plan.volume[i] = cell_volume(type, material_points.data(), new_cells.element(static_cast<std::size_t>(created[i])));
    plan.cavities[static_cast<std::size_t>(c)].new_volume += plan.volume[i];
  }

  // Each removed old cell into the cavity of the created cell of its ref
  // holding its centroid (in the material frame; located in the created
  // cells' split tets).
  std::vector<Index> old_cavity(old_cells.size(), kNoIndex);
  std::vector<Ref> refs;
  for (Index e : created) refs.push_back(new_cells.refs[static_cast<std::size_t>(e)]);
  std::sort(refs.begin(), refs.end());
  refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  const std::span<const std::array<int, 4>> split = cell_tet_split(type);
  for (Ref ref : refs) {
    Mesh material;
    material.coords.assign(material_points.begin(), material_points.end());
    material.node_refs.assign(new_mesh.node_count(), 0);
    std::vector<std::size_t> position;  // created-list position of each tet of `material`
    for (std::size_t i = 0; i < created.size(); ++i) {
      if (new_cells.refs[static_cast<std::size_t>(created[i])] != ref) continue;
      const Index* n = new_cells.element(static_cast<std::size_t>(created[i]));
      for (const std::array<int, 4>& s : split) {
        const Index tet[4] = {n[s[0]], n[s[1]], n[s[2]], n[s[3]]};
        material.block(ElementType::Tetrahedron).add(tet, ref);
        position.push_back(i);
      }
    }
    const ElementLocator locator(material, ElementType::Tetrahedron);
    std::vector<Index> removed;
    for (std::size_t o = 0; o < old_cells.size(); ++o)
      if (!old_kept[o] && old_cells.refs[o] == ref) removed.push_back(static_cast<Index>(o));
    parallel_chunks(removed.size(), threads, 1024, [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t i = begin; i < end; ++i) {
        const Index* n = old_cells.element(static_cast<std::size_t>(removed[i]));
        double c[3] = {0, 0, 0};
        for (std::size_t k = 0; k < per_cell; ++k)
          for (int d = 0; d < 3; ++d) c[d] += old_mesh.point(n[k])[d] / static_cast<double>(per_cell);
        const Located l = locator.locate(c);
        old_cavity[static_cast<std::size_t>(removed[i])] = plan.cavity_of[position[static_cast<std::size_t>(l.element)]];
      }
    });
  }
  std::vector<Box> old_boxes;
  std::vector<Index> removed_all;
  for (std::size_t o = 0; o < old_cells.size(); ++o) {
    if (old_kept[o]) continue;
    const Index c = old_cavity[o];
    if (c == kNoIndex) {
      ++plan.old_cells_without_cavity;
      continue;
    }
    RemapPlan::Cavity& cav = plan.cavities[static_cast<std::size_t>(c)];
    cav.old_cells.push_back(static_cast<Index>(o));
    cav.old_volume += cell_volume(type, old_mesh.coords.data(), old_cells.element(o));
    old_boxes.push_back(split_cell(type, old_mesh.coords.data(), old_cells.element(o)).box);
    removed_all.push_back(static_cast<Index>(o));
  }
  if (created.empty()) return plan;

  // The volume each created cell shares with each old cell of its cavity.
  std::vector<std::vector<std::pair<Index, double>>> overlaps(created.size());
  if (!removed_all.empty()) {
    const BucketGrid grid(old_boxes, false);
    parallel_chunks(created.size(), threads, 256, [&](std::size_t begin, std::size_t end, int) {
      std::vector<Index> near;
      for (std::size_t i = begin; i < end; ++i) {
        const SplitCell cell = split_cell(type, material_points.data(), new_cells.element(static_cast<std::size_t>(created[i])));
        near.clear();
        grid.for_box(cell.box, [&](Index k) { near.push_back(k); });
        std::sort(near.begin(), near.end());
        near.erase(std::unique(near.begin(), near.end()), near.end());
        for (Index k : near) {
          const Index o = removed_all[static_cast<std::size_t>(k)];
          if (old_cavity[static_cast<std::size_t>(o)] != plan.cavity_of[i]) continue;
          const double v = shared_volume(cell, split_cell(type, old_mesh.coords.data(), old_cells.element(static_cast<std::size_t>(o))));
          if (v > 0) overlaps[i].push_back({o, v});
        }
      }
    });
  }
  for (const auto& list : overlaps) {
    for (const auto& [o, v] : list) {
      plan.old_cells.push_back(o);
      plan.shared.push_back(v);
    }
    plan.offsets.push_back(static_cast<std::int64_t>(plan.old_cells.size()));
  }
  return plan;
}

DataArray conservative_cell_array(const DataArray& in, const DataArray& inherited, const RemapPlan& plan,
                                  const Mesh& old_mesh, const Mesh& new_mesh, RemapStats* stats) {
  DataArray out = inherited;
  const auto nc = static_cast<std::size_t>(in.components);
  const std::size_t new_offset = new_mesh.cell_offset(plan.type);
  const std::size_t old_offset = old_mesh.cell_offset(plan.type);
  const ElementBlock& old_cells = old_mesh.block(plan.type);
  RemapStats st;
  for (std::size_t c = 0; c < nc; ++c) {
    auto old_value = [&](Index o) { return in.values[(old_offset + static_cast<std::size_t>(o)) * nc + c]; };
    std::vector<double> remapped(plan.new_cells.size());
    for (std::size_t i = 0; i < plan.new_cells.size(); ++i) {
      double sum = 0, weight = 0;
      for (std::int64_t k = plan.offsets[i]; k < plan.offsets[i + 1]; ++k) {
        sum += plan.shared[static_cast<std::size_t>(k)] * old_value(plan.old_cells[static_cast<std::size_t>(k)]);
        weight += plan.shared[static_cast<std::size_t>(k)];
      }
      // No overlap (a cavity with no old cells, or one the intersections
      // missed): the inherited value.
      remapped[i] = weight > 0 ? sum / weight : inherited.values[(new_offset + static_cast<std::size_t>(plan.new_cells[i])) * nc + c];
    }
    // Per cavity: the old integral, the remapped one, and the constant that makes them equal.
    std::vector<double> old_integral(plan.cavities.size(), 0), new_integral(plan.cavities.size(), 0),
        scale(plan.cavities.size(), 0);
    for (std::size_t k = 0; k < plan.cavities.size(); ++k)
      for (Index o : plan.cavities[k].old_cells) {
        const double v = cell_volume(plan.type, old_mesh.coords.data(), old_cells.element(static_cast<std::size_t>(o)));
        old_integral[k] += v * old_value(o);
        scale[k] = std::max(scale[k], std::abs(old_value(o)) * plan.cavities[k].old_volume);
      }
    for (std::size_t i = 0; i < plan.new_cells.size(); ++i)
      new_integral[static_cast<std::size_t>(plan.cavity_of[i])] += plan.volume[i] * remapped[i];
    std::vector<double> shift(plan.cavities.size(), 0);
    for (std::size_t k = 0; k < plan.cavities.size(); ++k) {
      const RemapPlan::Cavity& cav = plan.cavities[k];
      if (cav.old_cells.empty() || !(cav.new_volume > 0)) continue;
      shift[k] = (old_integral[k] - new_integral[k]) / cav.new_volume;
      const double ref = std::max(std::abs(old_integral[k]), scale[k]);
      if (ref > 0) st.largest_correction = std::max(st.largest_correction, std::abs(old_integral[k] - new_integral[k]) / ref);
    }
    std::vector<double> after(plan.cavities.size(), 0);
    for (std::size_t i = 0; i < plan.new_cells.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(plan.cavity_of[i]);
      const double v = remapped[i] + shift[k];
      out.values[(new_offset + static_cast<std::size_t>(plan.new_cells[i])) * nc + c] = v;
      after[k] += plan.volume[i] * v;
    }
    for (std::size_t k = 0; k < plan.cavities.size(); ++k) {
      if (plan.cavities[k].old_cells.empty()) continue;
      const double ref = std::max(std::abs(old_integral[k]), scale[k]);
      if (ref > 0) st.largest_error = std::max(st.largest_error, std::abs(old_integral[k] - after[k]) / ref);
    }
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace pam::transfer
