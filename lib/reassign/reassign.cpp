#include "reassign/reassign.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/vec3.h"

#include "core/error.h"
#include "core/parallel_chunks.h"
#include "reassign/boundary_elements_check.h"
#include "reassign/node_classification.h"
#include "reassign/place_face_nodes_uv.h"
#include "reassign/local_hex_copy.h"
#include "reassign/placement_context.h"

namespace pam {

namespace reassign_detail {

namespace {
// How many ulps (of a point's largest coordinate) two projections of the
// same point onto differently tessellated copies of one surface may differ.
constexpr double kRoundingUlps = 16;
}  // namespace

Vec3 PlacementContext::old_point(Index n) const {
  const double* p = old_mesh.point(n);
  return {p[0], p[1], p[2]};
}

Vec3 PlacementContext::on_new_geometry(Index n, const Vec3& on_new) const {
  const Vec3 p = old_point(n);
  const EntityKey& e = old_entities[static_cast<std::size_t>(n)];
  const std::size_t i = static_cast<std::size_t>(n);
  const Vec3 on_old = i < old_offset.size() && old_offset[i] >= 0 ? old_projection[i] : old_model.project(e, p).point;
  // Where the new geometry gives the very point the old one did, the node
  // keeps its old position bit for bit: on_new + (p - on_old) would round
  // it by an ulp, and a node the change did not touch must not move.
  if (on_new == on_old) return p;
  // Nor where they differ by rounding only: a plane tessellated with other
  // triangles projects the same point a few ulps away, and a change that
  // small is no change of the geometry.
  const double scale = std::max({std::fabs(on_old[0]), std::fabs(on_old[1]), std::fabs(on_old[2]), 1.0});
  if (norm(on_new - on_old) <= kRoundingUlps * std::numeric_limits<double>::epsilon() * scale) return p;
  // Where the new facets pass within the geometry's own chordal tolerance
  // of the old point, the surface there is the old one tessellated again.
  if (e.dim == 1 || e.dim == 2) {
    auto it = chord_tolerance.find(e);
    if (it != chord_tolerance.end() && it->second > 0 && norm(on_new - p) <= it->second) return p;
  }
  return on_new + (p - on_old);
}

void measure_old_offsets(PlacementContext& c, int threads) {
  const std::size_t n = c.old_entities.size();
  c.old_projection.assign(n, Vec3{0, 0, 0});
  // Each chunk projects its own nodes; the largest offset per entity is
  // taken over the chunks in order afterwards, so the thread count does
  // not change it.
  c.old_offset.assign(n, -1.0);
  std::vector<double>& offset = c.old_offset;
  parallel_chunks(n, threads, 512, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t i = begin; i < end; ++i) {
      const EntityKey& e = c.old_entities[i];
      if (e.dim < 0 || e.dim > 2 || !c.old_model.has_geometry(e)) continue;
      const Vec3 p = c.old_point(static_cast<Index>(i));
      c.old_projection[i] = c.old_model.project(e, p).point;
      offset[i] = norm(p - c.old_projection[i]);
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    const EntityKey& e = c.old_entities[i];
    if (offset[i] < 0 || (e.dim != 1 && e.dim != 2)) continue;
    double& t = c.chord_tolerance[e];
    t = std::max(t, 2 * offset[i]);
  }
}

Vec3 PlacementContext::on_new_geometry(Index n, const Vec3& on_new, const Vec3& on_old_by_same_rule) const {
  if (on_new == on_old_by_same_rule) return old_point(n);
  return on_new_geometry(n, on_new);
}

Vec3 PlacementContext::displaced(Index n, const BarycentricPlacement& p) const {
  Vec3 x = old_point(n);
  for (std::size_t k = 0; k < 4; ++k) {
    if (p.of[k] == kNoIndex) continue;
    const std::size_t i = 3 * static_cast<std::size_t>(p.of[k]);
    for (std::size_t d = 0; d < 3; ++d) x[d] += p.weights[k] * (coords[i + d] - old_mesh.coords[i + d]);
  }
  return x;
}

double PlacementContext::displacement_length(Index n) const {
  const std::size_t i = static_cast<std::size_t>(n);
  if (!placed[i]) return 0;
  return norm(Vec3{coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]} - old_point(n));
}

void PlacementContext::set(Index n, const Vec3& p, PlacementMethod m) {
  const std::size_t i = static_cast<std::size_t>(n);
  for (std::size_t k = 0; k < 3; ++k) coords[3 * i + k] = p[k];
  placed[i] = 1;
  methods[i] = m;
}

int PlacementContext::new_vertex(int old_vertex) const {
  auto it = new_vertex_ids.find(old_vertex);
  if (it == new_vertex_ids.end()) throw_internal("vertex " + std::to_string(old_vertex) + " was not mapped");
  return it->second;
}

}  // namespace reassign_detail

