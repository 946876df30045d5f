// Face nodes at the same normalised (u, v) (§4.1). The two models' geometry
// meshes are both only chordal approximations of their CAD faces, and the
// (u, v) of a node is that of the CAD surface; so a node is not put at the
// new geometry's point of its (u, v) but moved by the difference between the
// new and the old geometry's points of that (u, v). The same parameter,
// interpolated the same way in both models, then cancels the chord error: a
// mesh reassigned onto its own model does not move, and the node keeps its
// old offset from the facets (PlacementContext::on_new_geometry).
#include "reassign/place_face_nodes_uv.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "geom/vec3.h"

namespace pam::reassign_detail {

namespace {

// A point on the edge of a triangle counts as inside it: the weights are
// allowed this much below zero (in normalised (u, v), relative to 1).
constexpr double kInsideTolerance = 1e-10;

double signed_area(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

// The one design face a mesh-model face is made of (composites and splits
// have no single parameterisation).
std::optional<int> single_design_face(const MeshModel& model, EntityKey face) {
  if (face.dim != 2 || !model.has_geometry(face)) return std::nullopt;
  const std::vector<int>& members = model.members(face);
  if (members.size() != 1) return std::nullopt;
  return members.front();
}

}  // namespace

std::optional<FaceParameterisation> FaceParameterisation::of(const DesignModel& model, int face) {
  if (!model.has_face_parameters()) return std::nullopt;

  struct Raw {
    std::array<std::array<double, 2>, 3> uv;
    std::array<Index, 3> nodes;
  };
  std::vector<Raw> raw;
  std::array<double, 2> lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  for (const std::array<Index, 3>& t : model.face_triangles(face)) {
    Raw r{{}, t};
    bool all = true;
    for (std::size_t k = 0; k < 3 && all; ++k) {
      const auto uv = model.face_parameter(t[k], face);
      if (!uv) all = false;
      else r.uv[k] = *uv;
    }
    if (!all) continue;
    for (const auto& uv : r.uv)
      for (std::size_t d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], uv[d]);
        hi[d] = std::max(hi[d], uv[d]);
      }
    raw.push_back(r);
  }
  if (raw.empty()) return std::nullopt;
  FaceParameterisation p;
  p.min_ = lo;
  for (std::size_t d = 0; d < 2; ++d) {
    p.size_[d] = hi[d] - lo[d];
    if (!(p.size_[d] > 0) || !std::isfinite(p.size_[d])) return std::nullopt;
  }

  // Triangles folded against the majority orientation (or flat) would make
  // the location ambiguous: they are left out like the boundary band.
  std::vector<double> areas;
  int positive = 0, negative = 0;
  for (Raw& r : raw) {
    for (auto& uv : r.uv) uv = p.normalised(uv[0], uv[1]);
    const double a = signed_area(r.uv[0], r.uv[1], r.uv[2]);
    areas.push_back(a);
    if (a > 0) ++positive;
    if (a < 0) ++negative;
  }
  const double majority = positive >= negative ? 1.0 : -1.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!(areas[i] * majority > 0)) continue;
    Triangle t;
    t.uv = raw[i].uv;
    for (std::size_t k = 0; k < 3; ++k) t.xyz[k] = model.node_point(raw[i].nodes[k]);
    p.triangles_.push_back(t);
  }
  if (p.triangles_.empty()) return std::nullopt;

  p.cells_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(p.triangles_.size()))));
  p.grid_.assign(static_cast<std::size_t>(p.cells_) * static_cast<std::size_t>(p.cells_), {});
  const auto cell = [&](double s) { return std::clamp(static_cast<int>(std::floor(s * p.cells_)), 0, p.cells_ - 1); };
  for (std::size_t i = 0; i < p.triangles_.size(); ++i) {
    const auto& uv = p.triangles_[i].uv;
    const double u0 = std::min({uv[0][0], uv[1][0], uv[2][0]}), u1 = std::max({uv[0][0], uv[1][0], uv[2][0]});
    const double v0 = std::min({uv[0][1], uv[1][1], uv[2][1]}), v1 = std::max({uv[0][1], uv[1][1], uv[2][1]});
    for (int cu = cell(u0 - kInsideTolerance); cu <= cell(u1 + kInsideTolerance); ++cu)
      for (int cv = cell(v0 - kInsideTolerance); cv <= cell(v1 + kInsideTolerance); ++cv)
        p.grid_[static_cast<std::size_t>(cu * p.cells_ + cv)].push_back(i);
  }
  return p;
}

std::array<double, 2> FaceParameterisation::normalised(double u, double v) const {
  return {(u - min_[0]) / size_[0], (v - min_[1]) / size_[1]};
}

std::optional<Vec3> FaceParameterisation::point_at(const std::array<double, 2>& uv) const {
  if (!std::isfinite(uv[0]) || !std::isfinite(uv[1])) return std::nullopt;
  if (uv[0] < -kInsideTolerance || uv[0] > 1 + kInsideTolerance || uv[1] < -kInsideTolerance ||
      uv[1] > 1 + kInsideTolerance)
    return std::nullopt;
  const auto cell = [&](double s) { return std::clamp(static_cast<int>(std::floor(s * cells_)), 0, cells_ - 1); };
  // Of the triangles containing the point (several when it lies on a shared
  // side), the one it is deepest in; the first of equals, for determinism.
  const Triangle* best = nullptr;
  std::array<double, 3> best_w{};
  double best_depth = -kInsideTolerance;
  for (std::size_t i : grid_[static_cast<std::size_t>(cell(uv[0]) * cells_ + cell(uv[1]))]) {
    const Triangle& t = triangles_[i];
    const double a = signed_area(t.uv[0], t.uv[1], t.uv[2]);
    const std::array<double, 3> w{signed_area(uv, t.uv[1], t.uv[2]) / a, signed_area(t.uv[0], uv, t.uv[2]) / a,
                                  signed_area(t.uv[0], t.uv[1], uv) / a};
    const double depth = std::min({w[0], w[1], w[2]});
    if (depth > best_depth) {
      best_depth = depth;
      best = &t;
      best_w = w;
    }
  }
  if (!best) return std::nullopt;
  Vec3 x{0, 0, 0};
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t d = 0; d < 3; ++d) x[d] += best_w[k] * best->xyz[k][d];
  return x;
}

void place_face_nodes_uv(PlacementContext& c, std::size_t* faces_uv) {
  if (!c.old_mesh.msh || !c.old_mesh.msh->has_parametric) return;
  const MshModel& msh = *c.old_mesh.msh;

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

    bool any = false;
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
      any = true;
    }
    if (any) ++*faces_uv;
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
