#include "smooth/cells_matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>

#include "smooth/smoothing_fixtures.h"

namespace pam::smooth {
namespace {

using testing::grid_node;

Requirement metric_requirement(const std::string& expr) {
  const Requirement r = parse_requirement(expr);
  EXPECT_EQ(r.subject, RequirementSubject::Metric);
  return r;
}

TEST(SmoothCellsMatching, FlagsTheElementsTheRequirementHoldsFor) {
  Mesh m = testing::square_grid(3, ElementType::Quadrilateral);
  // Pull one inner node toward a corner: its four quads lose shape, the
  // others stay squares (shape 1).
  double* p = m.point(grid_node(3, 1, 1));
  p[0] -= 0.2;
  p[1] -= 0.2;
  const std::vector<std::uint8_t> cells = cells_matching(m, metric_requirement("shape<0.99"));
  ASSERT_EQ(cells.size(), m.element_count());
  const ElementBlock& quads = m.block(ElementType::Quadrilateral);
  for (std::size_t e = 0; e < quads.size(); ++e) {
    bool around = false;
    for (int k = 0; k < 4; ++k) around = around || quads.element(e)[k] == grid_node(3, 1, 1);
    EXPECT_EQ(cells[e], around ? 1 : 0) << "quad " << e;
  }
}

TEST(SmoothCellsMatching, FlagsAreInCellDataOrderAndZeroWhereTheMetricHasNoValue) {
  // Edges come first in cell-data order and have no shape: 0 there, and the
  // quads' flags start after them.
  Mesh m = testing::square_grid(2, ElementType::Quadrilateral);
  const Index e[2] = {grid_node(2, 0, 0), grid_node(2, 1, 0)};
  m.block(ElementType::Edge).add(e, 1);
  const std::vector<std::uint8_t> cells = cells_matching(m, metric_requirement("shape>0.5"));
  ASSERT_EQ(cells.size(), 5u);
  EXPECT_EQ(cells[0], 0);
  for (std::size_t c = 1; c < cells.size(); ++c) EXPECT_EQ(cells[c], 1) << "cell " << c;
}

TEST(SmoothCellsMatching, MeanRatioOfTets) {
  const Mesh m = testing::cube_grid(2, ElementType::Tetrahedron);
  const std::vector<std::uint8_t> all = cells_matching(m, metric_requirement("mean_ratio<=1"));
  const std::vector<std::uint8_t> none = cells_matching(m, metric_requirement("mean_ratio<0"));
  ASSERT_EQ(all.size(), m.block(ElementType::Tetrahedron).size());
  for (std::size_t c = 0; c < all.size(); ++c) {
    EXPECT_EQ(all[c], 1);
    EXPECT_EQ(none[c], 0);
  }
}

TEST(SmoothCellsMatching, AQualifiedRequirementFlagsOnlyItsType) {
  // Quads with one triangle beside them: "quad:scaled_jacobian>0.5" holds for the
  // quads alone, "tri:scaled_jacobian>0.5" for the triangle alone, and a qualifier
  // naming a type the mesh lacks flags nothing.
  Mesh m = testing::square_grid(2, ElementType::Quadrilateral);
  const Index t[3] = {grid_node(2, 2, 0), grid_node(2, 2, 1), grid_node(2, 1, 0)};
  m.block(ElementType::Triangle).add(t, 1);
  const std::vector<std::uint8_t> quads = cells_matching(m, metric_requirement("quad:scaled_jacobian>0.5"));
  const std::vector<std::uint8_t> tris = cells_matching(m, metric_requirement("tri:scaled_jacobian>0.5"));
  const std::vector<std::uint8_t> hexes = cells_matching(m, metric_requirement("hex:scaled_jacobian>0.5"));
  ASSERT_EQ(quads.size(), 5u);
  EXPECT_EQ(quads[0], 0);  // the triangle: cell-data order puts it first
  EXPECT_EQ(tris[0], 1);
  for (std::size_t c = 1; c < 5; ++c) {
    EXPECT_EQ(quads[c], 1) << "cell " << c;
    EXPECT_EQ(tris[c], 0) << "cell " << c;
  }
  for (std::uint8_t f : hexes) EXPECT_EQ(f, 0);
}

TEST(SmoothCellsMatching, SeveralRequirementsAtOnceAreTheOneByOneFlagsOred) {
  // A bent quad grid with a triangle: qualified and unqualified bounds on
  // different metrics, measured one type at a time, flag what the single
  // requirements flag together, and nothing of a type none applies to.
  Mesh m = testing::square_grid(3, ElementType::Quadrilateral);
  double* p = m.point(grid_node(3, 1, 1));
  p[0] -= 0.25;
  p[1] -= 0.1;
  const Index t[3] = {grid_node(3, 3, 0), grid_node(3, 3, 1), grid_node(3, 2, 0)};
  m.block(ElementType::Triangle).add(t, 1);
  const std::vector<Requirement> gate = {metric_requirement("quad:shape<0.99"), metric_requirement("tri:radius_edge>0.6"),
                                         metric_requirement("edge_ratio>1.2"), metric_requirement("hex:shape<0.5")};
  std::vector<std::uint8_t> expected(m.element_count(), 0);
  std::size_t flagged = 0;
  for (const Requirement& r : gate) {
    const std::vector<std::uint8_t> one = cells_matching(m, r);
    for (std::size_t c = 0; c < one.size(); ++c) expected[c] |= one[c];
  }
  for (std::uint8_t f : expected) flagged += f;
  EXPECT_GT(flagged, 1u);
  EXPECT_LT(flagged, m.element_count());
  EXPECT_EQ(cells_matching_any(m, gate), expected);
  EXPECT_EQ(cells_matching_any(m, gate, 3), expected);
  EXPECT_EQ(cells_matching_any(m, {}), std::vector<std::uint8_t>(m.element_count(), 0));
}


TEST(SmoothCellsMatching, FiguresOfThisVeryMeshFlagWhatTheyWouldThroughMeshQuality) {
  // Figures of the mesh itself are compared where they lie; the same
  // figures given for a copy of it go through mesh_quality's reuse. The
  // figures are altered so that measuring would flag other cells: both
  // ways must flag from the figures, alike, per type and requirement.
  Mesh m = testing::square_grid(3, ElementType::Quadrilateral);
  const Index t[3] = {grid_node(3, 3, 0), grid_node(3, 3, 1), grid_node(3, 2, 0)};
  m.block(ElementType::Triangle).add(t, 1);
  QualityOptions q;
  q.metrics = {Metric::Shape, Metric::RadiusEdge, Metric::EdgeRatio};
  MeshQuality measured = mesh_quality(m, q);
  TypeQuality& quads = measured.types[static_cast<int>(ElementType::Quadrilateral)];
  ASSERT_GE(quads.count, 9u);
  const auto values_of = [&](Metric metric) -> std::vector<double>& {
    const std::size_t k = static_cast<std::size_t>(
        std::find(quads.metrics.begin(), quads.metrics.end(), metric) - quads.metrics.begin());
    EXPECT_LT(k, quads.metrics.size());
    return quads.values[k];
  };
  std::vector<double>& shape = values_of(Metric::Shape);
  std::vector<double>& ratio = values_of(Metric::EdgeRatio);
  shape[1] = 0.5;  // quad 1 only under the shape bound
  ratio[4] = 3.0;  // quad 4 only over the edge-ratio bound
  const EarlierFigures earlier = earlier_figures(m, measured);
  const Mesh copy = m;
  EarlierFigures of_copy = earlier;
  of_copy.mesh = &copy;
  const std::vector<Requirement> gate = {metric_requirement("quad:shape<0.99"), metric_requirement("quad:edge_ratio>1.2"),
                                         metric_requirement("tri:radius_edge>0.9")};
  const std::vector<std::uint8_t> in_place = cells_matching_any(m, gate, 1, &earlier);
  EXPECT_EQ(in_place, cells_matching_any(m, gate, 1, &of_copy));
  std::vector<std::uint8_t> expected(m.element_count(), 0);
  expected[m.cell_offset(ElementType::Quadrilateral) + 1] = 1;
  expected[m.cell_offset(ElementType::Quadrilateral) + 4] = 1;
  EXPECT_EQ(in_place, expected);
  EXPECT_EQ(cells_matching_any(m, gate, 3, &earlier), expected);
}

}  // namespace
}  // namespace pam::smooth
