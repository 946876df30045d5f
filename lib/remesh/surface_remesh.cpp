#include "remesh/surface_remesh.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.h"
#include "quality/simplex_metrics.h"
#include "refine/refine_triangles.h"
#include "remesh/orientation.h"
#include "remesh/surface_crossings.h"

namespace pam::remesh {

namespace {

// A tet face by its sorted nodes, with the tet and its local face.
struct FaceOwner {
  std::array<Index, 3> key;
  Index tet;
  int k;
  bool operator<(const FaceOwner& o) const { return key != o.key ? key < o.key : tet < o.tet; }
};

std::vector<FaceOwner> face_owners(const Mesh& mesh, const std::vector<std::uint8_t>* only) {
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  std::vector<FaceOwner> owners;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (only && !(*only)[t]) continue;
    for (int k = 0; k < 4; ++k) owners.push_back({sorted_face(tet_face(tets.element(t), k)), static_cast<Index>(t), k});
  }
  std::sort(owners.begin(), owners.end());
  return owners;
}

std::pair<std::vector<FaceOwner>::const_iterator, std::vector<FaceOwner>::const_iterator> owners_of(
    const std::vector<FaceOwner>& owners, const std::array<Index, 3>& key) {
  const auto lo = std::lower_bound(owners.begin(), owners.end(), key,
                                   [](const FaceOwner& o, const std::array<Index, 3>& k) { return o.key < k; });
  auto hi = lo;
  while (hi != owners.end() && hi->key == key) ++hi;
  return {lo, hi};
}

// The size of a node whose triangles are refined to the bound alone: no
// side is ever over 1.5 times it.
constexpr double kNoSize = 1e30;

// How far a new surface triangle may turn from its model face (refine's
// fold angle, there 30 degrees).
constexpr double kFoldAngle = 60;

// Rounds of refinement that leave the triangles at a crossing of the new
// surface as they were, before the surface is left as it was.
constexpr int kMaxCrossingRounds = 8;

// Circumcentres one fixed side (the patch's border) may stop before the
// refinement is taken to have run away (refine_triangles' option).
constexpr std::int64_t kMaxFixedSideBlocks = 16;

// How far a new node may lie from its model entity, against the shortest
// side of the triangle it came from (refine projects it onto the entity).
constexpr double kOffModel = 1e-3;

std::pair<Index, Index> edge_key(Index a, Index b) { return a < b ? std::pair{a, b} : std::pair{b, a}; }

// Where a patch triangle is listed in the region: which part, which list,
// and whether the list has it the other way round from the patch mesh.
struct Listing {
  std::size_t part;
  bool embedded;
  bool flipped;
};

// Per patch triangle, 1 when its component (triangles joined through
// shared sides) refined into a degenerate triangle (a side under 1e-3 of
// the patch's shortest input side, or no area), into more than 50 times
// its triangles plus 200 (a refinement that ran away), or into no fewer
// triangles over the bound than it had (when it has any left): a
// remesh is kept only where it helps.
std::vector<std::uint8_t> components_left_as_they_were(const Mesh& mesh, const std::vector<Index>& patch,
                                             const std::vector<std::array<Index, 3>>& oriented,
                                             const refine::TriangleRefineResult& r, double radius_edge) {
  const std::size_t n = patch.size();
  std::vector<Index> root(n);
  for (std::size_t i = 0; i < n; ++i) root[i] = static_cast<Index>(i);
  const auto find = [&root](Index x) {
    while (root[static_cast<std::size_t>(x)] != x) x = root[static_cast<std::size_t>(x)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(x)])];
    return x;
  };
  std::vector<std::pair<std::pair<Index, Index>, Index>> uses;
  double shortest = INFINITY;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const Index a = oriented[i][static_cast<std::size_t>(k)], b = oriented[i][static_cast<std::size_t>((k + 1) % 3)];
      uses.push_back({edge_key(a, b), static_cast<Index>(i)});
      const double* p = mesh.point(a);
      const double* q = mesh.point(b);
      shortest = std::min(shortest, std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])));
    }
  std::sort(uses.begin(), uses.end());
  for (std::size_t i = 1; i < uses.size(); ++i)
    if (uses[i].first == uses[i - 1].first) root[static_cast<std::size_t>(find(uses[i].second))] = find(uses[i - 1].second);
  std::vector<std::int64_t> before(n, 0), after(n, 0), bad_before(n, 0), bad_after(n, 0);
  std::vector<std::uint8_t> bad_root(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = static_cast<std::size_t>(find(static_cast<Index>(i)));
    ++before[c];
    const auto& f = oriented[i];
    bad_before[c] += triangle_metrics(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), false).radius_edge > radius_edge;
  }
  const ElementBlock& rt = r.mesh.block(ElementType::Triangle);
  for (std::size_t e = 0; e < rt.size(); ++e) {
    const std::size_t c = static_cast<std::size_t>(find(r.triangle_origin[e]));
    ++after[c];
    const Index* v = rt.element(e);
    const TriangleMetrics m = triangle_metrics(r.mesh.point(v[0]), r.mesh.point(v[1]), r.mesh.point(v[2]), false);
    double side = INFINITY;
    for (int k = 0; k < 3; ++k) {
      const double* p = r.mesh.point(v[k]);
      const double* q = r.mesh.point(v[(k + 1) % 3]);
      side = std::min(side, std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])));
    }
    if (!(side >= 1e-3 * shortest) || !std::isfinite(m.radius_edge)) bad_root[c] = 1;
    bad_after[c] += m.radius_edge > radius_edge;
  }
  for (std::size_t c = 0; c < n; ++c)
    if (after[c] > 50 * before[c] + 200 || (bad_after[c] > 0 && bad_after[c] >= bad_before[c])) bad_root[c] = 1;
  std::vector<std::uint8_t> drop(n, 0);
  for (std::size_t i = 0; i < n; ++i) drop[i] = bad_root[static_cast<std::size_t>(find(static_cast<Index>(i)))];
  return drop;
}