namespace {

bool is_virtual(const MeshModel& model, EntityKey e) {
  for (const VirtualEntity& v : model.virtual_topology().entities)
    if (v.dim == e.dim && v.id == e.id) return true;
  return false;
}

// The new mesh-model entity of an old one: a virtual entity keeps its id
// (mesh-model ids are what the refs carry), a design entity follows the map.
EntityKey counterpart(EntityKey old_entity, const MeshModel& old_model, const MeshModel& new_model,
                      const DesignIdMap& map) {
  const EntityKey e{old_entity.dim,
                    is_virtual(old_model, old_entity) ? old_entity.id : map.to_new(old_entity)};
  if (!new_model.has(e)) {
    const std::string what = "the new model does not fit the mesh";
    const std::string why = "old " + entity_name(old_entity) + " corresponds to " + entity_name(e) +
                            ", which has no geometry in the new model" +
                            (is_virtual(old_model, old_entity) ? " (a virtual entity: is it in the --vt file?)" : "");
    throw_bad_input(what, new_model.design().source(), 0, why);
  }
  return e;
}

// A copy with most of its elements inverted is the mark of a map that pairs
// entities that do not correspond (a symmetric pair swapped: the mesh comes
// out mirrored), not of a change smoothing can untangle; handing it on
// gives a mesh no stage can repair. Counted over the elements that can
// invert: tets and hexes, or in the plane triangles and quads.
void refuse_inside_out(const Mesh& copy, const Validation& v, const ReassignOptions& options) {
  const bool planar = copy.dimension == 2;
  const std::size_t orientable =
      planar ? copy.block(ElementType::Triangle).size() + copy.block(ElementType::Quadrilateral).size()
             : copy.block(ElementType::Tetrahedron).size() + copy.block(ElementType::Hexahedron).size();
  if (orientable == 0 || 2 * v.inverted.count <= orientable) return;
  throw_bad_input("the entity map turns the mesh inside out", options.map_path.empty() ? options.mesh_path : options.map_path,
                  0,
                  std::to_string(v.inverted.count) + " of " + std::to_string(orientable) +
                      " elements of the copy are inverted: the map pairs entities that do not correspond (a "
                      "symmetric pair swapped?); check how each was matched (matched_by) or give the map by hand");
}

}  // namespace

const char* interior_method_name(InteriorMethod m) {
  switch (m) {
    case InteriorMethod::Background: return "background";
    case InteriorMethod::Harmonic: return "harmonic";
    case InteriorMethod::Keep: return "keep";
  }
  return "?";
}

std::optional<InteriorMethod> interior_method_from_name(const std::string& name) {
  for (InteriorMethod m : {InteriorMethod::Background, InteriorMethod::Harmonic, InteriorMethod::Keep})
    if (name == interior_method_name(m)) return m;
  return std::nullopt;
}

const char* placement_method_name(PlacementMethod m) {
  switch (m) {
    case PlacementMethod::Vertex: return "vertex";
    case PlacementMethod::ArcLength: return "arc_length";
    case PlacementMethod::FaceBackground: return "face_background";
    case PlacementMethod::FaceHarmonic: return "face_harmonic";
    case PlacementMethod::VolumeBackground: return "background";
    case PlacementMethod::VolumeHarmonic: return "harmonic";
    case PlacementMethod::Kept: return "keep";
    case PlacementMethod::FaceUV: return "face_uv";
    case PlacementMethod::Projected: return "projected";
  }
  return "?";
}

