#include "simplex/tri_face_geometry.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "simplex/simplex_geometry.h"

namespace pam::simplex {

bool TriFaceGeometry::has_face(Ref face) const {
  return model_ && model_->has({2, face}) && model_->has_geometry({2, face});
}

bool TriFaceGeometry::has_edge(Ref edge) const {
  return model_ && model_->has({1, edge}) && model_->has_geometry({1, edge});
}

std::size_t TriFaceGeometry::NormalKeyHash::operator()(const NormalKey& k) const {
  std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.face)) * 0x9E3779B97F4A7C15ull;
  for (const double* v : {&k.x, &k.y, &k.z}) {
    std::uint64_t bits;
    std::memcpy(&bits, v, sizeof bits);
    h ^= bits + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  }
  return static_cast<std::size_t>(h);
}

Vec3 TriFaceGeometry::normal(Ref face, const Vec3& p) const {
  if (!has_face(face)) return {0, 0, 0};
  const NormalKey key{face, p[0], p[1], p[2]};
  if (const auto it = normals_.find(key); it != normals_.end()) return it->second;
  Vec3 n{0, 0, 0};
  const Projection pr = model_->project({2, face}, p);
  if (pr.on.dim == 2 && pr.piece != kNoIndex) {
    const DesignModel& d = model_->design();
    const auto& tri = d.face_triangles(pr.on.id)[pr.piece];
    n = normalized(triangle_normal(d.node_point(tri[0]), d.node_point(tri[1]), d.node_point(tri[2])));
  }
  normals_.emplace(key, n);
  return n;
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
