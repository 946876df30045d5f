#pragma once
// Where a node a sheet operation makes or moves goes on its model entity:
// a face node projected onto the face's geometry, an edge node at an arc
// length of the model edge, a volume node where it is. Without a model
// (or on an entity without geometry, a virtual split) nodes stay where
// the straight construction put them.

#include "geom/vec3.h"
#include "hex/hex_mesh.h"
#include "vt/mesh_model.h"

namespace pam::hex {

// p moved onto entity e's geometry (the closest point; vertices and
// volumes: p itself).
Vec3 on_entity(const MeshModel* model, NodeEntity e, const Vec3& p);

// The point at fraction t of the way from a to b along model edge `edge`
// by arc length (a and b on that edge, or at its vertices); the straight
// point projected onto it when the edge's parameters cannot order them.
Vec3 along_model_edge(const MeshModel* model, Ref edge, const Vec3& a, const Vec3& b, double t);

// True when the placement used model geometry (a projection or an arc).
bool placed_on_geometry(const MeshModel* model, NodeEntity e);

}  // namespace pam::hex
