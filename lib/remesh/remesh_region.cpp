#include "remesh/remesh_region.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "coarsen/coarsen.h"
#include "core/error.h"
#include "geom/predicates.h"
#include "mesh/compact_nodes.h"
#include "quality/simplex_metrics.h"
#include "refine/tetgen_child.h"
#include "remesh/fill_hole.h"
#include "remesh/part_locator.h"
#include "remesh/model_surface.h"
#include "remesh/region.h"
#include "remesh/surface_crossings.h"
#include "remesh/surface_remesh.h"
#include "remesh/tet_faces.h"
#include "simplex/simplex_geometry.h"

namespace pam::remesh {

namespace {

double distance(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The size wanted at each node: the mean length of its edges in the kept
// tets; at a node with none (on the model's boundary inside the region),
// that of its edges in the region's surface triangles.
std::vector<double> node_sizes(const Mesh& mesh, const Region& region) {
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  std::vector<double> sum(mesh.node_count(), 0), count(mesh.node_count(), 0);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (region.in_region[t]) continue;
    const Index* v = tets.element(t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const double l = distance(mesh.point(v[i]), mesh.point(v[j]));
        sum[static_cast<std::size_t>(v[i])] += l;
        sum[static_cast<std::size_t>(v[j])] += l;
        ++count[static_cast<std::size_t>(v[i])];
        ++count[static_cast<std::size_t>(v[j])];
      }
  }
  std::vector<double> surface_sum(mesh.node_count(), 0), surface_count(mesh.node_count(), 0);
  for (const RegionPart& p : region.parts)
    for (const auto& f : p.surface)
      for (int i = 0; i < 3; ++i) {
        const Index a = f[static_cast<std::size_t>(i)], b = f[static_cast<std::size_t>((i + 1) % 3)];
        const double l = distance(mesh.point(a), mesh.point(b));
        surface_sum[static_cast<std::size_t>(a)] += l;
        surface_sum[static_cast<std::size_t>(b)] += l;
        ++surface_count[static_cast<std::size_t>(a)];
        ++surface_count[static_cast<std::size_t>(b)];
      }
  std::vector<double> size(mesh.node_count(), 0);
  for (std::size_t v = 0; v < size.size(); ++v)
    size[v] = count[v] > 0 ? sum[v] / count[v] : surface_count[v] > 0 ? surface_sum[v] / surface_count[v] : 0;
  return size;
}

struct Attempt {
  Region region;
  SurfaceRemesh surface;  // its mesh is the one filled when it changed
  std::vector<HoleFilling> fillings;  // per part
  std::string failure;
  int layers = 0;
  bool whole = false;        // widened to the whole mesh (RemeshOptions::whole_above)
  std::int64_t failing = 0;  // new tets that fail the bounds, and triangles left over the bound in the region
  bool hopeless = false;     // a larger region cannot do better
  bool from_model_surface = false;  // the whole mesh inside the model's surface (model_surface.h)
  std::int64_t model_surface_collapses = 0;
};

bool fails(const double* a, const double* b, const double* c, const double* d, double radius_edge, double min_dihedral) {
  if (orient3d(a, b, c, d) != Sign::Positive) return true;
  const TetMetrics m = tet_metrics(a, b, c, d);
  return m.radius_edge > radius_edge || (min_dihedral > 0 && m.min_dihedral < min_dihedral);
}

// The pairs of the mesh's triangle elements that cross (surface_crossings.h):
// the copy's boundary folding through the part where a change moved it far
// (revolve xlarge: chords of a cylinder stretched over 60 degrees).
struct BoundaryCrossings {
  std::vector<std::array<Index, 3>> triangles;  // the crossing triangles' nodes, sorted
  std::size_t pairs = 0;
  std::array<double, 3> first{};  // a node of the first pair
};

BoundaryCrossings boundary_crossings(const Mesh& mesh) {
  const ElementBlock& tb = mesh.block(ElementType::Triangle);
  std::vector<std::array<Index, 3>> tris(tb.size());
  for (std::size_t e = 0; e < tb.size(); ++e) tris[e] = {tb.element(e)[0], tb.element(e)[1], tb.element(e)[2]};
  BoundaryCrossings b;
  const auto pairs = surface_crossings(mesh, tris);
  b.pairs = pairs.size();
  for (const auto& [i, j] : pairs) {
    b.triangles.push_back(sorted_face(tris[i]));
    b.triangles.push_back(sorted_face(tris[j]));
  }
  std::sort(b.triangles.begin(), b.triangles.end());
  b.triangles.erase(std::unique(b.triangles.begin(), b.triangles.end()), b.triangles.end());
  if (!pairs.empty()) {
    const double* p = mesh.point(tris[pairs.front().first][0]);
    b.first = {p[0], p[1], p[2]};
  }
  return b;
}

// Whether a crossing triangle bounds the region: then every region around
// it has that fold in its surface, whatever its size, and no filling can
// be made (the surface remesh splits only what is over its bounds, and
// keeps the nodes it has).
bool region_meets_crossing(const Region& region, const BoundaryCrossings& b) {
  if (b.triangles.empty()) return false;
  for (const RegionPart& p : region.parts)
    for (const auto* list : {&p.surface, &p.embedded})
      for (const auto& f : *list)
        if (std::binary_search(b.triangles.begin(), b.triangles.end(), sorted_face(f))) return true;
  return false;
}

// Each part of the attempt's region filled (fill_hole.h) inside the
// attempt's surface, the new tets that fail the bounds counted; the first
// part that cannot be filled fails the attempt.
void fill_parts(const Mesh& input, const std::vector<double>& size, const RemeshOptions& o, Attempt& a) {
  const Mesh& mesh = a.surface.changed ? a.surface.mesh : input;
  Index next_node = static_cast<Index>(mesh.node_count());
  // Only the surface remesh's new triangles are checked for crossings
  // before TetGen: the copy's own boundary was checked once (above), and
  // the faces of kept tets cross nothing in a conforming mesh.
  const FillOptions fo{o.radius_edge, o.min_dihedral, static_cast<Index>(input.node_count())};
  for (const RegionPart& p : a.region.parts) {
    HoleFilling f = fill_hole(mesh, p, size, fo, next_node);
    if (!f.failure.empty()) {
      a.failure = "part of volume " + std::to_string(p.ref) + " (" + std::to_string(p.tets.size()) + " tets): " + f.failure;
      return;
    }
    const auto point = [&](Index n) {
      return n < static_cast<Index>(mesh.node_count()) ? mesh.point(n)
                                                       : f.new_points.data() + 3 * static_cast<std::size_t>(n - next_node);
    };
    for (const auto& t : f.tets)
      a.failing += fails(point(t[0]), point(t[1]), point(t[2]), point(t[3]), o.radius_edge, o.min_dihedral) ? 1 : 0;
    next_node += static_cast<Index>(f.new_points.size() / 3);
    a.fillings.push_back(std::move(f));
  }
}

Attempt try_region(const Mesh& input, const TetFaces& faces, const std::vector<std::uint8_t>& seeds, int layers,
                   const RemeshOptions& o, const MeshModel* model, const BoundaryCrossings& crossings) {
  std::vector<std::uint8_t> in = seeds;
  add_node_rings(faces, input, in, layers);
  Attempt a;
  const auto taken = static_cast<double>(std::count(in.begin(), in.end(), std::uint8_t{1}));
  if (taken < static_cast<double>(in.size()) && taken > o.whole_above * static_cast<double>(in.size())) {
    std::fill(in.begin(), in.end(), std::uint8_t{1});
    a.whole = true;
  }
  a.region = manifold_region(faces, input, std::move(in));
  if (region_meets_crossing(a.region, crossings)) {
    char at[96];
    std::snprintf(at, sizeof at, "(%.4g, %.4g, %.4g)", crossings.first[0], crossings.first[1], crossings.first[2]);
    a.failure = "the mesh's boundary crosses itself in the region (" + std::to_string(crossings.pairs) +
                (crossings.pairs == 1 ? " pair" : " pairs") + " of its triangles, the first at node " + at +
                "): no region around it can be filled";
    a.hopeless = true;
    return a;
  }
  std::vector<double> size = node_sizes(input, a.region);
  if (model) {
    a.surface = remesh_surface(input, faces, a.region, *model, size, o.radius_edge, std::min(o.surface_radius_edge, o.radius_edge));
    a.failing += a.surface.bad_after;
    if (a.surface.changed) size = a.surface.node_size;
  }
  fill_parts(input, size, o, a);
  return a;
}

// The whole mesh filled inside the model's own surface (model_surface.h).
Attempt model_surface_attempt(const Mesh& input, const TetFaces& faces, const RemeshOptions& o, const MeshModel& model) {
  Attempt a;
  a.whole = true;
  a.from_model_surface = true;
  a.region = manifold_region(faces, input, std::vector<std::uint8_t>(input.block(ElementType::Tetrahedron).size(), 1));
  std::optional<ModelSurfaceSizing> sizing;
  if (o.size_from) {
    coarsen::CoarsenOptions co;
    co.size_from = o.size_from;
    co.size_lineage = o.size_lineage;
    const sizing::SizeField size = coarsen::coarsen_size_field(input, co);
    sizing.emplace();
    sizing->radius_edge = std::min(o.surface_radius_edge, o.radius_edge);
    sizing->input_size.resize(input.node_count());
    for (std::size_t n = 0; n < input.node_count(); ++n)
      sizing->input_size[n] = size.target(static_cast<Index>(n), static_cast<Index>(n));
  }
  ModelSurface ms = model_surface(input, a.region, model, o.radius_edge, sizing ? &*sizing : nullptr);
  a.model_surface_collapses = ms.surface_collapses;
  if (!ms.failure.empty()) {
    a.failure = "the model's own surface: " + ms.failure;
    return a;
  }
  a.surface = std::move(ms.surface);
  a.failing += a.surface.bad_after;
  std::vector<double> size = a.surface.node_size;
  fill_parts(input, size, o, a);
  if (!a.failure.empty()) a.failure = "the model's own surface: " + a.failure;
  return a;
}

std::int64_t triangles_over(const Mesh& mesh, double radius_edge) {
  const ElementBlock& tb = mesh.block(ElementType::Triangle);
  std::int64_t n = 0;
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const Index* v = tb.element(e);
    n += triangle_metrics(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), false).radius_edge > radius_edge ? 1 : 0;
  }
  return n;
}

