#include "packing/packing.h"

#include <algorithm>

#include "coarsen/coarsen.h"
#include "coarsen/coarsen_lineage.h"
#include "core/error.h"
#include "lineage/compose.h"
#include "packing/input_node_ids.h"
#include "packing/pass_smoothing.h"
#include "quality/simplex_metrics.h"
#include "refine/refine_tets.h"
#include "refine/refine_triangles.h"
#include "simplex/tet_complex.h"
#include "simplex/tri_complex.h"

namespace pam::packing {

namespace {

PackingQuality triangle_quality(const Mesh& mesh, double radius_edge) {
  const refine::TriangleQualityCount q = refine::triangle_quality(mesh, radius_edge);
  PackingQuality p;
  p.elements = static_cast<std::int64_t>(mesh.block(ElementType::Triangle).size());
  p.worst_radius_edge = q.worst_radius_edge;
  p.min_angle = q.min_angle;
  p.over_radius_edge = q.over_bound;
  return p;
}

PackingQuality tet_quality(const Mesh& mesh, double radius_edge, double min_dihedral) {
  PackingQuality p;
  const ElementBlock& b = mesh.block(ElementType::Tetrahedron);
  p.elements = static_cast<std::int64_t>(b.size());
  for (std::size_t e = 0; e < b.size(); ++e) {
    const Index* v = b.element(e);
    const TetMetrics m = tet_radius_and_angles(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
    p.worst_radius_edge = std::max(p.worst_radius_edge, m.radius_edge);
    p.min_angle = std::min(p.min_angle, m.min_dihedral);
    if (m.radius_edge > radius_edge) ++p.over_radius_edge;
    if (m.min_dihedral < min_dihedral) ++p.under_min_dihedral;
  }
  // The boundary triangles: the gate bounds them too.
  const ElementBlock& tris = mesh.block(ElementType::Triangle);
  for (std::size_t e = 0; e < tris.size(); ++e) {
    const Index* v = tris.element(e);
    if (triangle_metrics(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), false).radius_edge > radius_edge)
      ++p.boundary_over_radius_edge;
  }
  return p;
}

PackingQuality quality_of(const Mesh& mesh, const PackingOptions& o) {
  if (!mesh.block(ElementType::Tetrahedron).empty()) return tet_quality(mesh, o.radius_edge, o.min_dihedral);
  return triangle_quality(mesh, o.radius_edge);
}

int insertion_dim(lineage::InsertionKind k, bool tets) {
  switch (k) {
    case lineage::InsertionKind::BoundaryEdge: return 1;
    case lineage::InsertionKind::BoundaryFace: return 2;
    case lineage::InsertionKind::Interior: return tets ? 3 : 2;
  }
  return 2;
}

// Oversampling on a triangle mesh: refine's engine with the gap test as its only criterion.
struct Oversampled {
  Mesh mesh;
  lineage::Lineage lineage;
  std::vector<double> spacing;  // gns at its nodes
};

// final: the last step, which also refines the triangles over B (the
// structure theorem's bound holds where the packing is good; this takes
// what the guarded removals left).
Oversampled oversample_triangles(const Mesh& mesh, const MeshModel* model, const std::vector<double>& gns,
                                 const PackingOptions& o, bool final, PackingStats& st) {
  refine::RefineTriangleOptions ro;
  ro.radius_edge = o.radius_edge;
  ro.size_map.sizes = gns;
  ro.size_map.source = "packing spacing";
  ro.max_insertions = o.max_insertions;
  const double beta = o.bounds.beta;
  const double bound = final ? o.radius_edge : 0;
  ro.criterion = [beta, bound](const simplex::TriComplex& c, Index t, const sizing::SizeField& size) {
    const auto& v = c.tri(t).nodes;
    const auto g = size.node_sizes();
    const double gap = triangle_gap_ratio(c.vec(v[0]), c.vec(v[1]), c.vec(v[2]), g[static_cast<std::size_t>(v[0])],
                                          g[static_cast<std::size_t>(v[1])], g[static_cast<std::size_t>(v[2])], beta);
    if (bound <= 0) return gap;
    const double r = triangle_metrics(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.planar()).radius_edge;
    return std::max(gap, r / bound);
  };
  refine::TriangleRefineResult r = refine::refine_triangles(mesh, model, ro);
  for (const lineage::Insertion& i : r.insertions) ++st.insertions_by_dim[static_cast<std::size_t>(insertion_dim(i.kind, false))];
  if (final) st.final_insertions += static_cast<std::int64_t>(r.insertions.size());
  Oversampled out;
  out.lineage = lineage::with_insertions("refine", mesh, r.mesh, r.insertions, r.element_source);
  out.spacing = std::move(r.node_size);
  out.mesh = std::move(r.mesh);
  return out;
}

// Oversampling on a tet mesh: refine's tet engine with the gap test as its
// criterion. The final step also refines the tets over B and runs refine's
// sliver removal (flips, moves, insertions) toward D, once, on what the
// rounds left: in 3D a good packing bounds the radius-edge ratio, not the
// dihedral angles (§5.1.1's remark on slivers).
Oversampled oversample_tets(const Mesh& mesh, const MeshModel* model, const std::vector<double>& gns,
                            const PackingOptions& o, bool final, PackingStats& st) {
  refine::RefineOptions ro;
  ro.radius_edge = o.radius_edge;
  ro.min_dihedral = o.min_dihedral;
  ro.sliver = final && o.min_dihedral > 0;
  ro.size_map.sizes = gns;
  ro.size_map.source = "packing spacing";
  ro.max_insertions = o.max_insertions;
  ro.threads = o.threads;
  ro.relaxed_floors = final || o.round_relaxed_floors;
  // The gap rounds are judged by their criterion, not the count over the
  // radius-edge bound that refine's giving up compares.
  ro.give_up = false;
  const double beta = o.bounds.beta;
  const double bound = final ? o.radius_edge : 0;
  ro.criterion = [beta, bound](const simplex::TetComplex& c, Index t, const sizing::SizeField& size) {
    const Index* v = c.tet(t);
    const auto g = size.node_sizes();
    const double gs[4] = {g[static_cast<std::size_t>(v[0])], g[static_cast<std::size_t>(v[1])],
                          g[static_cast<std::size_t>(v[2])], g[static_cast<std::size_t>(v[3])]};
    auto p = [&](int k) {
      const double* x = c.point(v[k]);
      return Vec3{x[0], x[1], x[2]};
    };
    const double gap = tet_gap_ratio(p(0), p(1), p(2), p(3), gs, beta);
    if (bound <= 0) return gap;
    return std::max(gap, tet_radius_edge_only(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])) / bound);
  };
  refine::RefineResult r = refine::refine_tets(mesh, model, ro);
  for (const lineage::Insertion& i : r.insertions) ++st.insertions_by_dim[static_cast<std::size_t>(insertion_dim(i.kind, true))];
  if (final) st.final_insertions += static_cast<std::int64_t>(r.insertions.size());
  st.sliver_insertions += r.stats.insertions_sliver;
  Oversampled out;
  out.lineage = lineage::with_insertions("refine", mesh, r.mesh, r.insertions, r.element_source);
  out.spacing = std::move(r.node_size);
  out.mesh = std::move(r.mesh);
  return out;
}

}  // namespace

