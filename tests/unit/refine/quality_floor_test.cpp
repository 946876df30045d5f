#include "refine/quality_floor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/mesh_io.h"
#include "model/design_model.h"
#include "model/mesh_model.h"
#include "refine/refine_test_support.h"
#include "refine/refine_tets.h"

namespace pam::refine {
namespace {

struct Worst {
  double radius_edge = 0, min_dihedral = 180, max_dihedral = 0, mean_ratio = 1;
};

Worst worst_of(const Mesh& m) {
  Worst w;
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    const TetMetrics q = tet_metrics(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3]));
    w.radius_edge = std::max(w.radius_edge, q.radius_edge);
    w.min_dihedral = std::min(w.min_dihedral, q.min_dihedral);
    w.max_dihedral = std::max(w.max_dihedral, q.max_dihedral);
    w.mean_ratio = std::min(w.mean_ratio, q.mean_ratio);
  }
  return w;
}

// A displaced box stretched 2x: plain circumcentre refinement leaves it with
// slivers far below the input's worst tet.
Mesh stretched_displaced_box() {
  Mesh m = test::displaced_box(6, 0.2, 3);
  test::scale_x(m, 2.0);
  return m;
}

void expect_no_figure_worse(const Mesh& in, const Mesh& out) {
  const Worst a = worst_of(in), b = worst_of(out);
  EXPECT_GE(b.min_dihedral, a.min_dihedral);
  EXPECT_LE(b.max_dihedral, a.max_dihedral);
  EXPECT_GE(b.mean_ratio, a.mean_ratio);
  EXPECT_LE(b.radius_edge, a.radius_edge);
}

TEST(QualityFloor, IsTheInputsWorst) {
  const Mesh m = stretched_displaced_box();
  const TetComplex c = TetComplex::from_mesh(m);
  const QualityFloor f = QualityFloor::of(c, 2.0);
  const Worst w = worst_of(m);
  EXPECT_EQ(f.min_dihedral, w.min_dihedral);
  EXPECT_EQ(f.max_dihedral, w.max_dihedral);
  EXPECT_EQ(f.min_mean_ratio, w.mean_ratio);
  EXPECT_EQ(f.max_radius_edge, std::max(2.0, w.radius_edge));
  // Every input tet is admitted; a flat one is not.
  const ElementBlock& t = m.block(ElementType::Tetrahedron);
  for (std::size_t e = 0; e < t.size(); ++e) {
    const Index* v = t.element(e);
    EXPECT_TRUE(f.admits(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])));
  }
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, d[3] = {0, 1, 0}, s[3] = {1, 1, 0.01};
  EXPECT_FALSE(f.admits(a, b, d, s));
  const QualityFloor r = f.relaxed(5.0);
  EXPECT_EQ(r.min_dihedral, std::min(5.0, f.min_dihedral));
  EXPECT_EQ(r.max_radius_edge, f.max_radius_edge);
}

TEST(QualityFloor, RefineMakesNoSliverPlainCircumcentresWould) {
  const Mesh m = stretched_displaced_box();
  RefineOptions plain;
  plain.sliver = false;
  plain.quality_floor = false;
  const RefineResult p = refine_tets(m, nullptr, plain);
  ASSERT_EQ(p.stats.bad_after, 0);
  // Without the floor the insertions leave tets well below the input's worst.
  ASSERT_LT(worst_of(p.mesh).min_dihedral, worst_of(m).min_dihedral - 5.0);

  RefineOptions floored = plain;
  floored.quality_floor = true;
  const RefineResult r = refine_tets(m, nullptr, floored);
  EXPECT_TRUE(r.stats.target_met);
  EXPECT_EQ(test::count_over(r.mesh, 2.0), 0u);
  EXPECT_EQ(r.stats.unfloored, 0);
  EXPECT_EQ(r.stats.relaxed, 0);
  expect_no_figure_worse(m, r.mesh);
}

TEST(QualityFloor, NoReportedFigureWorseOnTheCylinder) {
  Mesh m = read_mesh(std::string(PAM_TEST_DATA) + "/refine/cylinder-mesh.msh");
  for (std::size_t v = 0; v < m.node_count(); ++v) m.coords[3 * v + 2] *= 2.0;  // the model is 2 high
  const DesignModel design = DesignModel::load(std::string(PAM_TEST_DATA) + "/refine/cylinder-model.msh");
  const MeshModel model(design);
  RefineOptions o;
  o.radius_edge = 1.4;
  o.sliver = false;
  const RefineResult r = refine_tets(m, &model, o);
  ASSERT_GT(r.stats.insertions(), 0);
  EXPECT_EQ(r.stats.bad_after, 0);
  EXPECT_EQ(test::count_not_positive(r.mesh), 0u);
  expect_no_figure_worse(m, r.mesh);
}

}  // namespace
}  // namespace pam::refine