// Per patch triangle, its component (triangles joined through shared
// sides), numbered from 0 in the order of their first triangles.
std::vector<Index> patch_components(const std::vector<std::array<Index, 3>>& oriented) {
  const std::size_t n = oriented.size();
  std::vector<Index> root(n);
  for (std::size_t i = 0; i < n; ++i) root[i] = static_cast<Index>(i);
  const auto find = [&root](Index x) {
    while (root[static_cast<std::size_t>(x)] != x) x = root[static_cast<std::size_t>(x)] = root[static_cast<std::size_t>(root[static_cast<std::size_t>(x)])];
    return x;
  };
  std::vector<std::pair<std::pair<Index, Index>, Index>> uses;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      uses.push_back({edge_key(oriented[i][static_cast<std::size_t>(k)], oriented[i][static_cast<std::size_t>((k + 1) % 3)]), static_cast<Index>(i)});
  std::sort(uses.begin(), uses.end());
  for (std::size_t i = 1; i < uses.size(); ++i)
    if (uses[i].first == uses[i - 1].first) {
      const Index a = find(uses[i].second), b = find(uses[i - 1].second);
      root[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  std::vector<Index> number(n, kNoIndex), out(n);
  Index next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(find(static_cast<Index>(i)));
    if (number[r] == kNoIndex) number[r] = next++;
    out[i] = number[r];
  }
  return out;
}

}  // namespace

std::vector<std::uint8_t> tets_on_bad_triangles(const Mesh& mesh, double radius_edge) {
  const ElementBlock& tb = mesh.block(ElementType::Triangle);
  std::vector<std::uint8_t> flag(mesh.block(ElementType::Tetrahedron).size(), 0);
  if (tb.empty()) return flag;
  const std::vector<FaceOwner> owners = face_owners(mesh, nullptr);
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const Index* v = tb.element(e);
    if (triangle_metrics(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), false).radius_edge <= radius_edge) continue;
    const auto [lo, hi] = owners_of(owners, sorted_face({v[0], v[1], v[2]}));
    for (auto it = lo; it != hi; ++it) flag[static_cast<std::size_t>(it->tet)] = 1;
  }
  return flag;
}