void measure_after(const Mesh& out, const RemeshOptions& o, RemeshStats& s) {
  s.bad_triangles_after = triangles_over(out, o.radius_edge);
  const ElementBlock& tets = out.block(ElementType::Tetrahedron);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const Index* v = tets.element(t);
    const TetMetrics m = tet_metrics(out.point(v[0]), out.point(v[1]), out.point(v[2]), out.point(v[3]));
    const bool inverted = orient3d(out.point(v[0]), out.point(v[1]), out.point(v[2]), out.point(v[3])) != Sign::Positive;
    s.inverted_after += inverted ? 1 : 0;
    if (inverted || m.radius_edge > o.radius_edge || (o.min_dihedral > 0 && m.min_dihedral < o.min_dihedral)) ++s.failing_after;
    if (!inverted) {
      s.worst_radius_edge_after = std::max(s.worst_radius_edge_after, m.radius_edge);
      s.min_dihedral_after = std::min(s.min_dihedral_after, m.min_dihedral);
    }
  }
  s.tets_after = static_cast<std::int64_t>(tets.size());
  s.nodes_after = static_cast<std::int64_t>(out.node_count());
  s.target_met = s.failing_after == 0 && (!s.surface || s.bad_triangles_after == 0);
}

lineage::Lineage unchanged_lineage(const Mesh& mesh) {
  lineage::Lineage l;
  l.stages = {"remesh-region"};
  l.input_nodes = static_cast<Index>(mesh.node_count());
  l.input_elements = static_cast<Index>(mesh.element_count());
  for (Index n = 0; n < l.input_nodes; ++n) l.add_node(lineage::NodeFate::Kept, n);
  for (Index e = 0; e < l.input_elements; ++e) l.element_source.push_back(e);
  return l;
}

}  // namespace

