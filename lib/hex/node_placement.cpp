#include "hex/node_placement.h"

#include <cmath>

namespace pam::hex {

bool placed_on_geometry(const MeshModel* model, NodeEntity e) {
  if (!model || (e.dim != 1 && e.dim != 2)) return false;
  const EntityKey k{e.dim, e.id};
  return model->has(k) && model->has_geometry(k);
}

Vec3 on_entity(const MeshModel* model, NodeEntity e, const Vec3& p) {
  if (!placed_on_geometry(model, e)) return p;
  return model->project(EntityKey{e.dim, e.id}, p).point;
}

Vec3 along_model_edge(const MeshModel* model, Ref edge, const Vec3& a, const Vec3& b, double t) {
  const Vec3 straight = a + t * (b - a);
  if (!placed_on_geometry(model, {1, edge})) return straight;
  double ta = model->parameter_of(edge, a), tb = model->parameter_of(edge, b);
  const std::array<int, 2> ends = model->edge_vertices(edge);
  if (ends[0] == ends[1]) {  // closed: take the shorter way round
    if (tb - ta > 0.5) tb -= 1;
    if (ta - tb > 0.5) tb += 1;
  }
  double s = ta + t * (tb - ta);
  if (ends[0] == ends[1]) s -= std::floor(s);
  const Vec3 p = model->point_at(edge, s);
  // An arc far from the chord means the parameters did not order a and b
  // (a node off the edge's discretisation): project the chord's point.
  if (distance(p, straight) > distance(a, b)) return on_entity(model, {1, edge}, straight);
  return p;
}

}  // namespace pam::hex
