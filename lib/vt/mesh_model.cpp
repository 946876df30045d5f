#include "vt/mesh_model.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "geom/vec3.h"

namespace pam {

namespace {

void add_unique(std::vector<int>& v, int x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

}  // namespace

MeshModel::MeshModel(const DesignModel& design, VirtualTopology vt, const std::string& vt_path)
    : design_(&design), vt_(std::move(vt)) {
  check_virtual_topology(vt_, design, vt_path);
  build(vt_path);
}

MeshModel::MeshModel(const DesignModel& design) : design_(&design) { build(""); }

void MeshModel::build(const std::string& vt_path) {
  const DesignModel& d = *design_;
  std::map<EntityKey, int> composite_of;
  for (const VirtualEntity& ve : vt_.entities) {
    EntityKey key{ve.dim, ve.id};
    if (ve.split_of) {
      is_split_[key] = true;
      members_[key] = {};
    } else {
      members_[key] = ve.of;
      for (int m : ve.of) composite_of[{ve.dim, m}] = ve.id;
    }
  }

  // Lift every design entity to the mesh-model entity it belongs to, from the
  // top dimension down: an entity whose cobounding entities all lift to one
  // composite (at least two of them, or one already absorbed higher up) is
  // interior to that composite.
  for (int dim = 3; dim >= 0; --dim)
    for (int id : d.ids(dim)) {
      EntityKey key{dim, id};
      if (auto it = composite_of.find(key); it != composite_of.end()) {
        design_to_mesh_[key] = {dim, it->second};
        continue;
      }
      EntityKey lifted = key;
      if (dim < 3) {
        // Lifts of the cobounding entities, split by whether they stayed at
        // dim + 1 or were themselves absorbed higher up.
        std::map<EntityKey, int> next_dim;
        std::set<EntityKey> higher;
        for (int c : d.cobounding(key)) {
          EntityKey t = design_to_mesh_.at({dim + 1, c});
          if (t.dim == dim + 1)
            ++next_dim[t];
          else
            higher.insert(t);
        }
        if (next_dim.empty() && higher.size() == 1) {
          lifted = *higher.begin();
        } else if (next_dim.size() == 1 && next_dim.begin()->second >= 2) {
          EntityKey t = next_dim.begin()->first;
          auto mem = members_.find(t);
          if (mem != members_.end() && mem->second.size() >= 2) lifted = t;
        }
      }
      design_to_mesh_[key] = lifted;
    }

  for (auto& [design_key, mesh_key] : design_to_mesh_)
    if (design_key == mesh_key && !composite_of.count(design_key)) {
      if (members_.count(design_key))
        throw_bad_input("bad virtual topology", vt_path, 0,
                        "virtual " + entity_name(design_key) + " has the id of a design " +
                            entity_dim_name(design_key.dim) + " that no composite names; pick another id");
      ids_[design_key.dim].push_back(design_key.id);
      members_[design_key] = {design_key.id};
    }
  for (const VirtualEntity& ve : vt_.entities) ids_[ve.dim].push_back(ve.id);
  for (auto& v : ids_) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  // Hierarchy: the lifted boundaries of the members.
  for (int dim = 1; dim <= 3; ++dim)
    for (int id : ids_[dim]) {
      EntityKey key{dim, id};
      std::vector<int>& bnd = boundary_[key];
      for (int m : members_.at(key))
        for (int b : d.boundary({dim, m})) {
          EntityKey lifted = design_to_mesh_.at({dim - 1, b});
          if (lifted.dim == dim - 1) add_unique(bnd, lifted.id);
        }
      // A split names the design entity it cuts, so it bounds it.
      if (is_split_.count(key)) continue;
      std::sort(bnd.begin(), bnd.end());
      for (int b : bnd) add_unique(cobounding_[{dim - 1, b}], id);
    }
  for (const VirtualEntity& ve : vt_.entities)
    if (ve.split_of) {
      EntityKey cut = design_to_mesh_.at({ve.dim + 1, *ve.split_of});
      if (cut.dim == ve.dim + 1) add_unique(cobounding_[{ve.dim, ve.id}], cut.id);
    }
  for (auto& [k, v] : cobounding_) std::sort(v.begin(), v.end());

  // Chains of composite edges: each piece runs on from the previous one.
  for (int id : ids_[1]) {
    EntityKey key{1, id};
    if (is_split_.count(key)) continue;
    const auto& pieces = members_.at(key);
    std::vector<EdgeChainPiece> chain;
    double length = 0;
    int at = 0;  // design vertex the chain has reached
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      auto ends = d.edge_vertices(pieces[i]);
      bool reversed = false;
      if (i == 0) {
        if (pieces.size() > 1) {
          auto next = d.edge_vertices(pieces[1]);
          reversed = ends[0] == next[0] || ends[0] == next[1];
          if (ends[1] == next[0] || ends[1] == next[1]) reversed = false;
        }
      } else {
        reversed = ends[0] != at;
      }
      chain.push_back({pieces[i], reversed, length});
      length += d.edge_length(pieces[i]);
      at = reversed ? ends[0] : ends[1];
    }
    auto first = d.edge_vertices(chain.front().design_edge);
    int start = chain.front().reversed ? first[1] : first[0];
    edge_vertices_[id] = {design_to_mesh_.at({0, start}).id, design_to_mesh_.at({0, at}).id};
    chains_[id] = std::move(chain);
  }
}

const std::vector<int>& MeshModel::ids(int dim) const {
  static const std::vector<int> kEmpty;
  return dim >= 0 && dim <= 3 ? ids_[dim] : kEmpty;
}

bool MeshModel::has(EntityKey e) const {
  return e.dim >= 0 && e.dim <= 3 && std::binary_search(ids_[e.dim].begin(), ids_[e.dim].end(), e.id);
}

namespace {
[[noreturn]] void unknown(const DesignModel& d, EntityKey e) {
  throw_bad_input("unknown model entity", d.source(), 0, entity_name(e) + " is not in the mesh model");
}
}  // namespace

const std::vector<int>& MeshModel::members(EntityKey e) const {
  auto it = members_.find(e);
  if (it == members_.end() || !has(e)) unknown(*design_, e);
  return it->second;
}

bool MeshModel::has_geometry(EntityKey e) const {
  if (!has(e)) unknown(*design_, e);
  return !is_split_.count(e);
}

EntityKey MeshModel::absorbed_into(EntityKey design_entity) const {
  auto it = design_to_mesh_.find(design_entity);
  if (it == design_to_mesh_.end())
    throw_bad_input("unknown model entity", design_->source(), 0,
                    entity_name(design_entity) + " is not in the design model");
  return it->second;
}

const std::vector<int>& MeshModel::boundary(EntityKey e) const {
  static const std::vector<int> kEmpty;
  if (!has(e)) unknown(*design_, e);
  auto it = boundary_.find(e);
  return it == boundary_.end() ? kEmpty : it->second;
}

const std::vector<int>& MeshModel::cobounding(EntityKey e) const {
  static const std::vector<int> kEmpty;
  if (!has(e)) unknown(*design_, e);
  auto it = cobounding_.find(e);
  return it == cobounding_.end() ? kEmpty : it->second;
}

Projection MeshModel::project(EntityKey e, const Vec3& p) const {
  if (!has_geometry(e))
    throw_bad_input("cannot project", design_->source(), 0,
                    "split " + entity_name(e) + " has no design geometry to project onto");
  const std::vector<int>& parts = members(e);
  if (parts.size() == 1) return design_->project({e.dim, parts[0]}, p);
  std::vector<EntityKey> keys;
  for (int m : parts) keys.push_back({e.dim, m});
  return design_->project(keys, p);
}

Projection MeshModel::project(EntityKey e, const Vec3& p, const Projection& near) const {
  if (!has_geometry(e))
    throw_bad_input("cannot project", design_->source(), 0,
                    "split " + entity_name(e) + " has no design geometry to project onto");
  // Smoothing projects every trial position of every boundary node: a
  // single-member entity (most of them) must not allocate.
  const std::vector<int>& parts = members(e);
  if (parts.size() == 1) return design_->project({e.dim, parts[0]}, p, near);
  std::vector<EntityKey> keys;
  for (int m : parts) keys.push_back({e.dim, m});
  return design_->project(keys, p, near);
}

const std::vector<MeshModel::EdgeChainPiece>& MeshModel::chain(int edge) const {
  auto it = chains_.find(edge);
  if (it == chains_.end()) {
    if (has({1, edge}))
      throw_bad_input("cannot follow edge", design_->source(), 0,
                      "split edge " + std::to_string(edge) + " has no design geometry");
    unknown(*design_, {1, edge});
  }
  return it->second;
}

std::array<int, 2> MeshModel::edge_vertices(int edge) const {
  chain(edge);
  return edge_vertices_.at(edge);
}

double MeshModel::edge_length(int edge) const {
  double length = 0;
  for (const auto& piece : chain(edge)) length += design_->edge_length(piece.design_edge);
  return length;
}

Vec3 MeshModel::point_at(int edge, double t) const {
  const auto& pieces = chain(edge);
  auto ends = edge_vertices(edge);
  double total = edge_length(edge);
  bool closed = ends[0] == ends[1] && pieces.size() > 1;
  if (pieces.size() == 1) {
    return design_->point_at(pieces[0].design_edge, pieces[0].reversed ? 1 - t : t);
  }
  t = closed ? t - std::floor(t) : std::clamp(t, 0.0, 1.0);
  double s = t * total;
  std::size_t i = 0;
  while (i + 1 < pieces.size() && pieces[i + 1].start_length <= s) ++i;
  double len = design_->edge_length(pieces[i].design_edge);
  double local = len > 0 ? std::clamp((s - pieces[i].start_length) / len, 0.0, 1.0) : 0.0;
  return design_->point_at(pieces[i].design_edge, pieces[i].reversed ? 1 - local : local);
}

double MeshModel::parameter_of(int edge, const Vec3& p) const {
  const auto& pieces = chain(edge);
  double total = edge_length(edge);
  if (total <= 0) return 0.0;
  double best = INFINITY, s = 0;
  for (const auto& piece : pieces) {
    Projection q = design_->project({1, piece.design_edge}, p);
    if (q.distance < best) {
      best = q.distance;
      double local = design_->parameter_of(piece.design_edge, q.point);
      if (piece.reversed) local = 1 - local;
      s = piece.start_length + local * design_->edge_length(piece.design_edge);
    }
  }
  return std::clamp(s / total, 0.0, 1.0);
}

double MeshModel::face_area(int face) const {
  double area = 0;
  for (int m : members({2, face})) area += design_->face_area(m);
  return area;
}

double MeshModel::measure(EntityKey e) const {
  double sum = 0;
  for (int m : members(e)) sum += design_->measure({e.dim, m});
  return sum;
}

}  // namespace pam