std::vector<std::uint8_t> failing_tets(const Mesh& mesh, double radius_edge, double min_dihedral) {
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  std::vector<std::uint8_t> failing(tets.size(), 0);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const Index* v = tets.element(t);
    const double *a = mesh.point(v[0]), *b = mesh.point(v[1]), *c = mesh.point(v[2]), *d = mesh.point(v[3]);
    failing[t] = fails(a, b, c, d, radius_edge, min_dihedral) ? 1 : 0;
  }
  return failing;
}

RemeshResult remesh_region(const Mesh& mesh, const RemeshOptions& o, const MeshModel* model) {
  if (mesh.block(ElementType::Tetrahedron).empty()) throw_bad_input("cannot remesh", "", 0, "the mesh has no tetrahedra");
  std::vector<std::uint8_t> seeds = failing_tets(mesh, o.radius_edge, o.min_dihedral);
  if (model) {
    const std::vector<std::uint8_t> on_bad = tets_on_bad_triangles(mesh, o.radius_edge);
    for (std::size_t t = 0; t < seeds.size(); ++t) seeds[t] |= on_bad[t];
  }
  return remesh_tets(mesh, seeds, o, model);
}

RemeshResult remesh_tets(const Mesh& mesh, std::span<const std::uint8_t> seeds, const RemeshOptions& o,
                         const MeshModel* model) {
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  if (tets.empty()) throw_bad_input("cannot remesh", "", 0, "the mesh has no tetrahedra");
  if (!mesh.block(ElementType::Hexahedron).empty() || !mesh.block(ElementType::Quadrilateral).empty())
    throw_bad_input("cannot remesh", "", 0, "the mesh has hexahedra or quadrilaterals; remesh-region takes tets and triangles");

  RemeshResult result;
  RemeshStats& s = result.stats;
  s.tets_before = static_cast<std::int64_t>(tets.size());
  s.nodes_before = static_cast<std::int64_t>(mesh.node_count());
  if (seeds.size() != tets.size()) throw_internal("remesh: one seed flag per tet expected");
  const std::vector<std::uint8_t> failing = failing_tets(mesh, o.radius_edge, o.min_dihedral);
  s.failing_before = std::count(failing.begin(), failing.end(), std::uint8_t{1});
  s.surface = model != nullptr;
  s.bad_triangles_before = triangles_over(mesh, o.radius_edge);
  const std::vector<std::uint8_t> seed_flags(seeds.begin(), seeds.end());
  const bool any_seed = std::find(seed_flags.begin(), seed_flags.end(), std::uint8_t{1}) != seed_flags.end();
  for (std::size_t t = 0; t < tets.size(); ++t) {
    const Index* v = tets.element(t);
    if (orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) != Sign::Positive) ++s.inverted_before;
  }
  const TetFaces faces = tet_faces(mesh);
  const BoundaryCrossings crossings =
      any_seed && !(model && o.whole_from_model) ? boundary_crossings(mesh) : BoundaryCrossings{};

  // Each attempt one ring larger, until a filling leaves no new tet
  // failing; of the fillings made, the one with the fewest failing tets
  // (the first of those: the smallest region) is kept. A larger region
  // moves its surface off the kept mesh's skinny faces, which bound the
  // tets TetGen can make on them.
  Attempt kept;
  bool found = false;
  for (int attempt = 0; any_seed && !(model && o.whole_from_model) && attempt < o.max_attempts; ++attempt) {
    ++s.attempts;
    Attempt a = try_region(mesh, faces, seed_flags, o.layers + attempt, o, model, crossings);
    a.layers = o.layers + attempt;
    const bool whole = a.region.tets() == s.tets_before;
    if (a.failure.empty()) {
      // A filling of a larger region that fails in more figures than the
      // best so far ends the search: on bench/external's lbracket and stack
      // xlarge each ring more did worse than the one before (9, 20, 37, 64
      // failing), and the three larger fillings, most of the stage's time,
      // were made only to be thrown away (docs/remesh.md).
      const bool worse = found && a.failing > kept.failing;
      if (!found || a.failing < kept.failing) kept = std::move(a);
      found = true;
      if (kept.failing == 0 || worse) break;
    } else {
      // The last attempt's reason, with its region and what the surface
      // remesh made of it, so a failure says how far it got.
      s.failure = std::to_string(a.layers) + (a.layers == 1 ? " ring" : " rings") + ", " + std::to_string(a.region.tets()) +
                  " of " + std::to_string(s.tets_before) + " tets";
      if (model && !a.hopeless)
        s.failure += ", its boundary triangles over " + refine::tetgen_number(o.radius_edge) + " " +
                     std::to_string(a.surface.bad_before) + " -> " + std::to_string(a.surface.bad_after);
      s.failure += ": " + a.failure;
    }
    if (whole || a.hopeless) break;  // the whole mesh, or a fold every larger region has: nothing to try
  }
  // No region could be filled (or none was to be looked for): the whole
  // mesh inside the model's own surface, when it fills.
  if (model && !found && ((any_seed && o.model_surface_fallback) || o.whole_from_model)) {
    ++s.attempts;
    Attempt a = model_surface_attempt(mesh, faces, o, *model);
    if (a.failure.empty()) {
      kept = std::move(a);
      found = true;
    } else {
      s.failure = s.failure.empty() ? a.failure : s.failure + "; then " + a.failure;
    }
  }
  s.layers = kept.layers;
  s.whole = kept.whole;
  s.from_model_surface = found && kept.from_model_surface;
  s.model_surface_collapses = s.from_model_surface ? kept.model_surface_collapses : 0;
  if (!found) {
    result.mesh = mesh;
    result.lineage = unchanged_lineage(mesh);
    measure_after(result.mesh, o, s);
    return result;
  }
  s.failure.clear();
  s.remeshed = true;
  const Region& region = kept.region;
  s.pinched_edges = region.pinched_edges;
  s.pinched_vertices = region.pinched_vertices;
  s.region_tets = region.tets();
  if (!kept.fillings.empty()) s.switches = kept.fillings.front().switches;
  const SurfaceRemesh& surface = kept.surface;
  s.patch_triangles = surface.patch_triangles;
  if (surface.changed) {
    s.triangles_removed = surface.triangles_removed;
    s.triangles_created = surface.triangles_created;
    s.surface_nodes_inserted = static_cast<std::int64_t>(surface.insertions.size());
  }

  // The stitched mesh in the input's node ids, the surface's new nodes and
  // then TetGen's appended.
  const Mesh& with_surface = surface.changed ? surface.mesh : mesh;
  Mesh out = with_surface;
  out.cell_data.clear();  // the elements changed
  const Index input_nodes = static_cast<Index>(mesh.node_count());
  const Index first_new = static_cast<Index>(with_surface.node_count());
  for (const HoleFilling& f : kept.fillings)
    for (std::size_t p = 0; p < f.new_points.size(); p += 3) out.add_node(f.new_points[p], f.new_points[p + 1], f.new_points[p + 2], 0);
  for (DataArray& a : out.point_data) a.values.resize(out.node_count() * static_cast<std::size_t>(a.components), 0.0);
  if (out.msh) {
    out.msh->node_entity_dim.resize(out.node_count(), -1);
    out.msh->node_entity_tag.resize(out.node_count(), 0);
    if (!out.msh->node_param.empty()) out.msh->node_param.resize(2 * out.node_count(), std::nan(""));
  }
  ElementBlock& tb = out.block(ElementType::Tetrahedron);
  tb.clear();
  std::vector<Index> tet_source;
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (!region.in_region[t]) {
      tb.add(tets.element(t), tets.refs[t]);
      tet_source.push_back(static_cast<Index>(t));
    }
  s.tets_kept = static_cast<std::int64_t>(tb.size());
  for (std::size_t p = 0; p < region.parts.size(); ++p) {
    const RegionPart& part = region.parts[p];
    const HoleFilling& f = kept.fillings[p];
    for (const auto& t : f.tets) {
      tb.add(t.data(), part.ref);
      tet_source.push_back(kNoIndex);
    }
    s.parts.push_back({part.ref, static_cast<std::int64_t>(part.tets.size()), static_cast<std::int64_t>(f.tets.size()),
                       static_cast<std::int64_t>(f.new_points.size() / 3), static_cast<std::int64_t>(part.surface.size())});
  }
  s.tets_created = static_cast<std::int64_t>(tb.size()) - s.tets_kept;

  // Drop the hole's old interior (and any new point no tet uses).
  std::vector<std::uint8_t> used(out.node_count(), 0), keep(out.node_count(), 1);
  for (const ElementBlock& b : out.blocks)
    for (Index v : b.nodes) used[static_cast<std::size_t>(v)] = 1;
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (region.in_region[t])
      for (int k = 0; k < 4; ++k) keep[static_cast<std::size_t>(tets.element(t)[k])] = used[static_cast<std::size_t>(tets.element(t)[k])];
  for (std::size_t v = static_cast<std::size_t>(first_new); v < keep.size(); ++v) keep[v] = used[v];
  const std::vector<Index> old_to_new = compacted_node_ids(keep);
  result.mesh = compact_nodes(out, old_to_new);

  // Lineage.
  lineage::Lineage& l = result.lineage;
  l.stages = {"remesh-region"};
  l.input_nodes = static_cast<Index>(mesh.node_count());
  l.input_elements = static_cast<Index>(mesh.element_count());
  const Index tet_offset = static_cast<Index>(mesh.cell_offset(ElementType::Tetrahedron));
  const Index tri_offset = static_cast<Index>(mesh.cell_offset(ElementType::Triangle));
  std::vector<Index> part_of_new(out.node_count() - static_cast<std::size_t>(first_new), kNoIndex);
  {
    std::size_t at = 0;
    for (std::size_t p = 0; p < kept.fillings.size(); ++p)
      for (std::size_t i = 0; i < kept.fillings[p].new_points.size() / 3; ++i) part_of_new[at++] = static_cast<Index>(p);
  }
  std::vector<std::optional<PartLocator>> locators(region.parts.size());
  for (std::size_t v = 0; v < out.node_count(); ++v) {
    if (old_to_new[v] == kNoIndex) {
      if (v < static_cast<std::size_t>(input_nodes)) {
        l.removed_nodes.push_back({static_cast<Index>(v), lineage::NodeFate::Deleted, kNoIndex});
        ++s.nodes_deleted;
      }
      continue;
    }
    if (v < static_cast<std::size_t>(input_nodes)) {
      l.add_node(lineage::NodeFate::Kept, static_cast<Index>(v));
      continue;
    }
    if (v < static_cast<std::size_t>(first_new)) {
      // A new node of the surface: on the old boundary triangle under it.
      const lineage::Insertion& at = surface.insertions[v - static_cast<std::size_t>(input_nodes)];
      lineage::InsertedNode n;
      n.node = old_to_new[v];
      n.element = tri_offset + at.triangle;
      const Index* tv = mesh.block(ElementType::Triangle).element(static_cast<std::size_t>(at.triangle));
      n.from.assign(tv, tv + 3);
      n.weights.assign(at.triangle_barycentric.begin(), at.triangle_barycentric.end());
      n.kind = at.kind;
      n.entity = at.entity;
      n.projected = at.projected;
      l.add_inserted(std::move(n));
      ++s.nodes_inserted;
      continue;
    }
    const std::size_t pi = static_cast<std::size_t>(part_of_new[v - static_cast<std::size_t>(first_new)]);
    const RegionPart& part = region.parts[pi];
    if (!locators[pi]) locators[pi].emplace(mesh, std::span<const Index>(part.tets));
    Index tet = kNoIndex;
    std::array<double, 4> w{};
    locators[pi]->locate(out.point(static_cast<Index>(v)), tet, w);
    lineage::InsertedNode n;
    n.node = old_to_new[v];
    n.element = tet_offset + tet;
    const Index* tv = tets.element(static_cast<std::size_t>(tet));
    n.from.assign(tv, tv + 4);
    n.weights.assign(w.begin(), w.end());
    n.kind = lineage::InsertionKind::Interior;
    n.entity = part.ref;
    l.add_inserted(std::move(n));
    ++s.nodes_inserted;
  }
  for (ElementType type : kAllElementTypes) {
    const Index offset = static_cast<Index>(mesh.cell_offset(type));
    if (type == ElementType::Tetrahedron) {
      for (Index src : tet_source) l.element_source.push_back(src == kNoIndex ? kNoIndex : offset + src);
    } else if (surface.changed && (type == ElementType::Triangle || type == ElementType::Edge)) {
      for (Index src : type == ElementType::Triangle ? surface.triangle_source : surface.edge_source)
        l.element_source.push_back(src == kNoIndex ? kNoIndex : offset + src);
    } else {
      for (std::size_t e = 0; e < mesh.block(type).size(); ++e) l.element_source.push_back(offset + static_cast<Index>(e));
    }
  }
  measure_after(result.mesh, o, s);
  return result;
}

}  // namespace pam::remesh
