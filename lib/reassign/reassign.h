#pragma once
// Mesh reassignment (§4.1): the old mesh, same connectivity, placed on the
// new model entity by entity in the order of the hierarchy: vertex nodes on
// the new vertices; edge nodes at the same normalised arc length of the new
// edge; face nodes at the same normalised (u, v), or by a background
// triangulation of the face's boundary nodes (§4.1.1), or a harmonic map
// (in the face's (u, v) where both models give them) where the face has no
// planar projection, then projected onto the new face; interior nodes by a
// tetrahedral background mesh, a harmonic extension, or kept in place.
// Every node and element keeps its index and ref.

#include <array>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/validate.h"
#include "reassign/background_mesh.h"
#include "reassign/design_id_map.h"
#include "vt/mesh_model.h"

namespace pam {

enum class InteriorMethod { Background, Harmonic, Keep };
// "background", "harmonic", "keep".
const char* interior_method_name(InteriorMethod m);
std::optional<InteriorMethod> interior_method_from_name(const std::string& name);

// Face nodes: Uv: the same normalised (u, v) where the old mesh and both
// models carry them (place_face_nodes_uv.h), the background method for the
// rest; Background: the background method for every face.
enum class FaceMethod { Uv, Background };
// "uv", "background".
const char* face_method_name(FaceMethod m);
std::optional<FaceMethod> face_method_from_name(const std::string& name);

// How one node was placed.
enum class PlacementMethod : std::int8_t {
  Vertex,            // at its new model vertex
  ArcLength,         // same normalised arc length on the new edge
  FaceBackground,    // barycentric in the face's background triangulation, projected
  FaceHarmonic,      // harmonic map of the face's boundary change (of (u, v), else 3D), projected
  VolumeBackground,  // barycentric in the tetrahedral background mesh
  VolumeHarmonic,    // harmonic extension of the boundary displacement
  Kept,              // old position (--interior keep, or a node of no element)
  FaceUV,            // same normalised (u, v) on the new face, projected
  Projected,         // its old point projected onto its new edge or face (a hex mesh's local copy)
};
constexpr int kPlacementMethodCount = 9;
// "vertex", "arc_length", "face_background", "face_harmonic", "background", "harmonic", "keep", "face_uv",
// "projected".
const char* placement_method_name(PlacementMethod m);

// The nodes the interior step triangulates (placed by the vertex, edge and
// face steps) and places (not placed, on an element), both ascending.
struct InteriorSplit {
  std::vector<Index> boundary, interior;
  bool operator==(const InteriorSplit&) const = default;
};

// The volume background (§4.1.1) being built on its own thread. It depends
// only on the old coordinates and on the split, so it can be built while the
// boundary is placed, or, from the old mesh alone, while the models load;
// a large, serial part of reassign on big meshes (CGAL; docs/reassign.md).
struct BackgroundAhead {
  InteriorSplit split;  // the split it is built for
  std::future<VolumeBackground> built;
};

struct ReassignOptions;
// Starts the volume background from the old mesh alone, predicting that the
// boundary steps place exactly the nodes of its boundary elements
// (triangles, quads, edges) and corners: true unless an entity lacks
// geometry in the new model (a split face), whose nodes are placed as
// interior ones. nullopt when reassign will not build one (another interior
// method, a stored background, no volume) or options.threads < 2.
std::optional<BackgroundAhead> start_background_ahead(const Mesh& old_mesh, const ReassignOptions& options);

struct ReassignOptions {
  InteriorMethod interior = InteriorMethod::Background;
  FaceMethod faces = FaceMethod::Uv;
  // A volume background built before for this old mesh (background_file.h);
  // nullptr: build it (when the interior method needs one).
  const VolumeBackground* background = nullptr;
  std::string mesh_path;  // names the old mesh in errors
  std::string map_path;   // names the entity map in errors (empty: the ids were the map)
  // Threads for placing face nodes (projections); the copy is the same for any count.
  int threads = 1;
  // A background started by start_background_ahead for this old mesh and
  // these options: reassign_mesh takes it (moves from it) when the split it
  // finds is the predicted one, and builds the background in turn when not,
  // so the copy does not depend on it. nullptr: with threads > 1 reassign
  // starts one itself once the models have classified the nodes.
  BackgroundAhead* ahead = nullptr;
  // How far a moved node's displacement reaches into its faces and volumes,
  // in multiples of its length (change_reach.h): nodes beyond every reach
  // keep their old position. 0: the whole entity (the paper's background
  // mesh over all of an entity's boundary nodes), which also reproduces an
  // affine change exactly.
  double reach = 0;
  // A hexahedral mesh (or planar quads): also make the local copy
  // (local_hex_copy.h: edge and face nodes projected from their old point,
  // interior nodes kept) and keep it where it inverts nothing and its least
  // scaled Jacobian is better than the usual copy's.
  bool local_hex = false;
};

struct ReassignReport {
  std::vector<EntityKey> node_entities;    // #nodes, old mesh-model entity ({-1, 0}: none)
  std::vector<PlacementMethod> methods;    // #nodes
  std::vector<double> displacement;        // 3 * #nodes, new - old
  std::array<std::size_t, 4> nodes_by_dim{};  // by the dimension of the node's entity
  std::size_t unclassified_nodes = 0;      // on no element (kept)
  std::size_t nodes_without_geometry = 0;  // on a split entity, placed as interior nodes
  std::array<std::size_t, kPlacementMethodCount> nodes_by_method{};
  std::size_t faces_background = 0;        // faces placed by their background triangulation
  std::size_t faces_harmonic = 0;          // faces without a planar parameterisation
  std::size_t faces_uv = 0;                // faces with nodes placed by (u, v)
  // Nodes to place that no moved node's reach got to (options.reach): face
  // nodes projected from their old position, interior nodes kept.
  std::size_t face_nodes_beyond_reach = 0;
  std::size_t interior_nodes_beyond_reach = 0;
  // Nodes the copy moved from their old position (the others are kept bit
  // for bit), and the top-dimensional elements with at least one of them:
  // the part of the mesh the change touched.
  std::size_t nodes_moved = 0;
  std::size_t elements_touched = 0;
  double max_displacement = 0;
  double mean_displacement = 0;
  Index max_displacement_node = kNoIndex;
  double model_size = 0;                   // bounding-box diagonal of the new design model
  // The volume background built in this run (to save with --background).
  std::optional<VolumeBackground> built_background;
  // The copy's element checks (exact predicates); its conformity is the old
  // mesh's, the connectivity being kept, and is not checked again.
  Validation validation;
  // options.local_hex: whether the local copy was made and kept, the least
  // scaled Jacobian of it and of the usual copy, and its inverted elements.
  struct LocalCopy {
    bool tried = false;
    bool kept = false;
    double min_scaled_jacobian = 0;
    double usual_min_scaled_jacobian = 0;
    std::size_t inverted = 0;
  } local_copy;
};

// old_model: the mesh model the old mesh's refs name (on the old design
// model); new_model: the same mesh model on the new design model; map: old
// -> new design ids. Throws BadInput when the mesh names an entity the old
// model lacks, when an entity has no counterpart or no geometry in the new
// model, or when a given background belongs to other interior nodes.
Mesh reassign_mesh(const Mesh& old_mesh, const MeshModel& old_model, const MeshModel& new_model, const DesignIdMap& map,
                   const ReassignOptions& options, ReassignReport* report);

}  // namespace pam
