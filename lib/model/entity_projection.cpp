// Closest points on design edges and faces through CGAL AABB trees, one per
// entity, built on first use. CGAL is included here only: it compiles slowly.

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <map>
#include <memory>

#include "model/design_model_impl.h"
#include "model/vec3.h"

namespace pam {

namespace {

// Closest-point queries construct points, so an inexact kernel is right here;
// no orientation decision is taken from them.
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Segment = Kernel::Segment_3;
using Triangle = Kernel::Triangle_3;
using Segments = std::vector<Segment>;
using Triangles = std::vector<Triangle>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, Segments::const_iterator>>>;
using TriangleTree =
    CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>>>;

struct EdgeTree {
  Segments segments;
  SegmentTree tree;
};
struct FaceTree {
  Triangles triangles;
  TriangleTree tree;
};

Point to_point(const Vec3& p) { return {p[0], p[1], p[2]}; }
Vec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct ProjectionCache {
  std::map<int, std::unique_ptr<EdgeTree>> edges;
  std::map<int, std::unique_ptr<FaceTree>> faces;
};

void ProjectionCacheDeleter::operator()(ProjectionCache* cache) const { delete cache; }
ProjectionCache* make_projection_cache() { return new ProjectionCache; }

Projection project_on_edge(const DesignModel::Impl& impl, int edge, const Vec3& p) {
  auto& slot = impl.cache->edges[edge];
  if (!slot) {
    slot = std::make_unique<EdgeTree>();
    const auto& poly = impl.edge_polyline.at(edge);
    for (std::size_t i = 0; i + 1 < poly.size(); ++i)
      slot->segments.emplace_back(to_point(impl.point(poly[i])), to_point(impl.point(poly[i + 1])));
    slot->tree.insert(slot->segments.begin(), slot->segments.end());
    slot->tree.accelerate_distance_queries();
  }
  Projection r;
  r.on = {1, edge};
  if (slot->segments.empty()) {
    r.point = impl.point(impl.edge_polyline.at(edge).front());
    r.piece = kNoIndex;
  } else {
    auto [q, it] = slot->tree.closest_point_and_primitive(to_point(p));
    r.point = to_vec(q);
    r.piece = static_cast<Index>(it - slot->segments.cbegin());
  }
  r.distance = distance(r.point, p);
  return r;
}

Projection project_on_face(const DesignModel::Impl& impl, int face, const Vec3& p) {
  auto& slot = impl.cache->faces[face];
  if (!slot) {
    slot = std::make_unique<FaceTree>();
    for (const auto& t : impl.face_triangles.at(face))
      slot->triangles.emplace_back(to_point(impl.point(t[0])), to_point(impl.point(t[1])), to_point(impl.point(t[2])));
    slot->tree.insert(slot->triangles.begin(), slot->triangles.end());
    slot->tree.accelerate_distance_queries();
  }
  auto [q, it] = slot->tree.closest_point_and_primitive(to_point(p));
  Projection r;
  r.on = {2, face};
  r.point = to_vec(q);
  r.piece = static_cast<Index>(it - slot->triangles.cbegin());
  r.distance = distance(r.point, p);
  return r;
}

}  // namespace pam
