#pragma once
// remesh-region's last resort: the whole mesh filled again inside the new
// model's own surface. Where the copy's boundary crosses itself (a revolve
// swept far past its old angle, its faces' nodes carried over in (u, v):
// the faces fold through each other, docs/remesh.md) no region around the
// fold can be filled, since every region has the fold in its surface, and
// the surface remesh refines triangles where they are, so it cannot unfold
// them either. The new design model is itself a conforming triangulation of
// every face of the changed part (gmsh's surface mesh of it), made for the
// new geometry: the paper's partial re-meshing at its limit, the whole
// part, on that surface, which is the route the original was made by
// (gmsh's surface, then TetGen).
//
// Every part of `region` (the whole mesh: one part per volume) gets as its
// surface the design triangles of the mesh-model faces bounding its volume
// (a composite face's member faces together), each shell of them oriented
// so that the part lies on its positive side (tet_faces.h's order): the
// shell enclosing the most volume outward, the others (cavities) inward.
// The mesh gets the model's faces as its triangles (one ref per mesh-model
// face), its edges' polylines as its edge elements and its vertices as
// corners (node ref the vertex id), coarsened to the mesh's sizes where
// they are given: nothing of the copy's surface is kept,
// and its nodes go once its tets do. A new node's lineage is the old
// boundary triangle nearest it on the same faces.
//
// It refuses (`failure` says why, the region is left alone) a part whose
// ref is no mesh-model volume or is the ref of another part, a volume
// without bounding faces or with a face the model has no triangles for,
// and a surface that is not closed (a side of its triangles not used by
// exactly two of them).

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "remesh/region.h"
#include "remesh/surface_remesh.h"
#include "vt/mesh_model.h"

namespace pam::remesh {

struct ModelSurface {
  SurfaceRemesh surface;  // changed, with every input triangle and edge replaced
  std::string failure;    // empty when the parts were given the model's surface
  std::int64_t surface_collapses = 0;  // of the model's surface, to the sizes asked for
};

// The sizes the filled mesh should have: a design model is made finer than
// the analysis mesh (the chord error of its triangles is how close the
// tools follow the CAD), so its surface is coarsened to them first by
// coarsen's triangle engine (each face, edge and vertex kept; an edge is
// short below 1/sqrt(2) of its target), a node's target the size at the
// nearest old boundary triangle, interpolated.
struct ModelSurfaceSizing {
  std::vector<double> input_size;  // per input node: the size the mesh should have there
  double radius_edge = 1.6;        // the bound a collapse may take a surface triangle to
};

// `radius_edge`: the bound the report's bad_before / bad_after count against.
// `sizing`: null keeps the model's surface as it is.
ModelSurface model_surface(const Mesh& mesh, Region& region, const MeshModel& model, double radius_edge,
                           const ModelSurfaceSizing* sizing = nullptr);

}  // namespace pam::remesh
