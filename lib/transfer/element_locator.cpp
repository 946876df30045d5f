#include "transfer/element_locator.h"

#include <limits>

#include "core/error.h"
#include "geom/predicates.h"
#include "geom/vec3.h"

namespace pam::transfer {

namespace {

bool is_planar(const Mesh& m) {
  for (std::size_t n = 0; n < m.node_count(); ++n)
    if (m.point(static_cast<Index>(n))[2] != 0) return false;
  return true;
}

// Whether p lies in or on the simplex, by exact orientation tests against
// the simplex's own orientation.
bool tet_holds(const double* a, const double* b, const double* c, const double* d, const double* p) {
  const Sign s = orient3d(a, b, c, d);
  if (s == Sign::Zero) return false;
  auto ok = [s](Sign t) { return t == s || t == Sign::Zero; };
  return ok(orient3d(p, b, c, d)) && ok(orient3d(a, p, c, d)) && ok(orient3d(a, b, p, d)) && ok(orient3d(a, b, c, p));
}

bool triangle_holds(const double* a, const double* b, const double* c, const double* p) {
  const Sign s = orient2d(a, b, c);
  if (s == Sign::Zero) return false;
  auto ok = [s](Sign t) { return t == s || t == Sign::Zero; };
  return ok(orient2d(p, b, c)) && ok(orient2d(a, p, c)) && ok(orient2d(a, b, p));
}

std::array<double, 4> tet_barycentric(const double* a, const double* b, const double* c, const double* d,
                                      const double* p) {
  const Vec3 A = to_vec3(a), B = to_vec3(b), C = to_vec3(c), D = to_vec3(d), P = to_vec3(p);
  const double whole = det3(B - A, C - A, D - A);
  std::array<double, 4> w{det3(B - P, C - P, D - P), det3(P - A, C - A, D - A), det3(B - A, P - A, D - A),
                          det3(B - A, C - A, P - A)};
  for (double& x : w) x /= whole;
  return w;
}

std::array<double, 4> triangle_barycentric(const double* a, const double* b, const double* c, const double* p) {
  auto cross2 = [](const double* o, const double* u, const double* v) {
    return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0]);
  };
  const double whole = cross2(a, b, c);
  return {cross2(p, b, c) / whole, cross2(a, p, c) / whole, cross2(a, b, p) / whole, 0};
}

}  // namespace

ElementLocator::ElementLocator(const Mesh& mesh, ElementType type) : mesh_(mesh), block_(mesh.block(type)) {
  if (block_.empty())
    throw_bad_input("cannot locate points", "", 0, std::string("the mesh has no ") + element_type_plural(type));
  flat_ = mesh.top_dimension() == 2 && is_planar(mesh);
  containment_ = type == ElementType::Tetrahedron || (type == ElementType::Triangle && flat_);
  const int k = block_.stride();
  std::vector<std::array<double, 6>>& boxes = boxes_;
  boxes.resize(block_.size());
  centroids_.assign(3 * block_.size(), 0.0);
  for (std::size_t e = 0; e < block_.size(); ++e) {
    const Index* en = block_.element(e);
    std::array<double, 6>& b = boxes[e];
    for (int d = 0; d < 3; ++d) {
      b[d] = std::numeric_limits<double>::infinity();
      b[3 + d] = -std::numeric_limits<double>::infinity();
    }
    for (int i = 0; i < k; ++i) {
      const double* p = mesh.point(en[i]);
      for (int d = 0; d < 3; ++d) {
        b[d] = std::min(b[d], p[d]);
        b[3 + d] = std::max(b[3 + d], p[d]);
        centroids_[3 * e + static_cast<std::size_t>(d)] += p[d] / k;
      }
    }
    if (!containment_)
      for (int d = 0; d < 3; ++d) b[d] = b[3 + d] = centroids_[3 * e + static_cast<std::size_t>(d)];
  }
}

const BucketGrid& ElementLocator::grid() const {
  std::call_once(built_, [this] {
    grid_.emplace(boxes_, flat_);
    boxes_.clear();
    boxes_.shrink_to_fit();
  });
  return *grid_;
}

bool ElementLocator::holds(Index e, const double* p) const {
  const Index* n = block_.element(static_cast<std::size_t>(e));
  return block_.type == ElementType::Tetrahedron
             ? tet_holds(mesh_.point(n[0]), mesh_.point(n[1]), mesh_.point(n[2]), mesh_.point(n[3]), p)
             : triangle_holds(mesh_.point(n[0]), mesh_.point(n[1]), mesh_.point(n[2]), p);
}

double ElementLocator::centroid_distance2(Index e, const double* p) const {
  const double* c = centroids_.data() + 3 * static_cast<std::size_t>(e);
  double d2 = 0;
  for (int d = 0; d < (flat_ ? 2 : 3); ++d) d2 += (c[d] - p[d]) * (c[d] - p[d]);
  return d2;
}

Located ElementLocator::locate(const double* p) const { return containment_ ? contain(p) : nearest_centroid(p); }

Located ElementLocator::contain(const double* p) const {
  const std::array<int, 3> cell = grid().cell_of(p);
  const bool tets = block_.type == ElementType::Tetrahedron;
  auto weights = [&](Index e) {
    const Index* n = block_.element(static_cast<std::size_t>(e));
    return tets ? tet_barycentric(mesh_.point(n[0]), mesh_.point(n[1]), mesh_.point(n[2]), mesh_.point(n[3]), p)
                : triangle_barycentric(mesh_.point(n[0]), mesh_.point(n[1]), mesh_.point(n[2]), p);
  };
  Located out;
  out.count = tets ? 4 : 3;
  // An element holding p overlaps p's bucket when p is inside the grid.
  Index holder = kNoIndex;
  grid().for_ring(cell, 0, [&](Index e) {
    if ((holder == kNoIndex || e < holder) && holds(e, p)) holder = e;
  });
  if (holder != kNoIndex) {
    out.element = holder;
    out.inside = true;
    out.barycentric = weights(holder);
    return out;
  }
  // Outside the mesh: the best element of the first ring that has any, and
  // of the ring after it.
  double best = -std::numeric_limits<double>::infinity();
  int first_ring = -1;
  for (int r = 0; r <= grid().max_ring(); ++r) {
    if (first_ring >= 0 && r > first_ring + 1) break;
    grid().for_ring(cell, r, [&](Index e) {
      const std::array<double, 4> w = weights(e);
      double lowest = w[0];
      for (int i = 1; i < out.count; ++i) lowest = std::min(lowest, w[static_cast<std::size_t>(i)]);
      if (!std::isfinite(lowest)) return;
      if (lowest > best || (lowest == best && e < out.element)) {
        best = lowest;
        out.element = e;
        out.barycentric = w;
      }
    });
    if (first_ring < 0 && out.element != kNoIndex) first_ring = r;
  }
  if (out.element == kNoIndex) throw_internal("point location found no element near a point");
  return out;
}

Located ElementLocator::nearest_centroid(const double* p) const {
  const std::array<int, 3> cell = grid().cell_of(p);
  Located out;
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r <= grid().max_ring(); ++r) {
    grid().for_ring(cell, r, [&](Index e) {
      const double d2 = centroid_distance2(e, p);
      if (d2 < best || (d2 == best && e < out.element)) {
        best = d2;
        out.element = e;
      }
    });
    if (out.element != kNoIndex) {
      const double clear = grid().ring_clearance(p, cell, r);
      if (best <= clear * clear) break;
    }
  }
  if (out.element == kNoIndex) throw_internal("point location found no element near a point");
  return out;
}

}  // namespace pam::transfer