SurfaceRemesh remesh_surface(const Mesh& mesh, const TetFaces& faces, Region& region, const MeshModel& model,
                             std::span<const double> node_size, double radius_edge, double refine_radius_edge) {
  SurfaceRemesh result;
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  const ElementBlock& tb = mesh.block(ElementType::Triangle);
  const ElementBlock& eb = mesh.block(ElementType::Edge);
  const auto in_region = [&](Index t) { return region.in_region[static_cast<std::size_t>(t)] != 0; };

  // The patch: triangles whose every tet is cut out, each as the face of
  // its first tet has it.
  const std::vector<FaceOwner> owners = face_owners(mesh, &region.in_region);
  std::vector<Index> patch;                    // input triangles
  std::vector<std::array<Index, 3>> oriented;  // per patch triangle
  for (std::size_t e = 0; e < tb.size(); ++e) {
    const Index* v = tb.element(e);
    const auto [lo, hi] = owners_of(owners, sorted_face({v[0], v[1], v[2]}));
    if (lo == hi) continue;
    bool whole = true;
    for (auto it = lo; it != hi; ++it) {
      const Index across = faces.across(it->tet, it->k);
      whole = whole && (across == kNoIndex || in_region(across));
    }
    if (!whole) continue;
    patch.push_back(static_cast<Index>(e));
    oriented.push_back(tet_face(tets.element(static_cast<std::size_t>(lo->tet)), lo->k));
  }
  result.patch_triangles = static_cast<std::int64_t>(patch.size());
  for (std::size_t i = 0; i < patch.size(); ++i) {
    const auto& f = oriented[i];
    if (triangle_metrics(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), false).radius_edge > radius_edge)
      ++result.bad_before;
  }
  result.bad_after = result.bad_before;
  if (patch.empty()) return result;

  // Refined as one surface mesh (refine_triangles), its border fixed.
  std::vector<std::pair<Index, Index>> sides, side_uses, fixed;
  std::vector<Index> nodes, sub_edge_input;
  const auto local = [&nodes](Index n) { return static_cast<Index>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin()); };
  Mesh sub;
  std::size_t real_edges = 0;
  refine::TriangleRefineResult r;
  std::int64_t dropped_bad = 0;  // of the triangles dropped, over the bound
  std::vector<std::uint8_t> sized(patch.size(), 1);  // per patch triangle: refined to the size too
  std::vector<std::pair<Index, Index>> left_sides;  // of the triangles left as they were, sorted
  std::vector<std::array<Index, 3>> left_triangles;
  int crossing_rounds = 0;
  // One patch refined until no component of it is left to refine again or
  // leave as it was: true with `r` its refinement, false when the patch
  // needs nothing, was all left as it was, or crossed itself round after
  // round.
  const auto settle = [&]() -> bool {
  for (;;) {
    // Fixed sides: those of a kept tet.
    sides.clear();
    fixed.clear();
    for (const auto& f : oriented)
      for (int k = 0; k < 3; ++k) sides.push_back(edge_key(f[k], f[(k + 1) % 3]));
    std::sort(sides.begin(), sides.end());
    side_uses = sides;  // with repeats: uses within the patch
    sides.erase(std::unique(sides.begin(), sides.end()), sides.end());
    for (const auto& [a, b] : sides) {
      bool kept = false;
      for (Index i = faces.node_tet_offsets[static_cast<std::size_t>(a)];
           i < faces.node_tet_offsets[static_cast<std::size_t>(a) + 1] && !kept; ++i) {
        const Index t = faces.node_tets[static_cast<std::size_t>(i)];
        if (in_region(t)) continue;
        const Index* v = tets.element(static_cast<std::size_t>(t));
        kept = std::find(v, v + 4, b) != v + 4;
      }
      // A side of a triangle left as it was is fixed too: that triangle
      // keeps it.
      if (kept || std::binary_search(left_sides.begin(), left_sides.end(), std::pair{a, b})) fixed.push_back({a, b});
    }
    result.fixed_sides = static_cast<std::int64_t>(fixed.size());

    // The patch as a surface mesh of its own.
    nodes.clear();
    for (const auto& f : oriented) nodes.insert(nodes.end(), f.begin(), f.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    sub = Mesh{};
    sub.dimension = 3;
    for (Index n : nodes) sub.add_node(mesh.point(n)[0], mesh.point(n)[1], mesh.point(n)[2], mesh.node_refs[static_cast<std::size_t>(n)]);
    ElementBlock& sub_tris = sub.block(ElementType::Triangle);
    for (std::size_t i = 0; i < patch.size(); ++i) {
      const Index v[3] = {local(oriented[i][0]), local(oriented[i][1]), local(oriented[i][2])};
      sub_tris.add(v, tb.refs[static_cast<std::size_t>(patch[i])]);
    }
    ElementBlock& sub_edges = sub.block(ElementType::Edge);
    sub_edge_input.clear();
    for (std::size_t e = 0; e < eb.size(); ++e) {
      const Index* v = eb.element(e);
      if (!std::binary_search(sides.begin(), sides.end(), edge_key(v[0], v[1]))) continue;
      const Index w[2] = {local(v[0]), local(v[1])};
      sub_edges.add(w, eb.refs[e]);
      sub_edge_input.push_back(static_cast<Index>(e));
    }
    // A fixed side inside the patch (two patch triangles on it) must be a
    // segment for no flip to remove it: an edge element of ref 0, dropped
    // again after.
    real_edges = sub_edges.size();
    refine::RefineTriangleOptions ro;
    ro.radius_edge = refine_radius_edge;
    // Needles across a curved face (a copy stretched across a fillet) are
    // split only by points that tilt their pieces far from the face; at
    // refine's 30 degrees most splits were refused (docs/remesh.md).
    ro.fold_angle = kFoldAngle;
    ro.max_fixed_side_blocks = kMaxFixedSideBlocks;
    for (const auto& [a, b] : fixed) {
      ro.fixed_sides.push_back({local(a), local(b)});
      const auto uses = std::equal_range(side_uses.begin(), side_uses.end(), std::pair{a, b});
      if (uses.second - uses.first < 2) continue;
      bool has_edge = false;
      for (std::size_t e = 0; e < real_edges && !has_edge; ++e) {
        const Index* w = sub_edges.element(e);
        has_edge = edge_key(w[0], w[1]) == edge_key(local(a), local(b));
      }
      if (has_edge) continue;
      const Index w[2] = {local(a), local(b)};
      sub_edges.add(w, 0);
    }

    // To the size where it does not run away (a side over 1.5 x the mean
    // of its nodes' sizes, refine's rule): the components that did are
    // refined again to the radius-edge bound alone (a size no side reaches).
    ro.size_map.sizes.assign(nodes.size(), 0);
    for (std::size_t i = 0; i < patch.size(); ++i)
      for (Index n : oriented[i])
        ro.size_map.sizes[static_cast<std::size_t>(local(n))] =
            std::max(ro.size_map.sizes[static_cast<std::size_t>(local(n))], sized[i] ? node_size[static_cast<std::size_t>(n)] : kNoSize);
    ro.size_map.source = "the kept mesh's edge lengths";

    r = refine::refine_triangles(sub, &model, ro);
    std::vector<std::uint8_t> drop;
    if (r.stats.ran_away_from != kNoIndex) {
      // Ended early (a fixed side stopping circumcentre after circumcentre):
      // its component is refined again without the size, or left as it
      // was, as one that ran to the budget would be; the rest is refined
      // again with it left out, and checked then.
      const std::vector<Index> component = patch_components(oriented);
      const Index c = component[static_cast<std::size_t>(r.stats.ran_away_from)];
      drop.assign(patch.size(), 0);
      for (std::size_t i = 0; i < patch.size(); ++i) drop[i] = component[i] == c;
    } else {
      drop = components_left_as_they_were(mesh, patch, oriented, r, radius_edge);
      // A new node must lie on the model entity it was put on; one that does
      // not (bracket hole15 at S = 1.6: a node 0.33 from its model edge)
      // leaves the triangles it came from as they were too.
      for (const lineage::Insertion& in : r.insertions) {
        const bool on_edge = in.kind == lineage::InsertionKind::BoundaryEdge;
        const EntityKey key{on_edge ? 1 : 2, in.entity};
        if (!model.has(key) || !model.has_geometry(key)) continue;
        const double* q = r.mesh.point(in.node);
        const double off = model.project(key, Vec3{q[0], q[1], q[2]}).distance;
        std::vector<std::size_t> from;
        if (in.triangle != kNoIndex) {
          from.push_back(static_cast<std::size_t>(in.triangle));
        } else if (on_edge && in.edge[0] != kNoIndex && in.edge[0] < static_cast<Index>(nodes.size()) &&
                   in.edge[1] < static_cast<Index>(nodes.size())) {
          const Index a = nodes[static_cast<std::size_t>(in.edge[0])], b = nodes[static_cast<std::size_t>(in.edge[1])];
          for (std::size_t i = 0; i < oriented.size(); ++i)
            if (std::find(oriented[i].begin(), oriented[i].end(), a) != oriented[i].end() &&
                std::find(oriented[i].begin(), oriented[i].end(), b) != oriented[i].end())
              from.push_back(i);
        }
        for (std::size_t i : from) {
          const auto& f = oriented[i];
          double side = INFINITY;
          for (int k = 0; k < 3; ++k) {
            const double* x = mesh.point(f[static_cast<std::size_t>(k)]);
            const double* y = mesh.point(f[static_cast<std::size_t>((k + 1) % 3)]);
            side = std::min(side, std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2])));
          }
          if (off > kOffModel * side) drop[i] = 1;
        }
      }
      // So does a triangle the new surface crosses itself at (refined or
      // not, it meets another of the patch where it should not: holeblock
      // xlarge's fillets folded over each other at a corner of three of
      // them, and TetGen died on that surface), and the one across from it.
      // The triangles left as they were in earlier rounds are looked at with
      // the refined ones: the new ones next to them must not cross them.
      // Two triangles of components this round leaves as they were already
      // (they ran away, or put a node off the model) are not looked at
      // together: that refinement is thrown away, and a runaway one is a
      // fan of needles whose every box meets every other, which made the
      // check quadratic in it (docs/remesh.md, "Walks and crossings on a
      // finer mesh"). Its triangles still meet the rest, as before.
      {
        const std::vector<std::uint8_t> thrown_away = drop;  // per patch triangle
        const ElementBlock& rt = r.mesh.block(ElementType::Triangle);
        Mesh check;
        check.coords = r.mesh.coords;
        std::vector<std::array<Index, 3>> tris(rt.size());
        for (std::size_t e = 0; e < rt.size(); ++e) tris[e] = {rt.element(e)[0], rt.element(e)[1], rt.element(e)[2]};
        std::vector<std::pair<Index, Index>> appended;  // global node, its index in check; sorted by insertion
        const auto checked = [&](Index n) {
          const auto it = std::lower_bound(nodes.begin(), nodes.end(), n);
          if (it != nodes.end() && *it == n) return static_cast<Index>(it - nodes.begin());
          for (const auto& [g, c] : appended)
            if (g == n) return c;
          const Index c = static_cast<Index>(check.coords.size() / 3);
          check.coords.insert(check.coords.end(), mesh.point(n), mesh.point(n) + 3);
          appended.push_back({n, c});
          return c;
        };
        for (const auto& f : left_triangles) tris.push_back({checked(f[0]), checked(f[1]), checked(f[2])});
        // Two old triangles that cross (the copy's own surface folds through
        // itself: revolve xlarge) are no remesh's doing, and none mends
        // them: the filling refuses that surface (fill_hole.h).
        const std::size_t tri_offset = r.mesh.cell_offset(ElementType::Triangle);
        std::vector<std::uint8_t> made(tris.size(), 0);
        for (std::size_t k = 0; k < rt.size(); ++k) made[k] = r.element_source[tri_offset + k] == kNoIndex;
        std::vector<std::uint8_t> apart(tris.size(), 0);
        for (std::size_t k = 0; k < rt.size(); ++k) apart[k] = thrown_away[static_cast<std::size_t>(r.triangle_origin[k])];
        bool crossed = false;
        for (const auto& [i, j] : surface_crossings(check, tris, made, apart)) {
          for (const std::size_t k : {i, j})
            if (k < rt.size()) drop[static_cast<std::size_t>(r.triangle_origin[k])] = 1;
          ++result.crossings;
          crossed = true;
        }
        // Each round leaves the triangles at a crossing as they were, and
        // the new ones around them can cross those in turn; after a few
        // rounds the surface is left as it was.
        if (crossed && ++crossing_rounds > kMaxCrossingRounds) return false;
      }
    }
    if (std::find(drop.begin(), drop.end(), std::uint8_t{1}) == drop.end()) return true;
    bool retry = false;
    for (std::size_t i = 0; i < patch.size(); ++i)
      if (drop[i] && sized[i]) sized[i] = 0, retry = true;
    if (retry) continue;
    std::size_t at = 0;
    for (std::size_t i = 0; i < patch.size(); ++i) {
      if (drop[i]) {
        const auto& f = oriented[i];
        for (int k = 0; k < 3; ++k) left_sides.push_back(edge_key(f[k], f[(k + 1) % 3]));
        left_triangles.push_back(f);
        dropped_bad += triangle_metrics(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), false).radius_edge > radius_edge;
        continue;
      }
      patch[at] = patch[i];
      oriented[at] = oriented[i];
      sized[at] = sized[i];
      ++at;
    }
    std::sort(left_sides.begin(), left_sides.end());
    result.dropped_triangles += static_cast<std::int64_t>(patch.size() - at);
    patch.resize(at);
    oriented.resize(at);
    sized.resize(at);
    if (patch.empty()) return false;
  }
  };

  // Each component of the patch (triangles joined through sides) settled
  // on its own first: they share no side, and a component left as it was
  // no longer makes every other one be refined again (booster x3's region:
  // 40 rounds of the whole patch, 36 s). Then the whole patch once more,
  // which finds where two components' new triangles cross.
  {
    const std::vector<Index> component = patch_components(oriented);
    const Index count = component.empty() ? 0 : *std::max_element(component.begin(), component.end()) + 1;
    if (count > 1) {
      const std::vector<Index> all_patch = patch;
      const std::vector<std::array<Index, 3>> all_oriented = oriented;
      std::vector<std::size_t> settled;           // positions in all_patch that stay in the patch
      std::vector<std::uint8_t> settled_sized;    // their sized flags
      for (Index c = 0; c < count; ++c) {
        std::vector<std::size_t> members;
        for (std::size_t i = 0; i < all_patch.size(); ++i)
          if (component[i] == c) members.push_back(i);
        patch.clear();
        oriented.clear();
        for (std::size_t i : members) {
          patch.push_back(all_patch[i]);
          oriented.push_back(all_oriented[i]);
        }
        sized.assign(members.size(), 1);
        crossing_rounds = 0;
        const bool refined = settle();
        if (!refined && crossing_rounds > kMaxCrossingRounds) {
          // Crossed itself round after round: left as it was.
          for (const auto& f : oriented) {
            for (int k = 0; k < 3; ++k) left_sides.push_back(edge_key(f[k], f[(k + 1) % 3]));
            left_triangles.push_back(f);
            dropped_bad += triangle_metrics(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), false).radius_edge > radius_edge;
          }
          result.dropped_triangles += static_cast<std::int64_t>(patch.size());
          std::sort(left_sides.begin(), left_sides.end());
          continue;
        }
        // What is still in the patch (in member order), with its flags.
        std::size_t at = 0;
        for (std::size_t m = 0; m < members.size() && at < patch.size(); ++m)
          if (patch[at] == all_patch[members[m]]) {
            settled.push_back(members[m]);
            settled_sized.push_back(sized[at]);
            ++at;
          }
      }
      std::vector<std::size_t> order(settled.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return settled[a] < settled[b]; });
      patch.clear();
      oriented.clear();
      sized.clear();
      for (std::size_t i : order) {
        patch.push_back(all_patch[settled[i]]);
        oriented.push_back(all_oriented[settled[i]]);
        sized.push_back(settled_sized[i]);
      }
      crossing_rounds = 0;
      if (patch.empty()) return result;
    }
  }
  if (!settle()) return result;
  result.changed = true;
  result.bad_after = dropped_bad;
  {
    const ElementBlock& rt = r.mesh.block(ElementType::Triangle);
    for (std::size_t e = 0; e < rt.size(); ++e) {
      const Index* v = rt.element(e);
      result.bad_after += triangle_metrics(r.mesh.point(v[0]), r.mesh.point(v[1]), r.mesh.point(v[2]), false).radius_edge > radius_edge;
    }
  }

  // The new mesh: the input's nodes, then refine's new ones.
  const std::size_t sub_nodes = nodes.size();
  const Index first_new = static_cast<Index>(mesh.node_count());
  const auto global = [&](Index n) {
    return n < static_cast<Index>(sub_nodes) ? nodes[static_cast<std::size_t>(n)] : first_new + (n - static_cast<Index>(sub_nodes));
  };
  Mesh& out = result.mesh;
  out = mesh;
  out.cell_data.clear();  // the elements changed
  for (std::size_t n = sub_nodes; n < r.mesh.node_count(); ++n)
    out.add_node(r.mesh.point(static_cast<Index>(n))[0], r.mesh.point(static_cast<Index>(n))[1],
                 r.mesh.point(static_cast<Index>(n))[2], 0);
  for (DataArray& a : out.point_data) a.values.resize(out.node_count() * static_cast<std::size_t>(a.components), 0.0);
  if (out.msh) {
    out.msh->node_entity_dim.resize(out.node_count(), -1);
    out.msh->node_entity_tag.resize(out.node_count(), 0);
    if (!out.msh->node_param.empty()) out.msh->node_param.resize(2 * out.node_count(), std::nan(""));
  }

  // Triangles: every input one that survives in its place, then the new
  // ones, each turned as the input triangle it descends from.
  const ElementBlock& rt = r.mesh.block(ElementType::Triangle);
  const Index sub_tri_offset = static_cast<Index>(sub.cell_offset(ElementType::Triangle));
  std::vector<std::uint8_t> survives(tb.size(), 1);
  for (Index e : patch) survives[static_cast<std::size_t>(e)] = 0;
  for (std::size_t i = 0; i < rt.size(); ++i) {
    const Index src = r.element_source[r.mesh.cell_offset(ElementType::Triangle) + i];
    if (src != kNoIndex) survives[static_cast<std::size_t>(patch[static_cast<std::size_t>(src - sub_tri_offset)])] = 1;
  }
  ElementBlock& ot = out.block(ElementType::Triangle);
  ot.clear();
  for (std::size_t e = 0; e < tb.size(); ++e)
    if (survives[e]) {
      ot.add(tb.element(e), tb.refs[e]);
      result.triangle_source.push_back(static_cast<Index>(e));
    }
  std::vector<std::array<Index, 3>> new_tris;  // in the patch's orientation
  std::vector<Index> new_origin;               // patch position
  for (std::size_t i = 0; i < rt.size(); ++i) {
    const Index src = r.element_source[r.mesh.cell_offset(ElementType::Triangle) + i];
    const Index* v = rt.element(i);
    const std::array<Index, 3> g{global(v[0]), global(v[1]), global(v[2])};
    const Index origin = r.triangle_origin[i];
    new_tris.push_back(g);
    new_origin.push_back(origin);
    if (src != kNoIndex) continue;
    const Index* in = tb.element(static_cast<std::size_t>(patch[static_cast<std::size_t>(origin)]));
    const bool flip = !same_orientation(oriented[static_cast<std::size_t>(origin)], {in[0], in[1], in[2]});
    const Index w[3] = {g[0], flip ? g[2] : g[1], flip ? g[1] : g[2]};
    ot.add(w, rt.refs[i]);
    result.triangle_source.push_back(kNoIndex);
    ++result.triangles_created;
  }
  result.triangles_removed = static_cast<std::int64_t>(std::count(survives.begin(), survives.end(), std::uint8_t{0}));

  // The size at a new node (TetGen's -m): the mean length of its sides in
  // the new triangles, as node_sizes gives a node with no kept tet.
  result.node_size.assign(node_size.begin(), node_size.end());
  result.node_size.resize(out.node_count(), 0);
  {
    std::vector<double> count(out.node_count(), 0);
    for (const auto& g : new_tris)
      for (int k = 0; k < 3; ++k) {
        const Index a = g[static_cast<std::size_t>(k)], b = g[static_cast<std::size_t>((k + 1) % 3)];
        const double* p = out.point(a);
        const double* q = out.point(b);
        const double l = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
        for (Index v : {a, b})
          if (v >= first_new) {
            result.node_size[static_cast<std::size_t>(v)] += l;
            ++count[static_cast<std::size_t>(v)];
          }
      }
    for (std::size_t v = static_cast<std::size_t>(first_new); v < out.node_count(); ++v)
      if (count[v] > 0) result.node_size[v] /= count[v];
  }

  // Edges: the input's that are no side of the patch, and the patch's
  // survivors, in their input order; then the new pieces.
  const ElementBlock& re = r.mesh.block(ElementType::Edge);
  std::vector<std::uint8_t> edge_survives(eb.size(), 1);
  for (Index e : sub_edge_input) edge_survives[static_cast<std::size_t>(e)] = 0;
  for (std::size_t i = 0; i < re.size(); ++i) {
    const Index src = r.element_source[r.mesh.cell_offset(ElementType::Edge) + i];
    if (src != kNoIndex && static_cast<std::size_t>(src) < real_edges) edge_survives[static_cast<std::size_t>(sub_edge_input[static_cast<std::size_t>(src)])] = 1;
  }
  ElementBlock& oe = out.block(ElementType::Edge);
  oe.clear();
  std::vector<Index> ridge_of_input(eb.size(), 0);
  for (Index rdg : mesh.ridges)
    if (rdg >= 0 && static_cast<std::size_t>(rdg) < eb.size()) ridge_of_input[static_cast<std::size_t>(rdg)] = 1;
  out.ridges.clear();
  for (std::size_t e = 0; e < eb.size(); ++e)
    if (edge_survives[e]) {
      if (ridge_of_input[e]) out.ridges.push_back(static_cast<Index>(oe.size()));
      oe.add(eb.element(e), eb.refs[e]);
      result.edge_source.push_back(static_cast<Index>(e));
    }
  std::vector<Index> ridge_out(re.size(), 0);
  for (Index rdg : r.mesh.ridges)
    if (rdg >= 0 && static_cast<std::size_t>(rdg) < re.size()) ridge_out[static_cast<std::size_t>(rdg)] = 1;
  for (std::size_t i = 0; i < re.size(); ++i) {
    const Index src = r.element_source[r.mesh.cell_offset(ElementType::Edge) + i];
    if (src != kNoIndex) continue;  // a survivor (in place above) or a fixed side added here
    const Index* v = re.element(i);
    const Index w[2] = {global(v[0]), global(v[1])};
    if (ridge_out[i]) out.ridges.push_back(static_cast<Index>(oe.size()));
    oe.add(w, re.refs[i]);
    result.edge_source.push_back(kNoIndex);
  }

  // Lineage of the new nodes: the input triangle under each.
  for (const lineage::Insertion& in : r.insertions) {
    lineage::Insertion l = in;
    l.node = global(in.node);
    l.kind = in.kind == lineage::InsertionKind::BoundaryEdge ? lineage::InsertionKind::BoundaryEdge
                                                             : lineage::InsertionKind::BoundaryFace;
    l.triangle = in.triangle == kNoIndex ? kNoIndex : patch[static_cast<std::size_t>(in.triangle)];
    if (in.kind == lineage::InsertionKind::BoundaryEdge && in.edge[0] != kNoIndex)
      l.edge = {global(in.edge[0]), global(in.edge[1])};
    if (l.triangle != kNoIndex) {
      // The weights are on the input triangle's nodes as the patch had them.
      const auto& f = oriented[static_cast<std::size_t>(in.triangle)];
      const Index* v = tb.element(static_cast<std::size_t>(l.triangle));
      std::array<double, 3> w{};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (v[a] == f[static_cast<std::size_t>(b)]) w[static_cast<std::size_t>(a)] = in.triangle_barycentric[static_cast<std::size_t>(b)];
      // A node projected onto a curved face lies off the old triangle's
      // plane, a little outside it: weights clamped to [0, 1], summing to 1.
      double sum = 0;
      for (double& x : w) sum += (x = std::clamp(x, 0.0, 1.0));
      if (sum > 0) {
        for (double& x : w) x /= sum;
      } else {
        w = {1.0 / 3, 1.0 / 3, 1.0 / 3};
      }
      l.triangle_barycentric = w;
    }
    result.insertions.push_back(l);
  }

  // The parts' surfaces with the new triangles.
  std::vector<std::array<Index, 3>> patch_keys;
  for (const auto& f : oriented) patch_keys.push_back(sorted_face(f));
  std::vector<std::size_t> by_key(patch.size());
  for (std::size_t i = 0; i < by_key.size(); ++i) by_key[i] = i;
  std::sort(by_key.begin(), by_key.end(), [&](std::size_t a, std::size_t b) { return patch_keys[a] < patch_keys[b]; });
  const auto patch_index = [&](const std::array<Index, 3>& f) -> Index {
    const std::array<Index, 3> k = sorted_face(f);
    const auto it = std::lower_bound(by_key.begin(), by_key.end(), k,
                                     [&](std::size_t i, const std::array<Index, 3>& q) { return patch_keys[i] < q; });
    return it != by_key.end() && patch_keys[*it] == k ? static_cast<Index>(*it) : kNoIndex;
  };
  std::vector<std::vector<Listing>> listed(patch.size());
  for (std::size_t p = 0; p < region.parts.size(); ++p) {
    RegionPart& part = region.parts[p];
    for (int list = 0; list < 2; ++list) {
      auto& faces_of = list == 0 ? part.surface : part.embedded;
      std::vector<std::array<Index, 3>> kept;
      for (const auto& f : faces_of) {
        const Index i = patch_index(f);
        if (i == kNoIndex) {
          kept.push_back(f);
          continue;
        }
        listed[static_cast<std::size_t>(i)].push_back({p, list == 1, !same_orientation(oriented[static_cast<std::size_t>(i)], f)});
      }
      faces_of = std::move(kept);
    }
  }
  // The volume change per part: what the new triangles add to the volume
  // the surface encloses (the sum of each face's signed volume with one
  // point, the part on the faces' positive side), less the old ones.
  std::vector<const double*> origin_point(region.parts.size());
  for (std::size_t p = 0; p < region.parts.size(); ++p) origin_point[p] = mesh.point(region.parts[p].surface.empty() ? nodes.front() : region.parts[p].surface.front()[0]);
  for (std::size_t i = 0; i < patch.size(); ++i)
    for (const Listing& at : listed[i]) {
      if (at.embedded) continue;
      const auto& f = oriented[i];
      const double v = signed_volume(mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), origin_point[at.part]);
      region.parts[at.part].volume_change -= at.flipped ? -v : v;
    }
  for (std::size_t i = 0; i < new_tris.size(); ++i) {
    const auto& g = new_tris[i];
    for (const Listing& at : listed[static_cast<std::size_t>(new_origin[i])]) {
      const std::array<Index, 3> f = at.flipped ? std::array<Index, 3>{g[0], g[2], g[1]} : g;
      RegionPart& part = region.parts[at.part];
      (at.embedded ? part.embedded : part.surface).push_back(f);
      if (!at.embedded)
        part.volume_change += signed_volume(out.point(f[0]), out.point(f[1]), out.point(f[2]), origin_point[at.part]);
    }
  }
  return result;
}

}  // namespace pam::remesh