PackingResult pack(const Mesh& mesh, const MeshModel* model, const PackingOptions& o) {
  if (!(o.bounds.beta > 0)) throw_bad_input("cannot pack", "", 0, "beta must be positive");
  if (!(o.bounds.overlap > 0) || !(o.bounds.overlap <= 1))
    throw_bad_input("cannot pack", "", 0, "the overlap fraction must be in (0, 1]");
  if (!(o.radius_edge > 0)) throw_bad_input("cannot pack", "", 0, "the radius-edge bound must be positive");
  if (o.max_rounds < 1) throw_bad_input("cannot pack", "", 0, "at least one round");
  const bool tets = !mesh.block(ElementType::Tetrahedron).empty();
  if (!mesh.block(ElementType::Hexahedron).empty() || !mesh.block(ElementType::Quadrilateral).empty())
    throw_bad_input("cannot pack", "", 0, "the mesh has hexahedra or quadrilaterals; packing works on simplices");
  if (!tets && mesh.block(ElementType::Triangle).empty())
    throw_bad_input("cannot pack", "", 0, "the mesh has no tetrahedra or triangles");
  if (model) coarsen::check_refs_in_model(mesh, *model);

  PackingResult out;
  PackingStats& st = out.stats;
  st.tets = tets;
  st.nodes_before = static_cast<std::int64_t>(mesh.node_count());
  const Spacing sp = spacing(mesh, model, o.spacing);
  st.feature_samples = sp.feature_samples;
  st.feature_bound = sp.feature_bound;
  st.spacing_limited = sp.limited;
  if (!sp.gns.empty()) {
    const auto [lo, hi] = std::minmax_element(sp.gns.begin(), sp.gns.end());
    st.spacing_min = *lo;
    st.spacing_max = *hi;
  }
  const Mesh* original = o.spacing.size_from;
  st.before = check_packing(mesh, sp.gns, o.bounds, original);
  st.quality_before = quality_of(mesh, o);

  // The mesh so far, its lineage from the input and its spacing per node.
  Mesh current = mesh;
  bool changed = false;  // out.lineage holds a stage
  auto chain = [&](lineage::Lineage next) {
    out.lineage = changed ? lineage::compose(out.lineage, next) : std::move(next);
    changed = true;
  };
  out.spacing = sp.gns;
  PackingCheck now = st.before;
  for (int round = 0; round < o.max_rounds && (now.gaps > 0 || (o.remove && now.overlaps > 0)); ++round) {
    ++st.rounds;
    if (now.gaps > 0) {
      Oversampled over = tets ? oversample_tets(current, model, out.spacing, o, false, st)
                              : oversample_triangles(current, model, out.spacing, o, false, st);
      chain(std::move(over.lineage));
      out.spacing = std::move(over.spacing);
      current = std::move(over.mesh);
      now = check_packing(current, out.spacing, o.bounds, original, out.lineage.node_source);
      if (st.rounds == 1) {
        st.nodes_after_insertion = static_cast<std::int64_t>(current.node_count());
        st.after_insertion = now;
      }
    }
    if (!o.remove || now.overlaps == 0) continue;
    coarsen::CoarsenOptions co;
    co.size_map.sizes = out.spacing;
    co.size_map.source = "packing spacing";
    co.size_from = original;
    co.size_lineage = original && changed ? &out.lineage : nullptr;
    co.min_length = o.bounds.overlap;
    co.radius_edge = o.radius_edge;
    co.min_dihedral = o.min_dihedral;
    const coarsen::CoarsenResult c = coarsen::coarsen(current, model, co);
    for (int d = 1; d <= 3; ++d) st.removals_by_dim[static_cast<std::size_t>(d)] += c.stats.collapses_by_dim[static_cast<std::size_t>(d)];
    st.removals_refused = c.stats.rejected;
    chain(coarsen::coarsen_lineage(current, c));
    std::vector<double> kept(c.mesh.node_count(), 0.0);
    for (std::size_t n = 0; n < c.old_to_new.size(); ++n)
      if (c.old_to_new[n] != kNoIndex) kept[static_cast<std::size_t>(c.old_to_new[n])] = out.spacing[n];
    out.spacing = std::move(kept);
    current = c.mesh;
    const PackingCheck previous = now;
    now = check_packing(current, out.spacing, o.bounds, original, out.lineage.node_source);
    if (c.stats.collapses() == 0 && now.gaps == previous.gaps) break;  // nothing more to gain
  }
  // The final step: what the rounds left past the bounds, or gaps a last
  // removal opened, refined once (no removal after it).
  const PackingQuality q = quality_of(current, o);
  if (now.gaps > 0 || q.over_radius_edge > 0 || q.under_min_dihedral > 0) {
    st.final_step = true;
    Oversampled over = tets ? oversample_tets(current, model, out.spacing, o, true, st)
                            : oversample_triangles(current, model, out.spacing, o, true, st);
    chain(std::move(over.lineage));
    out.spacing = std::move(over.spacing);
    current = std::move(over.mesh);
    now = check_packing(current, out.spacing, o.bounds, original, out.lineage.node_source);
  }
  // The guarded smoothing of what is still past the bounds (pass_smoothing.h).
  const PackingQuality left = quality_of(current, o);
  st.quality_before_smoothing = left;
  if (model && o.smooth && (left.over_radius_edge > 0 || left.under_min_dihedral > 0 || left.boundary_over_radius_edge > 0)) {
    PassSmoothingOptions so;
    so.radius_edge = o.radius_edge;
    so.min_dihedral = tets ? o.min_dihedral : 0.0;
    so.iterations = o.smooth_iterations;
    so.layers = o.smooth_layers;
    so.threads = o.threads;
    const Mesh before = current;
    const PassSmoothing ps = smooth_past_bounds(current, *model, so);
    st.smoothed = true;
    st.smoothing_region = static_cast<std::int64_t>(ps.region_elements);
    st.smoothing_moved = static_cast<std::int64_t>(ps.nodes_moved);
    if (ps.nodes_moved > 0) {
      chain(lineage::same_connectivity("smooth", before, current));
      now = check_packing(current, out.spacing, o.bounds, original, out.lineage.node_source);
    }
  }
  if (st.nodes_after_insertion == 0) {  // no insertion round
    st.nodes_after_insertion = st.nodes_before;
    st.after_insertion = st.before;
  }
  if (!changed) out.lineage = lineage::same_connectivity("refine", mesh, current);
  // Kept nodes back at their input ids (input_node_ids.h).
  if (changed) renumber_output(current, out.lineage, out.spacing, input_node_ids(out.lineage));
  out.mesh = std::move(current);
  st.nodes_after = static_cast<std::int64_t>(out.mesh.node_count());
  st.after = now;
  st.quality_after = quality_of(out.mesh, o);
  // Kept: output elements of the top dimension that are input ones (cell order).
  const ElementType top = tets ? ElementType::Tetrahedron : ElementType::Triangle;
  const std::size_t first = out.mesh.cell_offset(top), count = out.mesh.block(top).size();
  for (std::size_t e = first; e < first + count; ++e)
    (out.lineage.element_source[e] == kNoIndex ? st.created : st.kept) += 1;
  st.removed = static_cast<std::int64_t>(mesh.block(top).size()) - st.kept;
  st.target_met = st.after.gaps == 0 && st.after.overlaps == 0 && st.quality_after.over_radius_edge == 0 &&
                  st.quality_after.under_min_dihedral == 0 && st.quality_after.boundary_over_radius_edge == 0;
  return out;
}

}  // namespace pam::packing
