#include "quality/quality_plot.h"

#include <gtest/gtest.h>

#include <string>

#include "quality/histogram_svg.h"
#include "quality/metric_selection.h"

namespace pam {
namespace {

Mesh corner_tet(double z) {
  Mesh m;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(0, 1, 0);
  m.add_node(0, 0, z);
  const Index t[4] = {0, 1, 2, 3};
  m.block(ElementType::Tetrahedron).add(t, 1);
  return m;
}

TEST(QualityPlot, IsTheHistogramsOfTheMeasuredMeshesLabelledWithTheirPaths) {
  const Mesh before = corner_tet(1), after = corner_tet(0.5);
  const MeshQuality qb = mesh_quality(before, {}), qa = mesh_quality(after, {});
  const std::vector<MeasuredMesh> measured{{"before.mesh", &before, &qb, {}}, {"after.mesh", &after, &qa, {}}};
  const std::vector<Metric> chosen{Metric::RadiusEdge, Metric::MinDihedral};
  const std::string svg = quality_plot_svg(measured, chosen);
  EXPECT_EQ(svg, histogram_svg({{"before.mesh", &qb}, {"after.mesh", &qa}}, chosen));
  EXPECT_NE(svg.find("before.mesh"), std::string::npos);
  EXPECT_NE(svg.find("after.mesh"), std::string::npos);
  EXPECT_NE(svg.find("tetrahedra: radius_edge"), std::string::npos);
  EXPECT_EQ(svg.find("mean_ratio"), std::string::npos);
}

TEST(QualityPlot, NoChoiceDrawsTheMainMetrics) {
  const Mesh mesh = corner_tet(1);
  const MeshQuality q = mesh_quality(mesh, {});
  const std::vector<MeasuredMesh> measured{{"m.mesh", &mesh, &q, {}}};
  EXPECT_EQ(quality_plot_svg(measured, {}), histogram_svg({{"m.mesh", &q}}, plotted_metrics({})));
}

}  // namespace
}  // namespace pam
