#pragma once
// What the triangle refinement asks of the model: the normal of a face near
// a point (to tell a flip or an insertion that folds a surface mesh), the
// projection of a new node onto its face, and the point halfway along a
// model edge between two of its nodes. Without a model (or for refs the
// model lacks) the discrete mesh is the geometry: nodes stay where they are
// put and normals come from the mesh itself.

#include <cstring>
#include <unordered_map>

#include "geom/vec3.h"
#include "mesh/mesh.h"
#include "vt/mesh_model.h"

namespace pam::simplex {

class TriFaceGeometry {
 public:
  explicit TriFaceGeometry(const MeshModel* model) : model_(model) {}

  bool has_face(Ref face) const;
  bool has_edge(Ref edge) const;
  // Unit normal of the model face's triangle closest to p (its orientation
  // is the geometry mesh's, so callers compare it up to sign); zero when
  // the face has no geometry.
  // Remembered by (face, p) exactly: a flip is weighed against the normals
  // at the centroids of the triangles it replaces, and the same triangles
  // are weighed again and again (the surface remesh's Delaunay flips on
  // lbracket xlarge's region spent most of their time projecting the same
  // points; docs/remesh.md). One object per thread.
  Vec3 normal(Ref face, const Vec3& p) const;
  // Closest point of the face to p, and how far p moved; p itself when the
  // face has no geometry.
  Vec3 project_to_face(Ref face, const Vec3& p, double* moved) const;
  // The point of model edge `edge` halfway (in arc length) between a and b,
  // which lie on it; the chord midpoint when the edge has no geometry or the
  // arc-length midpoint is implausibly far from it (more than |ab|).
  Vec3 edge_midpoint(Ref edge, const Vec3& a, const Vec3& b, double* moved) const;

 private:
  struct NormalKey {
    Ref face;
    double x, y, z;
    bool operator==(const NormalKey& o) const {
      // Bitwise: the same point, not merely an equal one (0.0 and -0.0).
      return face == o.face && std::memcmp(&x, &o.x, 3 * sizeof(double)) == 0;
    }
  };
  struct NormalKeyHash {
    std::size_t operator()(const NormalKey& k) const;
  };

  const MeshModel* model_;
  mutable std::unordered_map<NormalKey, Vec3, NormalKeyHash> normals_;
};

}  // namespace pam::simplex
