#pragma once
// The model's faces inside the region meshed again on the new geometry
// (issue 21, point 2; docs/remesh.md): TetGen's -Y keeps every surface
// triangle, so a boundary triangle over the gate's bound would stay, and
// the tets on it with it. The region's boundary and interface triangles
// (those whose every tet is cut out) are refined in 2D on the surface by
// refine's triangle engine (refine/refine_triangles.h: flips toward
// Delaunay, circumcentres projected onto their model face, edge midpoints
// onto the model edge, each face in its own geometry) to the gate's
// radius-edge bound for the surface (tighter than the gate's) and to the sizes of the kept mesh around (to the bound
// alone where the size makes it run away; a fan of ever thinner triangles
// on one fixed side ends the refinement early, as one that ran away). The sides that belong to a
// kept tet (the patch's border against the kept mesh) are fixed, never
// split or flipped, so the result still conforms; inside the region a
// model edge may be split, its new node on the model edge. Patches with no
// triangle over the bound or the size come back as they are, and so does
// a connected piece of the patch whose refinement, to the bound alone too,
// ran away, made a degenerate triangle or did not lower its count over
// the bound (the rest is refined again without it).
//
// The region's part surfaces are rewritten with the new triangles, each
// oriented as the triangle it descends from was in that part's list, and
// each part records how much the enclosed volume changed (the filling's
// volume check, fill_hole.h).

#include <cstdint>
#include <span>
#include <vector>

#include "lineage/insertion.h"
#include "mesh/mesh.h"
#include "remesh/region.h"
#include "remesh/tet_faces.h"
#include "vt/mesh_model.h"

namespace pam::remesh {

struct SurfaceRemesh {
  bool changed = false;  // any triangle remeshed
  // The input with its new surface nodes appended (after every input node)
  // and its triangles and edges: the kept ones in their input order, then
  // the new ones; tets as they were.
  Mesh mesh;
  // Per triangle / edge of `mesh`: its index in the input's block, or
  // kNoIndex when new.
  std::vector<Index> triangle_source, edge_source;
  // One per new node, in node order: kind BoundaryFace (entity: the face
  // ref) or BoundaryEdge (the edge ref), the input triangle under it (in the
  // input's triangle block) and its weights there.
  std::vector<lineage::Insertion> insertions;
  // The size at every node of `mesh` (the input's; at a new node the mean
  // length of its sides in the new triangles).
  std::vector<double> node_size;
  std::int64_t patch_triangles = 0;  // triangles whose every tet is in the region
  std::int64_t bad_before = 0, bad_after = 0;  // of them, over the radius-edge bound
  std::int64_t triangles_removed = 0, triangles_created = 0;
  std::int64_t fixed_sides = 0;
  // Patch triangles left as they were because their component's
  // refinement ran away or made a degenerate triangle.
  std::int64_t dropped_triangles = 0;
  // Pairs of triangles the refined patch crossed itself at, over its
  // rounds (their patch triangles refined again, then left as they were).
  std::int64_t crossings = 0;
};

// `node_size`: one per input node (carried into SurfaceRemesh::node_size). The region's parts are rewritten in
// place when the surface changes. `radius_edge` is the gate's bound (a triangle over it is bad, and a
// component whose refinement leaves as many of those as it had is left as it was); the patch is refined to
// `refine_radius_edge`, at most that: a tet on a triangle near the gate's bound is over it (its circumradius
// is at least the triangle's, its shortest edge at most the triangle's), and TetGen's -Y cannot split the
// triangle to mend it.
SurfaceRemesh remesh_surface(const Mesh& mesh, const TetFaces& faces, Region& region, const MeshModel& model,
                             std::span<const double> node_size, double radius_edge, double refine_radius_edge);

// Per tet: 1 when a triangle element over the radius-edge bound is one of
// its faces (the tets the surface remesh needs in the region).
std::vector<std::uint8_t> tets_on_bad_triangles(const Mesh& mesh, double radius_edge);

}  // namespace pam::remesh
