// The tet engine's options carried over to the other two engines
// (refine_triangles.h, tetgen_engine.h).

#include "refine/refine_triangles.h"
#include "refine/tetgen_engine.h"
#include "size/size_field.h"

namespace pam::refine {

RefineTriangleOptions triangle_refine_options(const RefineOptions& ro) {
  RefineTriangleOptions to;
  to.radius_edge = ro.radius_edge;
  to.size = ro.size;
  to.size_map = ro.size_map;
  to.swap = ro.swap;
  to.insert = ro.insert;
  to.max_insertions = ro.max_insertions;
  to.min_split_fraction = ro.min_split_fraction;
  return to;
}

TetgenOptions tetgen_options(const RefineOptions& ro, const Mesh& mesh) {
  TetgenOptions tg;
  tg.radius_edge = ro.radius_edge;
  tg.min_dihedral = ro.sliver ? ro.min_dihedral : 0;
  // A size goes to TetGen's -m as one metric per point: H everywhere, or the map.
  if (!ro.size_map.empty()) tg.node_size = sizing::sizes_to_meet(mesh, ro.size_map);
  else if (ro.size > 0) tg.node_size.assign(mesh.node_count(), ro.size);
  return tg;
}

}  // namespace pam::refine
