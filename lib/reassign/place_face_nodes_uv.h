#pragma once
// Face nodes by their parametric coordinates (§4.1): with MSH 4.1 input
// carrying (u, v) for the old mesh and for both models' geometry meshes, a
// face node goes to the same normalised (u, v) on the new face. A node the
// method cannot place (no (u, v) of its face, outside the triangles of the
// face's interior geometry nodes) is left to the background method
// (place_face_nodes), which then counts the uv-placed nodes as known.

#include <array>
#include <optional>
#include <vector>

#include "model/design_model.h"
#include "reassign/placement_context.h"

namespace pam::reassign_detail {

// The parametric triangulation of one design face: the geometry triangles
// whose three nodes carry (u, v) on that face (gmsh gives the face's
// boundary nodes their curve's parameter instead, so the band of triangles
// touching the boundary is left out), in (u, v) normalised by the bounding
// box of those nodes' (u, v).
class FaceParameterisation {
 public:
  // nullopt when the model's mesh carries no (u, v) for the face, or their
  // range is flat in u or v, or no triangle is left.
  static std::optional<FaceParameterisation> of(const DesignModel& model, int face);

  // (u, v) scaled to the unit square of the face's range.
  std::array<double, 2> normalised(double u, double v) const;
  // The point of the geometry at normalised (u, v): barycentric in the
  // triangle containing it; nullopt outside every triangle.
  std::optional<Vec3> point_at(const std::array<double, 2>& uv) const;
  std::size_t triangle_count() const { return triangles_.size(); }

 private:
  struct Triangle {
    std::array<std::array<double, 2>, 3> uv;
    std::array<Vec3, 3> xyz;
  };
  std::array<double, 2> min_{}, size_{};
  std::vector<Triangle> triangles_;
  int cells_ = 1;                              // per side of the unit square
  std::vector<std::vector<std::size_t>> grid_;  // cells_ * cells_ lists of triangles
};

// Places the not yet placed nodes of every face both of whose models (and
// the old mesh) carry (u, v), by the displacement between the two models'
// geometry at the node's normalised (u, v), then projects them onto the new
// face. Adds the faces where it placed at least one node to *faces_uv.
void place_face_nodes_uv(PlacementContext& c, std::size_t* faces_uv);

}  // namespace pam::reassign_detail
