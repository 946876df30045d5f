// Face nodes at the same normalised (u, v) (§4.1). The two models' geometry
// meshes are both only chordal approximations of their CAD faces, and the
// (u, v) of a node is that of the CAD surface; so a node is not put at the
// new geometry's point of its (u, v) but moved by the difference between the
// new and the old geometry's points of that (u, v). The same parameter,
// interpolated the same way in both models, then cancels the chord error: a
// mesh reassigned onto its own model does not move, and the node keeps its
// old offset from the facets (PlacementContext::on_new_geometry).
#include "reassign/place_face_nodes_uv.h"

#include <array>
#include <map>
#include <vector>

#include "geom/vec3.h"

namespace pam::reassign_detail {

namespace {

// The corners of one triangle of a face element (a quad gives two).
using Corners = std::array<Index, 3>;

// The unit normal of the design triangle the projection of p onto `face`
// lands on (zero where it lands on none).
Vec3 model_normal(const MeshModel& model, EntityKey face, const Vec3& p) {
  const Projection q = model.project(face, p);
  if (q.piece == kNoIndex || q.on.dim != 2) return Vec3{0, 0, 0};
  const DesignModel& design = model.design();
  const std::array<Index, 3>& t = design.face_triangles(q.on.id)[static_cast<std::size_t>(q.piece)];
  const auto at = [&](Index n) {
    const double* x = design.mesh().point(n);
    return Vec3{x[0], x[1], x[2]};
  };
  return cross(at(t[1]) - at(t[0]), at(t[2]) - at(t[0]));
}

// Whether every triangle of the face faces its model face now as it did
// before (the sign of its normal against the model's there): the same
// normalised (u, v) keeps a face's shape only where the change maps its
// (u, v) affinely (face_parameterisation.h); where it does not (a revolve's
// sector swept from 90 to 300 degrees: a plane's (u, v) is x and y), the
// nodes inside land elsewhere than the edges' arc length puts the nodes
// around them, and the face folds at its edges.
bool keeps_facing(const PlacementContext& c, EntityKey old_face, EntityKey new_face,
                  const std::vector<Corners>& triangles) {
  const auto old_at = [&](Index n) { return c.old_point(n); };
  const auto new_at = [&](Index n) {
    const std::size_t i = 3 * static_cast<std::size_t>(n);
    return Vec3{c.coords[i], c.coords[i + 1], c.coords[i + 2]};
  };
  for (const Corners& t : triangles) {
    const Vec3 a0 = old_at(t[0]), b0 = old_at(t[1]), d0 = old_at(t[2]);
    const Vec3 a1 = new_at(t[0]), b1 = new_at(t[1]), d1 = new_at(t[2]);
    const Vec3 n0 = cross(b0 - a0, d0 - a0), n1 = cross(b1 - a1, d1 - a1);
    const double before = dot(n0, model_normal(c.old_model, old_face, (1.0 / 3.0) * (a0 + b0 + d0)));
    const double after = dot(n1, model_normal(c.new_model, new_face, (1.0 / 3.0) * (a1 + b1 + d1)));
    if (before == 0) continue;  // no orientation to keep
    if (after == 0 || (after > 0) != (before > 0)) return false;
  }
  return true;
}

}  // namespace

void place_face_nodes_uv(PlacementContext& c, std::size_t* faces_uv) {
  if (!c.old_mesh.msh || !c.old_mesh.msh->has_parametric) return;
  const MshModel& msh = *c.old_mesh.msh;

  // Each face's triangles (quads split in two), by its ref: the elements
  // the placement must not fold.
  std::map<int, std::vector<Corners>> face_triangles;
  for (ElementType t : {ElementType::Triangle, ElementType::Quadrilateral}) {
    const ElementBlock& block = c.old_mesh.block(t);
    for (std::size_t e = 0; e < block.size(); ++e) {
      const Index* v = block.element(e);
      std::vector<Corners>& list = face_triangles[block.refs[e]];
      list.push_back({v[0], v[1], v[2]});
      if (t == ElementType::Quadrilateral) list.push_back({v[0], v[2], v[3]});
    }
  }

  std::map<EntityKey, std::vector<Index>> by_face;  // old mesh-model face -> its nodes to place
  for (std::size_t i = 0; i < c.old_mesh.node_count(); ++i)
    if (!c.placed[i] && c.old_entities[i].dim == 2 && c.new_model.has_geometry(c.new_entities[i]))
      by_face[c.old_entities[i]].push_back(static_cast<Index>(i));

  for (const auto& [old_face, nodes] : by_face) {
    const EntityKey new_face = c.new_entities[static_cast<std::size_t>(nodes.front())];
    const auto old_design = single_design_face(c.old_model, old_face);
    const auto new_design = single_design_face(c.new_model, new_face);
    if (!old_design || !new_design) continue;
    const auto old_param = FaceParameterisation::of(c.old_model.design(), *old_design);
    if (!old_param) continue;
    const auto new_param = FaceParameterisation::of(c.new_model.design(), *new_design);
    if (!new_param) continue;

    std::vector<Index> set;
    for (Index n : nodes) {
      const auto uv = msh_face_parameter(msh.node_entity_dim, msh.node_entity_tag, msh.node_param, n, *old_design);
      if (!uv) continue;
      const std::array<double, 2> s = old_param->normalised((*uv)[0], (*uv)[1]);
      const auto before = old_param->point_at(s);
      if (!before) continue;
      const auto after = new_param->point_at(s);
      if (!after) continue;
      const Vec3 x = c.old_point(n) + (*after - *before);
      c.set(n, c.on_new_geometry(n, c.new_model.project(new_face, x).point), PlacementMethod::FaceUV);
      set.push_back(n);
    }
    if (set.empty()) continue;
    // A face the same (u, v) folds is left whole to place_face_nodes, as
    // if it had no (u, v): its nodes go back to unplaced.
    const auto tris = face_triangles.find(old_face.id);
    if (tris != face_triangles.end() && !keeps_facing(c, old_face, new_face, tris->second)) {
      for (Index n : set) {
        const std::size_t i = static_cast<std::size_t>(n);
        const Vec3 p = c.old_point(n);
        for (std::size_t k = 0; k < 3; ++k) c.coords[3 * i + k] = p[k];
        c.placed[i] = 0;
        c.methods[i] = PlacementMethod::Kept;
      }
      continue;
    }
    ++*faces_uv;
  }
}

}  // namespace pam::reassign_detail

namespace pam {

const char* face_method_name(FaceMethod m) {
  switch (m) {
    case FaceMethod::Uv: return "uv";
    case FaceMethod::Background: return "background";
  }
  return "?";
}

std::optional<FaceMethod> face_method_from_name(const std::string& name) {
  for (FaceMethod m : {FaceMethod::Uv, FaceMethod::Background})
    if (name == face_method_name(m)) return m;
  return std::nullopt;
}

}  // namespace pam
