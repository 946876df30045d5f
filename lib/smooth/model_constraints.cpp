#include "smooth/model_constraints.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/parallel_chunks.h"

namespace pam::smooth {

namespace {
// Below this many nodes per thread, starting one costs more than it saves.
constexpr std::size_t kMinNodesPerThread = 4096;
// A polyline vertex where the direction turns by more than this is a corner
// of the curve itself, not a chord's: the tangent there stays a chord's.
const double kCornerCosine = std::cos(45.0 * M_PI / 180.0);
}  // namespace

ModelConstraints::ModelConstraints(const MeshModel& model, std::vector<EntityKey> node_entities, bool planar,
                                   const Mesh* start)
    : model_(&model), entities_(std::move(node_entities)) {
  motions_.resize(entities_.size(), NodeMotion::Fixed);
  feet_.resize(entities_.size());
  has_foot_.assign(entities_.size(), 0);
  if (start && start->node_count() == entities_.size())
    for (std::size_t n = 0; n < entities_.size(); ++n) {
      const double* x = start->point(static_cast<Index>(n));
      feet_[n].point = {x[0], x[1], x[2]};  // on the entity; its piece is found on first use
      has_foot_[n] = 1;
    }
  for (std::size_t n = 0; n < entities_.size(); ++n) {
    const EntityKey e = entities_[n];
    if (e.dim < 0) continue;
    if (!model.has(e))
      throw_bad_input("cannot smooth on the model", model.design().source(), 0,
                      "node " + std::to_string(n + 1) + " lies on " + entity_name(e) +
                          ", which the model does not have");
    switch (e.dim) {
      case 0: motions_[n] = NodeMotion::Fixed; break;
      case 1: motions_[n] = model.has_geometry(e) ? NodeMotion::Curve : NodeMotion::Free; break;
      case 2: motions_[n] = model.has_geometry(e) && !planar ? NodeMotion::Surface : NodeMotion::Free; break;
      default: motions_[n] = NodeMotion::Free; break;
    }
  }
}

void ModelConstraints::prepare(const std::vector<std::uint8_t>& movable, int threads) const {
  if (movable.size() != entities_.size()) return;
  // Each node's foot is its own (feet_[n] only), so the chunks do not touch.
  parallel_chunks(entities_.size(), threads, kMinNodesPerThread, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t n = begin; n < end; ++n)
      if (movable[n] && has_foot_[n] && feet_[n].piece == kNoIndex &&
          (motions_[n] == NodeMotion::Curve || motions_[n] == NodeMotion::Surface))
        project_node(static_cast<Index>(n), feet_[n].point);
  });
}

Projection ModelConstraints::project_node(Index node, const Vec3& p) const {
  const std::size_t n = static_cast<std::size_t>(node);
  const Projection hit = has_foot_[n] ? model_->project(entities_[n], p, feet_[n]) : model_->project(entities_[n], p);
  feet_[n] = hit;
  has_foot_[n] = 1;
  return hit;
}

Vec3 ModelConstraints::curve_tangent(const Projection& foot) const {
  const DesignModel& design = model_->design();
  const std::vector<Index>& line = design.edge_polyline(foot.on.id);
  const std::size_t count = line.size();
  const std::size_t i = static_cast<std::size_t>(foot.piece);
  const bool closed = count > 2 && line.front() == line.back();
  auto at = [&](std::size_t k) { return design.node_point(line[k]); };
  const Vec3 a = at(i), b = at(i + 1);
  const double length = norm(b - a);
  if (!(length > 0)) return {0, 0, 0};
  const Vec3 d = (1.0 / length) * (b - a);
  // The curve's tangent at polyline vertex k: the mean of its two chords'
  // directions (a circle's own tangent there); none at an end of an open
  // polyline or at a corner.
  auto vertex_tangent = [&](std::size_t k, Vec3* t) {
    const bool first = k == 0, last = k + 1 == count;
    if ((first || last) && !closed) return false;
    const std::size_t prev = first ? count - 2 : k - 1;
    const std::size_t next = last ? 1 : k + 1;
    const Vec3 in = normalized(at(k) - at(prev)), out = normalized(at(next) - at(k));
    if (!(dot(in, out) > kCornerCosine)) return false;
    *t = normalized(in + out);
    return true;
  };
  Vec3 ta = d, tb = d;
  const bool has_a = vertex_tangent(i, &ta), has_b = vertex_tangent(i + 1, &tb);
  // Where one end has no tangent of its own, the parabola's: the other's
  // mirrored about the chord; where neither has, the chord itself.
  if (!has_a && has_b) ta = normalized(2.0 * dot(tb, d) * d - tb);
  if (has_a && !has_b) tb = normalized(2.0 * dot(ta, d) * d - ta);
  // The derivative of the cubic Hermite segment from a to b with those
  // tangents (times the chord's length) at the foot's parameter along the
  // chord: continuous across the vertices, the chord's direction only where
  // the curve's turns are even.
  const double t = std::clamp(dot(foot.point - a, d) / length, 0.0, 1.0);
  const double t2 = t * t;
  const Vec3 slope = (6 * t2 - 6 * t) * a + (3 * t2 - 4 * t + 1) * (length * ta) + (-6 * t2 + 6 * t) * b +
                     (3 * t2 - 2 * t) * (length * tb);
  return normalized(slope);
}

Vec3 ModelConstraints::project(Index node, const Vec3& p) const { return project_node(node, p).point; }

Vec3 ModelConstraints::direction(Index node, const Vec3& p) const {
  // The kernels ask for the direction at a position they got from project():
  // where p is the last foot itself, its piece is the answer, and projecting
  // p again (a large part of a Newton step's cost on a boundary node;
  // docs/smooth.md) would only find it once more.
  const std::size_t n = static_cast<std::size_t>(node);
  const bool at_foot = has_foot_[n] && feet_[n].piece != kNoIndex && feet_[n].point[0] == p[0] &&
                       feet_[n].point[1] == p[1] && feet_[n].point[2] == p[2];
  const Projection hit = at_foot ? feet_[n] : project_node(node, p);
  const DesignModel& design = model_->design();
  if (hit.piece == kNoIndex) return {0, 0, 0};
  auto at = [&](Index i) { return design.node_point(i); };
  if (hit.on.dim == 1) {
    const Vec3 t = curve_tangent(hit);
    if (norm(t) > 0) return t;
    const auto& polyline = design.edge_polyline(hit.on.id);
    return normalized(at(polyline[hit.piece + 1]) - at(polyline[hit.piece]));
  }
  if (hit.on.dim == 2) {
    const auto& t = design.face_triangles(hit.on.id)[hit.piece];
    return normalized(cross(at(t[1]) - at(t[0]), at(t[2]) - at(t[0])));
  }
  return {0, 0, 0};
}

}  // namespace pam::smooth
