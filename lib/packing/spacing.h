#pragma once
// The spacing function of the packing (paper §5.1.2, equations 1 and 2):
// gns(x) = min(lfs(x), nsf(x)), with nsf the numerical spacing made
// Lipschitz, nsf(x) = min(nsf_e(x), min_y nsf_e(y) + |x - y|).
//
// nsf_e comes from the caller: one H, a size map per node, or the original
// mesh's own spacing carried by node id (coarsen --size-from's measure:
// the mean edge length at each node, along the boundary on a volume
// mesh's surface). lfs comes from the design model (local_feature_size.h).
// Both are taken at the mesh's nodes, and the minimum over y is taken along
// the mesh's edges (size/size_gradation.h with G = 2: a size exceeds its
// neighbour's by at most the edge's length), which is at least the
// Euclidean distance, so the limit it gives is equation (1)'s or larger
// where the domain bends around a hole. The minimum of two 1-Lipschitz
// functions is 1-Lipschitz, so one limit over min(lfs, nsf_e) gives gns.

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "size/size_map.h"
#include "vt/mesh_model.h"

namespace pam::packing {

// Where nsf_e comes from: exactly one of the three.
struct SpacingSource {
  double size = 0;             // H
  sizing::SizeMap size_map;    // one size per mesh node
  const Mesh* size_from = nullptr;  // the mesh the input was copied from (same node ids)
};

struct Spacing {
  std::vector<double> numerical;  // nsf_e per node
  // lfs per node where it is under nsf_e (+infinity elsewhere: inside, past
  // nsf_e, or without a model).
  std::vector<double> feature;
  std::vector<double> gns;        // per node
  std::int64_t feature_bound = 0;  // nodes where lfs < nsf_e
  std::int64_t limited = 0;        // nodes the Lipschitz limit lowered
  std::int64_t feature_samples = 0;
};

// Throws BadInput for no source or more than one, a map of the wrong
// length or with a size that is not positive, a --size-from mesh of another
// node count or without elements to measure.
Spacing spacing(const Mesh& mesh, const MeshModel* model, const SpacingSource& source);

// The spacing of `mesh` alone (its mean edge length at each node, along the
// boundary on a volume mesh), as size_from gives it. Throws BadInput when it
// cannot be measured.
std::vector<double> own_spacing(const Mesh& mesh);

}  // namespace pam::packing
