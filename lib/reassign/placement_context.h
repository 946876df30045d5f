#pragma once
// What the placement steps of reassign (place_*.cpp) share: the two mesh
// models, each node's entity in both, and the copy's coordinates and
// methods being filled in. Internal to lib/reassign.

#include <map>
#include <optional>
#include <vector>

#include "mesh/mesh.h"
#include "reassign/reassign.h"
#include "vt/mesh_model.h"

namespace pam::reassign_detail {

struct PlacementContext {
  const Mesh& old_mesh;
  const MeshModel& old_model;
  const MeshModel& new_model;
  const std::vector<EntityKey>& old_entities;  // #nodes
  const std::vector<EntityKey>& new_entities;  // #nodes, the counterparts
  const std::map<int, int>& new_vertex_ids;    // old mesh-model vertex -> new
  std::vector<double>& coords;                 // 3 * #nodes, the copy
  std::vector<std::int8_t>& placed;            // #nodes, 1 once a node has its new position
  std::vector<PlacementMethod>& methods;       // #nodes
  // Each boundary node's projection onto its old entity (measure_old_offsets
  // fills it; the nodes' old offsets from the old geometry), and per old
  // edge and face the geometry's own chordal tolerance there: twice the
  // largest such offset of its nodes (0 for a straight edge or a plane,
  // whose nodes lie on the facets).
  std::vector<Vec3> old_projection = {};
  std::vector<double> old_offset = {};  // #nodes, -1 where not measured
  std::map<EntityKey, double> chord_tolerance = {};
  // ReassignOptions::reach, and the nodes to place no reach got to.
  double reach = 0;
  std::size_t face_nodes_beyond_reach = 0;
  std::size_t interior_nodes_beyond_reach = 0;

  Vec3 old_point(Index n) const;
  // Where the new geometry puts node n: the point `on_new` found on its new
  // entity, plus the node's old offset from the old geometry (old point
  // minus its projection onto its old entity). The geometry is a fine
  // discretization of the CAD; a mesh node lies on the CAD, a little off
  // the facets, and keeps that sub-tolerance offset instead of snapping onto
  // them, so a model reassigned onto itself moves nothing.
  // Where on_new is the old projection itself (the geometry there did not
  // change), the old point exactly; and on a curved edge or face, where the
  // old point is within the entity's chordal tolerance of on_new: a
  // design model of the changed part tessellates an unchanged face anew,
  // with other facets that approximate the same surface, and a node the
  // change did not touch must not move by the difference (docs/reassign.md).
  Vec3 on_new_geometry(Index n, const Vec3& on_new) const;
  // The same for a rule other than projection (an edge's arc length): the
  // old point exactly where the rule gives the new geometry the point it
  // gives the old one, on_new + the offset from the old projection otherwise.
  Vec3 on_new_geometry(Index n, const Vec3& on_new, const Vec3& on_old_by_same_rule) const;
  // Old point of n moved by sum_k weights[k] * (displacement of node of[k]).
  Vec3 displaced(Index n, const BarycentricPlacement& p) const;
  // |new - old| of a placed node; 0 for one not placed.
  double displacement_length(Index n) const;
  void set(Index n, const Vec3& p, PlacementMethod m);
  // New id of an old mesh-model vertex.
  int new_vertex(int old_vertex) const;
};

// Fills c.old_projection and c.chord_tolerance (on up to `threads` threads;
// the result does not depend on the count).
void measure_old_offsets(PlacementContext& c, int threads);
void place_vertices(PlacementContext& c);
void place_edge_nodes(PlacementContext& c);
// Adds the faces placed by each method to the counts.
// threads: the nodes of a face are placed on up to that many threads (each
// from placed nodes only, so the result does not depend on the count).
// uv_where_the_plane_fails: a face whose old patch projects one to one onto
// its plane but whose new face does not is mapped in its (u, v) where both
// models parameterise it (FaceMethod::Uv); false: the plane wherever the
// old patch projects, as §4.1.1 (FaceMethod::Background).
void place_face_nodes(PlacementContext& c, int threads, std::size_t* faces_background, std::size_t* faces_harmonic,
                      bool uv_where_the_plane_fails = true);
// The background built ahead (reassign.h) from the classification, which
// says exactly which nodes the vertex, edge and face steps place (a node on
// a vertex, edge or face with geometry in the new model), for a caller that
// did not start one from the mesh alone. nullopt when the interior step
// needs none or threads < 2.
std::optional<BackgroundAhead> start_background_ahead(const PlacementContext& c, const ReassignOptions& options);
// With a reach (options.reach > 0), the same once the vertices and edges are
// placed, when at least 90% of their nodes moved: a change that moves the
// model's edges nearly everywhere takes in every interior node, whose
// whole-volume background is then built while the faces are placed. The copy
// does not depend on it (a background built ahead for another split is
// dropped). nullopt otherwise, or without a reach.
std::optional<BackgroundAhead> start_background_ahead_if_global(const PlacementContext& c, const ReassignOptions& options);

// Places every node not yet placed that lies on an element. Returns the
// volume background when it built one. `ahead` is taken when it was built
// for the split found now; otherwise the background is built here (the same
// triangulation: it depends on the split only).
std::optional<VolumeBackground> place_interior_nodes(PlacementContext& c, const ReassignOptions& options,
                                                     std::optional<BackgroundAhead> ahead = std::nullopt);

}  // namespace pam::reassign_detail
