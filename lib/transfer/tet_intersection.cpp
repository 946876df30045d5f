#include "transfer/tet_intersection.h"

#include <cmath>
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

// Keeps the part of the closed polyhedron `faces` where dot(n, x) <= d, and
// closes the cut with the polygon of the new edges.
std::vector<Polygon> clip(const std::vector<Polygon>& faces, const Vec3& n, double d) {
  std::vector<Polygon> out;
  std::vector<std::array<Vec3, 2>> cut_edges;
  for (const Polygon& f : faces) {
    Polygon kept;
    Vec3 enter{}, leave{};
    bool have_enter = false, have_leave = false;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec3& p = f[i];
      const Vec3& q = f[(i + 1) % f.size()];
      const double sp = dot(n, p) - d, sq = dot(n, q) - d;
      if (sp <= 0) kept.push_back(p);
      if ((sp <= 0) != (sq <= 0)) {
        const double t = sp / (sp - sq);
        const Vec3 x = p + t * (q - p);
        kept.push_back(x);
        if (sp <= 0) {
          leave = x;
          have_leave = true;
        } else {
          enter = x;
          have_enter = true;
        }
      }
    }
    if (kept.size() >= 3) out.push_back(std::move(kept));
    // The face's new edge runs from where it leaves the kept side to where
    // it enters again; the cap polygon runs those edges the other way.
    if (have_enter && have_leave) cut_edges.push_back({enter, leave});
  }
  if (cut_edges.size() >= 3) {
    // Chain the cap's edges (each starts where another ends).
    Polygon cap;
    std::vector<bool> used(cut_edges.size(), false);
    cap.push_back(cut_edges[0][0]);
    Vec3 at = cut_edges[0][1];
    used[0] = true;
    for (std::size_t step = 1; step < cut_edges.size(); ++step) {
      std::size_t best = cut_edges.size();
      double best_d = INFINITY;
      for (std::size_t k = 0; k < cut_edges.size(); ++k) {
        if (used[k]) continue;
        const double dd = squared_norm(cut_edges[k][0] - at);
        if (dd < best_d) {
          best_d = dd;
          best = k;
        }
      }
      if (best == cut_edges.size()) break;
      used[best] = true;
      cap.push_back(cut_edges[best][0]);
      at = cut_edges[best][1];
    }
    out.push_back(std::move(cap));
  }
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
