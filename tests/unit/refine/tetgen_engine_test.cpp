#include "refine/tetgen_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "geom/predicates.h"
#include "mesh/generated_meshes_test_support.h"
#include "mesh/validate.h"
#include "quality/simplex_metrics.h"

namespace pam::refine {
namespace {

// A 3 x 3 x 3 box of Kuhn tets, the upper half region 2, stretched 4x in x.
Mesh two_region_box() {
  Mesh m = test::tet_grid(3, 3, 3);
  ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    double z = 0;
    for (int k = 0; k < 4; ++k) z += m.point(t.element(e)[k])[2];
    if (z / 4 > 1.5) t.refs[e] = 2;
  }
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v] *= 4;
  return m;
}

std::map<Ref, double> volumes(const Mesh& m) {
  std::map<Ref, double> v;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* n = t.element(e);
    v[t.refs[e]] += tet_metrics(m.point(n[0]), m.point(n[1]), m.point(n[2]), m.point(n[3])).volume;
  }
  return v;
}

std::map<Ref, double> face_areas(const Mesh& m) {
  std::map<Ref, double> a;
  const ElementBlock& t = m.block(ElementType::Triangle);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* n = t.element(e);
    a[t.refs[e]] += triangle_metrics(m.point(n[0]), m.point(n[1]), m.point(n[2]), false).area;
  }
  return a;
}

TEST(TetgenEngine, RefinesAndKeepsRegionsBoundaryRefsAndInputNodes) {
  const Mesh in = two_region_box();
  TetgenOptions o;
  const TetgenResult r = refine_with_tetgen(in, o);
  EXPECT_EQ(r.stats.switches, "rq2AQ");
  EXPECT_GT(r.stats.inserted, 0);
  EXPECT_EQ(r.stats.nodes_after, static_cast<std::int64_t>(r.mesh.node_count()));
  EXPECT_EQ(r.stats.inverted_after, 0);
  for (std::size_t i = 0; i < in.coords.size(); ++i) ASSERT_EQ(r.mesh.coords[i], in.coords[i]);
  const Validation v = validate(r.mesh);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.unreferenced_boundary_faces.count, 0u);
  const auto v0 = volumes(in), v1 = volumes(r.mesh);
  ASSERT_EQ(v0.size(), v1.size());
  for (const auto& [ref, vol] : v0) EXPECT_NEAR(v1.at(ref), vol, 1e-12 * vol) << "region " << ref;
  const auto a0 = face_areas(in), a1 = face_areas(r.mesh);
  ASSERT_EQ(a0.size(), a1.size());
  for (const auto& [ref, area] : a0) EXPECT_NEAR(a1.at(ref), area, 1e-12 * area) << "face " << ref;
  // Output edges are pieces of the input edge of the same ref: same total length.
  auto lengths = [](const Mesh& m) {
    std::map<Ref, double> l;
    const ElementBlock& e = m.block(ElementType::Edge);
    for (std::size_t i = 0; i < e.size(); ++i) {
      const double *a = m.point(e.element(i)[0]), *b = m.point(e.element(i)[1]);
      l[e.refs[i]] += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
    return l;
  };
  const auto l0 = lengths(in), l1 = lengths(r.mesh);
  ASSERT_EQ(l0.size(), l1.size());
  for (const auto& [ref, len] : l0) EXPECT_NEAR(l1.at(ref), len, 1e-12 * len) << "edge " << ref;
}

TEST(TetgenEngine, KeepBoundaryAddsNoBoundaryNodesAndAGoodMeshIsKept) {
  const Mesh in = two_region_box();
  TetgenOptions o;
  o.keep_boundary = true;
  const TetgenResult r = refine_with_tetgen(in, o);
  EXPECT_EQ(r.stats.switches, "rq2AQY");
  EXPECT_EQ(r.mesh.block(ElementType::Triangle).size(), in.block(ElementType::Triangle).size());

  // Kuhn tets have radius-edge 2.12: under a bound of 2.5 there is nothing to do.
  const Mesh good = test::tet_grid(2, 2, 2);
  TetgenOptions loose;
  loose.radius_edge = 2.5;
  const TetgenResult g = refine_with_tetgen(good, loose);
  EXPECT_EQ(g.stats.bad_before, 0);
  EXPECT_EQ(g.stats.inserted, 0);
  EXPECT_EQ(g.stats.kept, g.stats.tets_before);
  EXPECT_TRUE(g.stats.target_met);
}

TEST(TetgenEngine, MinDihedralGoesIntoTheQualitySwitch) {
  TetgenOptions o;
  o.radius_edge = 1.5;
  o.min_dihedral = 12;
  const TetgenResult r = refine_with_tetgen(test::tet_grid(2, 2, 2), o);
  EXPECT_EQ(r.stats.switches, "rq1.5/12AQ");
  // In fixed notation: TetGen reads "1e+01" as 1 and then other switches.
  o.radius_edge = 2;
  o.min_dihedral = 10;
  EXPECT_EQ(refine_with_tetgen(test::tet_grid(2, 2, 2), o).stats.switches, "rq2/10AQ");
  o.radius_edge = 1.6;
  o.min_dihedral = 20;
  EXPECT_EQ(refine_with_tetgen(test::tet_grid(2, 2, 2), o).stats.switches, "rq1.6/20AQ");
}

TEST(TetgenEngine, RejectsMeshesWithoutTets) {
  try {
    refine_with_tetgen(test::triangle_grid(2, 2), {});
    ADD_FAILURE() << "a triangle mesh was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(e.why().find("no tetrahedra"), std::string::npos) << e.why();
  }
  EXPECT_THROW(refine_with_tetgen(test::hex_grid(1, 1, 1), {}), Error);
}

}  // namespace
}  // namespace pam::refine
