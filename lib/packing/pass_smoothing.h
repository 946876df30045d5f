#pragma once
// The pass's last step (packing.h, step 7): the guarded smoothing of what
// the insertions and removals left past the quality bounds. The guarded
// removal keeps a cavity past B that it found so, and the final step's
// insertions are refused by refine's floor at a few places (a tet with
// faces on two boundary entities, say); moving the nodes of those elements
// and of one ring around them, with the bounds as the guard of every move,
// takes the rest. It is the smoothing the pipeline runs after refine
// (smooth --method optimize --iterations 2 --only-below the bounds
// --layers 1 --keep the bounds), done in the pass so that the pass alone
// ends within its bounds: the same move guards (smooth/move_guard.h), no
// connectivity change, nodes on the model's entities moved along them.

#include <cstddef>

#include "mesh/mesh.h"
#include "vt/mesh_model.h"

namespace pam::packing {

struct PassSmoothingOptions {
  double radius_edge = 2.0;   // B: tets and triangles
  double min_dihedral = 0;    // D, tets; 0: no dihedral bound
  int iterations = 2;         // optimisation sweeps
  int layers = 1;             // rings of elements around those past the bounds
  int threads = 1;
};

struct PassSmoothing {
  std::size_t region_elements = 0;  // the elements past the bounds and their rings
  std::size_t nodes_moved = 0;
};

// Smooths `mesh` in place on `model` (the mesh's own model; its nodes lie
// on its entities). For a mesh with some element past the bounds (the
// region is empty otherwise).
PassSmoothing smooth_past_bounds(Mesh& mesh, const MeshModel& model, const PassSmoothingOptions& options);

}  // namespace pam::packing
