#include "packing/spacing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "mesh/generated_meshes_test_support.h"
#include "mesh/topology.h"
#include "model/design_model.h"

namespace pam::packing {
namespace {

double length(const Mesh& m, Index a, Index b) {
  const double *p = m.point(a), *q = m.point(b);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

TEST(Spacing, IsTheLeastOfFeatureAndNumericalSpacingAndLipschitzAlongEveryEdge) {
  // A 16 x 2 strip of unit squares: lfs 2 across it; a map asking for 0.5 at
  // one end and 6 elsewhere.
  const Mesh mesh = test::triangle_grid(16, 2);
  const DesignModel design = DesignModel::from_mesh(test::triangle_grid(16, 2), "strip");
  const MeshModel model(design);
  SpacingSource source;
  source.size_map.sizes.assign(mesh.node_count(), 6.0);
  for (std::size_t n = 0; n < mesh.node_count(); ++n)
    if (mesh.point(static_cast<Index>(n))[0] == 0) source.size_map.sizes[n] = 0.5;
  const Spacing s = spacing(mesh, &model, source);
  EXPECT_GT(s.feature_samples, 0);
  const Edges edges = unique_edges(top_elements(mesh), static_cast<Index>(mesh.node_count()));
  for (Index k = 0; k < edges.size(); ++k) {
    const Index a = edges.ev2v[2 * k], b = edges.ev2v[2 * k + 1];
    EXPECT_LE(std::abs(s.gns[a] - s.gns[b]), length(mesh, a, b) * (1 + 1e-12));
  }
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    EXPECT_LE(s.gns[n], std::min(s.numerical[n], s.feature[n]));
    const double x = mesh.point(static_cast<Index>(n))[0];
    // From the small end the spacing grows by the distance along the edges,
    // until the feature size (2 on the long sides) caps it.
    EXPECT_LE(s.gns[n], 0.5 + x + 1e-12);
    EXPECT_LE(s.gns[n], 2.0 + 1e-12 + 1.0) << "one edge inside the strip at most from its sides";
  }
  EXPECT_GT(s.feature_bound, 0);
  EXPECT_GT(s.limited, 0);
}

TEST(Spacing, TakesTheOriginalsOwnSpacingByNodeId) {
  const Mesh original = test::triangle_grid(4, 4);
  Mesh copy = original;
  for (std::size_t n = 0; n < copy.node_count(); ++n) copy.coords[3 * n + 1] *= 2;
  SpacingSource source;
  source.size_from = &original;
  const Spacing s = spacing(copy, nullptr, source);
  // The grid's mean edge length: (1 + 1 + sqrt 2) / 3 at an inner node with every kind of edge around it.
  for (double g : s.gns) {
    EXPECT_GT(g, 0.99);
    EXPECT_LT(g, 1.42);
  }
}

TEST(Spacing, RefusesNoSourceTwoSourcesOrAnOriginalOfAnotherSize) {
  const Mesh mesh = test::triangle_grid(2, 2);
  const Mesh other = test::triangle_grid(3, 3);
  SpacingSource none;
  EXPECT_THROW(spacing(mesh, nullptr, none), Error);
  SpacingSource two;
  two.size = 1;
  two.size_from = &mesh;
  EXPECT_THROW(spacing(mesh, nullptr, two), Error);
  SpacingSource wrong;
  wrong.size_from = &other;
  EXPECT_THROW(spacing(mesh, nullptr, wrong), Error);
  SpacingSource short_map;
  short_map.size_map.sizes = {1.0, 1.0};
  EXPECT_THROW(spacing(mesh, nullptr, short_map), Error);
}

}  // namespace
}  // namespace pam::packing
