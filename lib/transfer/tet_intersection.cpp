#include "transfer/tet_intersection.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace pam::transfer {

namespace {

using Polygon = std::vector<Vec3>;

// The faces of tet t, each wound so its normal points out.
std::vector<Polygon> tet_faces(const Tet& t) {
  const bool positive = det3(t[1] - t[0], t[2] - t[0], t[3] - t[0]) > 0;
  // Faces opposite each vertex, wound so their normal points to that
  // vertex in a positive tet (orient3d's convention), so outward once swapped.
  std::vector<Polygon> f = {{t[1], t[3], t[2]}, {t[0], t[2], t[3]}, {t[0], t[3], t[1]}, {t[0], t[1], t[2]}};
  if (positive)
    for (Polygon& p : f) std::swap(p[1], p[2]);
  return f;
}

// Keeps the part of the convex polyhedron `faces` where dot(n, x) <= d,
// and closes the cut with the cap: the points where the faces' edges
// cross the plane and the kept vertices on it, in angular order around
// their mean. Ordered by angle rather than chained edge to edge, the cap
// stays right where the plane passes through a vertex or along an edge or
// a face (hex splits and structured meshes give such planes exactly):
// there a face's cut degenerates to a point, and chaining took the wrong
// successor.
std::vector<Polygon> clip(const std::vector<Polygon>& faces, const Vec3& n, double d) {
  std::vector<Polygon> out;
  Polygon on_plane;
  bool cut = false;
  for (const Polygon& f : faces) {
    Polygon kept;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec3& p = f[i];
      const Vec3& q = f[(i + 1) % f.size()];
      const double sp = dot(n, p) - d, sq = dot(n, q) - d;
      if (sp <= 0) kept.push_back(p);
      if (sp == 0) on_plane.push_back(p);
      if ((sp <= 0) != (sq <= 0)) {
        cut = true;
        const double t = sp / (sp - sq);
        const Vec3 x = p + t * (q - p);
        kept.push_back(x);
        on_plane.push_back(x);
      }
    }
    if (kept.size() >= 3) out.push_back(std::move(kept));
  }
  // Nothing crossed: the polyhedron is wholly kept (at most touching the
  // plane) or wholly dropped, and needs no cap.
  if (!cut || on_plane.size() < 3) return out;
  Vec3 c{0, 0, 0};
  for (const Vec3& p : on_plane) c = c + p;
  c = (1.0 / static_cast<double>(on_plane.size())) * c;
  // A basis of the plane, from the point farthest from the mean.
  const Vec3* far = &on_plane[0];
  for (const Vec3& p : on_plane)
    if (squared_norm(p - c) > squared_norm(*far - c)) far = &p;
  const Vec3 u = *far - c;
  const Vec3 v = cross(n, u);
  if (!(squared_norm(u) > 0)) return out;
  std::vector<std::pair<double, Vec3>> around;
  around.reserve(on_plane.size());
  for (const Vec3& p : on_plane) around.push_back({std::atan2(dot(p - c, v), dot(p - c, u)), p});
  std::sort(around.begin(), around.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // Counter-clockwise about n: the cap's normal is n, out of the kept side.
  Polygon cap;
  for (const auto& [angle, p] : around) cap.push_back(p);
  out.push_back(std::move(cap));
  return out;
}

double polyhedron_volume(const std::vector<Polygon>& faces) {
  if (faces.empty()) return 0;
  // Fan each face from a point of the polyhedron: signed volumes sum to the volume.
  const Vec3 o = faces[0][0];
  double v = 0;
  for (const Polygon& f : faces)
    for (std::size_t i = 1; i + 1 < f.size(); ++i) v += det3(f[0] - o, f[i] - o, f[i + 1] - o);
  return v / 6;
}

}  // namespace

double tet_volume(const Tet& t) { return std::abs(det3(t[1] - t[0], t[2] - t[0], t[3] - t[0])) / 6; }

double tet_intersection_volume(const Tet& a, const Tet& b) {
  // Bounding boxes first: most pairs a search hands over do not overlap.
  for (int d = 0; d < 3; ++d) {
    double alo = a[0][d], ahi = a[0][d], blo = b[0][d], bhi = b[0][d];
    for (int k = 1; k < 4; ++k) {
      alo = std::min(alo, a[k][d]);
      ahi = std::max(ahi, a[k][d]);
      blo = std::min(blo, b[k][d]);
      bhi = std::max(bhi, b[k][d]);
    }
    if (ahi <= blo || bhi <= alo) return 0;
  }
  std::vector<Polygon> p = tet_faces(a);
  for (const Polygon& f : tet_faces(b)) {
    const Vec3 n = cross(f[1] - f[0], f[2] - f[0]);  // outward
    p = clip(p, n, dot(n, f[0]));
    if (p.empty()) return 0;
  }
  return std::max(0.0, polyhedron_volume(p));
}

}  // namespace pam::transfer
