#pragma once
// The mesh model (ARCHITECTURE §2.4, paper §3): a view over a design model
// in which each virtual entity of a .vt.json behaves like one entity. The
// refs of an analysis mesh are mesh-model ids; tools classify and project
// through this class and never see the design entities underneath.
//
// A design entity named in no `of` is the mesh-model entity of the same id.
// Design entities interior to a composite (an edge between two faces of one
// composite face, a vertex between two pieces of a composite edge) are
// absorbed: they are not mesh-model entities, and absorbed_into() says where
// their nodes belong.

#include <map>
#include <string>
#include <vector>

#include "model/design_model.h"
#include "vt/virtual_topology.h"

namespace pam {

class MeshModel {
 public:
  // `design` must outlive the mesh model. Checks vt (check_virtual_topology)
  // and throws BadInput naming `vt_path` when it does not fit the design.
  MeshModel(const DesignModel& design, VirtualTopology vt, const std::string& vt_path = "");
  // The mesh model equal to the design model (no .vt.json).
  explicit MeshModel(const DesignModel& design);

  const DesignModel& design() const { return *design_; }
  const VirtualTopology& virtual_topology() const { return vt_; }

  // Sorted mesh-model ids of dimension dim.
  const std::vector<int>& ids(int dim) const;
  bool has(EntityKey e) const;
  // Design entities (same dim) the mesh-model entity is made of, in `of`
  // order; for a composite edge this is the chain order. Empty for a split.
  const std::vector<int>& members(EntityKey e) const;
  // False for a split entity (it has no design geometry; its nodes lie inside
  // the volume it cuts and are placed, not projected).
  bool has_geometry(EntityKey e) const;
  // The mesh-model entity a design entity belongs to: itself, the composite
  // it is a member of, or the higher-dimensional entity it is absorbed into.
  EntityKey absorbed_into(EntityKey design_entity) const;

  // Sorted mesh-model ids of dim-1 entities bounding e / dim+1 entities e bounds.
  const std::vector<int>& boundary(EntityKey e) const;
  const std::vector<int>& cobounding(EntityKey e) const;

  // Closest point on the union of the members. Throws BadInput for an
  // unknown entity and for a split (no geometry).
  Projection project(EntityKey e, const Vec3& p) const;
  // The same, from an earlier projection `near` close to p (DesignModel::project).
  Projection project(EntityKey e, const Vec3& p, const Projection& near) const;

  // {start, end} mesh-model vertices of a mesh-model edge (equal when closed).
  std::array<int, 2> edge_vertices(int edge) const;
  // Arc length over a composite edge's pieces in chain order, normalised to [0,1].
  Vec3 point_at(int edge, double t) const;
  double parameter_of(int edge, const Vec3& p) const;

  double edge_length(int edge) const;
  double face_area(int face) const;
  double measure(EntityKey e) const;

 private:
  struct EdgeChainPiece {
    int design_edge = 0;
    bool reversed = false;
    double start_length = 0;  // arc length before this piece
  };
  void build(const std::string& vt_path);
  const std::vector<EdgeChainPiece>& chain(int edge) const;

  const DesignModel* design_;
  VirtualTopology vt_;
  std::array<std::vector<int>, 4> ids_;
  std::map<EntityKey, std::vector<int>> members_;
  std::map<EntityKey, bool> is_split_;
  std::map<EntityKey, EntityKey> design_to_mesh_;
  std::map<EntityKey, std::vector<int>> boundary_;
  std::map<EntityKey, std::vector<int>> cobounding_;
  std::map<int, std::vector<EdgeChainPiece>> chains_;
  std::map<int, std::array<int, 2>> edge_vertices_;
};

}  // namespace pam
