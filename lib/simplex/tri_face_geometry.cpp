#include "simplex/tri_face_geometry.h"

#include <cmath>

#include "simplex/simplex_geometry.h"

namespace pam::simplex {

bool TriFaceGeometry::has_face(Ref face) const {
  return model_ && model_->has({2, face}) && model_->has_geometry({2, face});
}

bool TriFaceGeometry::has_edge(Ref edge) const {
  return model_ && model_->has({1, edge}) && model_->has_geometry({1, edge});
}

Vec3 TriFaceGeometry::normal(Ref face, const Vec3& p) const {
  if (!has_face(face)) return {0, 0, 0};
  const Projection pr = model_->project({2, face}, p);
  if (pr.on.dim != 2 || pr.piece == kNoIndex) return {0, 0, 0};
  const DesignModel& d = model_->design();
  const auto& tri = d.face_triangles(pr.on.id)[pr.piece];
  return normalized(triangle_normal(d.node_point(tri[0]), d.node_point(tri[1]), d.node_point(tri[2])));
}

Vec3 TriFaceGeometry::project_to_face(Ref face, const Vec3& p, double* moved) const {
  *moved = 0;
  if (!has_face(face)) return p;
  const Projection pr = model_->project({2, face}, p);
  *moved = pr.distance;
  return pr.point;
}

Vec3 TriFaceGeometry::edge_midpoint(Ref edge, const Vec3& a, const Vec3& b, double* moved) const {
  const Vec3 chord = 0.5 * (a + b);
  *moved = 0;
  if (!has_edge(edge)) return chord;
  double ta = model_->parameter_of(edge, a), tb = model_->parameter_of(edge, b);
  const auto ends = model_->edge_vertices(edge);
  if (ends[0] == ends[1] && std::abs(ta - tb) > 0.5) {
    // A closed edge: the short way round passes its corner.
    if (ta < tb) ta += 1; else tb += 1;
  }
  double t = 0.5 * (ta + tb);
  if (t > 1) t -= 1;
  Vec3 m = model_->point_at(edge, t);
  if (!(distance(m, chord) <= distance(a, b))) m = model_->project({1, edge}, chord).point;
  *moved = distance(m, chord);
  return m;
}

}  // namespace pam::simplex
