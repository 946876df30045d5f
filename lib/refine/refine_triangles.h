#pragma once
// Delaunay refinement of a triangle mesh after its model changed (paper
// §5.1.1, Figures 7 and 8), for planar 2D meshes and for surface meshes,
// each face (triangle ref) in its own geometry:
//  (1) Lawson edge flips toward the constrained Delaunay triangulation on
//      the sides of triangles over the bound, never across a constrained
//      edge (boundary, edge elements, curves between faces of different
//      refs) and never folding a surface;
//  (2) the radius-edge ratio of every triangle;
//  (3) while a triangle's radius-edge ratio exceeds B (or, with a target
//      size, a side exceeds 1.5 times its target: one H, or the mean of
//      its nodes' sizes in a size map), insertion of its
//      circumcentre (on a surface projected onto the triangle's model face)
//      followed by flips; Ruppert's rule: a circumcentre that falls beyond a
//      constrained edge or inside one's diametral circle splits that edge at
//      its midpoint instead, the new node placed on the model edge.
// A mesh with no triangle over the bound (or the size) is returned as it
// is, without flips. Triangles are taken worst first, ties by lower index. Untouched triangles
// keep their node ids and come out first in their input order; new nodes
// are appended.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/mesh.h"
#include "refine/refine_tets.h"
#include "size/size_field.h"
#include "size/size_map.h"
#include "vt/mesh_model.h"

namespace pam::simplex {
class TriComplex;
}

namespace pam::refine {

using sizing::SizeMap;

struct RefineTriangleOptions {
  double radius_edge = 2.0;  // B; radius-edge 2 is a smallest angle of 14.48 degrees
  double size = 0;           // H; 0: no sizing
  SizeMap size_map;          // one target size per input node instead of one H
  bool swap = true;
  bool insert = true;
  // Insertions allowed; negative: 10 * (bad triangles after step 1) + 1000.
  std::int64_t max_insertions = -1;
  // A constrained edge shorter than this fraction of the bounding-box
  // diagonal is never split (the guard that ends refinement near small
  // input angles).
  double min_split_fraction = 1e-4;
  // Surface meshes: how far (degrees) a new triangle may turn away from its
  // face's normal, unless the triangles it replaces already did more.
  double fold_angle = 30.0;
  // Sides (input node pairs, either order) never split: the border of a
  // patch cut out of a larger mesh, which must stay as it is so that the
  // patch still fits the rest (remesh-region's surface remesh). Each must
  // be a constrained segment (a side of one triangle, or an edge element),
  // so no flip removes it either. A circumcentre that encroaches one goes
  // in all the same; one beyond it, or on it, gives way to the midpoint of
  // the triangle's longest side that is not fixed. Empty for refine.
  std::vector<std::array<Index, 2>> fixed_sides;
  // How many circumcentres one fixed side may stop (beyond it or on it)
  // before the refinement is taken to have run away and ends there
  // (TriangleRefineStats::ran_away_from); 0: no limit. A circumcentre
  // beyond a side is that of a triangle obtuse across it, and the midpoint
  // of its longest free side makes another, thinner one on the same side:
  // with the side fixed, that repeats until the insertion budget
  // (remesh-region's surface remesh, docs/refine_triangles.md).
  std::int64_t max_fixed_side_blocks = 0;
  // Another reason for step 3 instead of radius-edge and size (lib/packing's
  // gaps): a live triangle is refined while this is > 1, worst first, as a
  // bad triangle is; it is given the complex, the triangle and the size
  // field (the map, new nodes interpolated). Empty for refine.
  std::function<double(const simplex::TriComplex&, Index, const sizing::SizeField&)> criterion;
};

// The tet engine's options carried over to the triangle engine (refine
// dispatches a triangle mesh to it with the tool's flags): radius-edge,
// size and size map, swap, insert, max insertions and the short-edge guard;
// the fold angle keeps its default.
RefineTriangleOptions triangle_refine_options(const RefineOptions& tet_options);

// Area of one face (triangle ref) before and after.
struct FaceAreaChange {
  Ref ref = 0;
  double before = 0;
  double after = 0;
  double relative_change() const { return before != 0 ? (after - before) / before : 0; }
};

struct TriangleRefineStats {
  bool planar = true;
  std::int64_t triangles_before = 0, triangles_after = 0;
  std::int64_t nodes_before = 0, nodes_after = 0;
  std::int64_t bad_input = 0;         // triangles over the bound as given (the paper's count)
  std::int64_t bad_before = 0;        // after step 1 (flips)
  std::int64_t bad_after = 0;
  std::int64_t oversized_before = 0;  // a side over 1.5 x its target (with a size), after step 1
  std::int64_t oversized_after = 0;
  std::int64_t sizes_graded = 0;       // map sizes lowered by the gradation limit
  std::int64_t insertions_interior = 0;  // circumcentres
  std::int64_t insertions_edge = 0;      // constrained-edge midpoints
  std::int64_t rejected = 0;             // attempts that inserted nothing
  std::int64_t skipped_short_edges = 0;
  // Bad triangles left alone because their smallest angle lies between two
  // constrained edges: it is an angle of the input domain, which no
  // insertion can widen (splitting there only cascades toward the corner).
  std::int64_t skipped_input_angles = 0;
  std::int64_t max_insertions = 0;
  std::int64_t swap_flips = 0;    // step 1
  std::int64_t repair_flips = 0;  // after insertions
  std::int64_t kept = 0, created = 0, removed = 0;  // triangles
  double max_projection = 0;  // largest distance a new node moved onto the model
  double worst_radius_edge_before = 0, worst_radius_edge_after = 0;
  double min_angle_before = 0, min_angle_after = 0;  // degrees
  std::vector<FaceAreaChange> faces;                  // by increasing ref
  double max_relative_area_change = 0;
  bool target_met = true;
  // With max_fixed_side_blocks: the input triangle that the triangle whose
  // circumcentre went over the limit descends from, when the refinement
  // ended there; kNoIndex when it did not.
  Index ran_away_from = kNoIndex;
  std::int64_t insertions() const { return insertions_interior + insertions_edge; }
};

struct TriangleRefineResult {
  Mesh mesh;
  TriangleRefineStats stats;
  // One per new node, in node order; kind Interior (entity: the face ref) or
  // BoundaryEdge (entity: the edge ref), tet fields unused.
  std::vector<lineage::Insertion> insertions;
  // Per output element, the input element it is (cell order), kNoIndex when created.
  std::vector<Index> element_source;
  // With a size map: the map at every output node (new nodes interpolated).
  std::vector<double> node_size;
  // Per output triangle, the input triangle (in its block) it descends from:
  // itself when kept, the one whose piece it is when created.
  std::vector<Index> triangle_origin;
};

// A 2D mesh (dimension 2) is refined in the plane; otherwise the triangles
// are a surface. model may be null: new nodes then stay on the discrete
// geometry, exact for polygonal models. Throws BadInput for a mesh the
// engine cannot work on (volume elements, quads, an inverted planar triangle).
TriangleRefineResult refine_triangles(const Mesh& mesh, const MeshModel* model, const RefineTriangleOptions& options);

// Counts of a triangle mesh's quality against a bound (for reports and tests).
struct TriangleQualityCount {
  std::int64_t over_bound = 0;
  double worst_radius_edge = 0;
  double min_angle = 180;
};
TriangleQualityCount triangle_quality(const Mesh& mesh, double radius_edge_bound);

}  // namespace pam::refine