namespace {

// What to do about a ref that names no mesh-model entity but a design entity
// the mesh model takes in (a member of a composite, or an entity absorbed
// into one): the mesh was classified on the design model, as gmsh writes a
// mesh of the .geo, where the refs must be the mesh model's ids
// (ARCHITECTURE §2.2). Empty for any other ref.
std::string design_classified_hint(const MeshModel& model, EntityKey e) {
  if (model.has(e) || !model.design().has(e)) return "";
  const EntityKey into = model.absorbed_into(e);
  return "; " + entity_name(e) + " is a design-model entity that the mesh model takes into its " +
         entity_name(into) +
         ", so the mesh looks classified on the design model (as gmsh writes it): give it refs in the mesh "
         "model's ids (examples/tools/msh2medit.py MESH.msh --model MODEL.msh --vt VT.json -o MESH.mesh "
         "writes them)";
}

}  // namespace

Mesh reassign_mesh(const Mesh& old_mesh, const MeshModel& old_model, const MeshModel& new_model, const DesignIdMap& map,
                   const ReassignOptions& options, ReassignReport* report) {
  ReassignReport local;
  ReassignReport& r = report ? *report : local;
  r = ReassignReport{};
  const std::size_t node_count = old_mesh.node_count();
  check_boundary_elements(old_mesh, options.mesh_path);

  // Every ref names an entity, including those no node ends up classified
  // on (a triangle whose nodes all lie on its face's edges).
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& block = old_mesh.block(t);
    Ref checked = 0;
    for (std::size_t e = 0; e < block.size(); ++e) {
      if (e > 0 && block.refs[e] == checked) continue;
      checked = block.refs[e];
      const EntityKey entity{element_dimension(t), checked};
      if (!old_model.has(entity))
        throw_bad_input("mesh classified on entities the model does not have", options.mesh_path, 0,
                        std::string(element_type_name(t)) + " " + std::to_string(e + 1) + " lies on " +
                            entity_name(entity) + ", which the old model '" + old_model.design().source() +
                            "' (with its mesh model) does not have" + design_classified_hint(old_model, entity));
    }
  }
  r.node_entities = node_entities(old_mesh);
  std::vector<EntityKey> new_entities(node_count, EntityKey{-1, 0});
  std::map<EntityKey, EntityKey> seen;
  for (std::size_t i = 0; i < node_count; ++i) {
    const EntityKey e = r.node_entities[i];
    if (e.dim < 0) {
      ++r.unclassified_nodes;
      continue;
    }
    ++r.nodes_by_dim[static_cast<std::size_t>(e.dim)];
    auto it = seen.find(e);
    if (it == seen.end()) {
      if (!old_model.has(e))
        throw_bad_input("mesh classified on entities the model does not have", options.mesh_path, 0,
                        "node " + std::to_string(i + 1) + " lies on " + entity_name(e) + ", which the old model '" +
                            old_model.design().source() + "' (with its mesh model) does not have" +
                            design_classified_hint(old_model, e));
      it = seen.emplace(e, counterpart(e, old_model, new_model, map)).first;
    }
    new_entities[i] = it->second;
    if (!new_model.has_geometry(it->second)) ++r.nodes_without_geometry;
  }
  // Edge ends need the vertices' counterparts even where no node names them.
  std::map<int, int> new_vertex_ids;
  for (int v : old_model.ids(0)) new_vertex_ids[v] = counterpart({0, v}, old_model, new_model, map).id;

  Mesh copy = old_mesh;
  std::vector<std::int8_t> placed(node_count, 0);
  r.methods.assign(node_count, PlacementMethod::Kept);
  reassign_detail::PlacementContext c{old_mesh,     old_model,  new_model, r.node_entities, new_entities,
                                      new_vertex_ids, copy.coords, placed,    r.methods};
  c.reach = options.reach;
  std::optional<BackgroundAhead> ahead;
  if (options.ahead && options.ahead->built.valid())
    ahead = std::move(*options.ahead);
  else
    ahead = reassign_detail::start_background_ahead(c, options);
  reassign_detail::measure_old_offsets(c, ahead ? std::max(1, options.threads - 1) : options.threads);
  reassign_detail::place_vertices(c);
  reassign_detail::place_edge_nodes(c);
  if (!ahead) ahead = reassign_detail::start_background_ahead_if_global(c, options);
  if (options.faces == FaceMethod::Uv) reassign_detail::place_face_nodes_uv(c, &r.faces_uv);
  // While the background is built ahead it holds one of the threads.
  const int face_threads = ahead ? std::max(1, options.threads - 1) : options.threads;
  reassign_detail::place_face_nodes(c, face_threads, &r.faces_background, &r.faces_harmonic,
                                    options.faces == FaceMethod::Uv);
  r.built_background = reassign_detail::place_interior_nodes(c, options, std::move(ahead));
  r.face_nodes_beyond_reach = c.face_nodes_beyond_reach;
  r.interior_nodes_beyond_reach = c.interior_nodes_beyond_reach;
  if (options.local_hex && reassign_detail::is_hexahedral(old_mesh)) {
    reassign_detail::LocalHexCopy l = reassign_detail::local_hex_copy(c);
    Mesh local_mesh = old_mesh;
    local_mesh.coords = l.coords;
    const Validation v = validate_elements(local_mesh);
    r.local_copy.tried = true;
    r.local_copy.inverted = v.inverted.count + v.degenerate.count;
    r.local_copy.min_scaled_jacobian = reassign_detail::min_scaled_jacobian(local_mesh);
    r.local_copy.usual_min_scaled_jacobian = reassign_detail::min_scaled_jacobian(copy);
    // Taken where spreading the change makes the worst element worse than
    // keeping the nodes does. Where both copies have the same worst element
    // (one the change did not touch), the usual copy stays: its layers keep
    // their proportions along a sweep, which a re-sweep takes as the part's
    // node distribution (the tube: the local copy's is one stretched layer).
    r.local_copy.kept =
        r.local_copy.inverted == 0 && r.local_copy.min_scaled_jacobian > r.local_copy.usual_min_scaled_jacobian;
    if (r.local_copy.kept) {
      copy.coords = std::move(l.coords);
      r.methods = std::move(l.methods);
      r.face_nodes_beyond_reach = r.interior_nodes_beyond_reach = 0;
    }
  }

  r.displacement.assign(3 * node_count, 0.0);
  double sum = 0;
  for (std::size_t i = 0; i < node_count; ++i) {
    ++r.nodes_by_method[static_cast<std::size_t>(r.methods[i])];
    double d2 = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const double d = copy.coords[3 * i + k] - old_mesh.coords[3 * i + k];
      r.displacement[3 * i + k] = d;
      d2 += d * d;
    }
    const double d = std::sqrt(d2);
    if (d2 > 0) ++r.nodes_moved;
    sum += d;
    if (r.max_displacement_node == kNoIndex || d > r.max_displacement) {
      r.max_displacement = d;
      r.max_displacement_node = static_cast<Index>(i);
    }
  }
  r.mean_displacement = node_count ? sum / static_cast<double>(node_count) : 0;
  const int top = copy.top_dimension();
  for (const ElementBlock& b : copy.blocks) {
    if (element_dimension(b.type) != top) continue;
    const std::size_t per = static_cast<std::size_t>(nodes_per_element(b.type));
    for (std::size_t e = 0; e < b.size(); ++e)
      for (std::size_t k = 0; k < per; ++k) {
        const std::size_t n = 3 * static_cast<std::size_t>(b.nodes[e * per + k]);
        if (r.displacement[n] != 0 || r.displacement[n + 1] != 0 || r.displacement[n + 2] != 0) {
          ++r.elements_touched;
          break;
        }
      }
  }
  r.model_size = new_model.design().diagonal();
  r.validation = validate_elements(copy, options.threads);
  refuse_inside_out(copy, r.validation, options);
  return copy;
}

}  // namespace pam
