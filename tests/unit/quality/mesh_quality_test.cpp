#include "quality/mesh_quality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "quality/quality_report.h"

namespace pam {
namespace {

// Two tets sharing a face, one of them inverted, plus a boundary triangle.
Mesh two_tets(bool invert_second) {
  Mesh m;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(0, 1, 0);
  m.add_node(0, 0, 1);
  m.add_node(0.4, 0.4, -1);
  const Index t1[4] = {0, 1, 2, 3};
  const Index t2a[4] = {0, 2, 1, 4};
  const Index t2b[4] = {0, 1, 2, 4};
  m.block(ElementType::Tetrahedron).add(t1, 1);
  m.block(ElementType::Tetrahedron).add(invert_second ? t2b : t2a, 2);
  const Index tri[3] = {0, 1, 3};
  m.block(ElementType::Triangle).add(tri, 7);
  return m;
}

TEST(QualityMeshQuality, CountsInvertedElementsPerType) {
  const MeshQuality ok = mesh_quality(two_tets(false), {});
  EXPECT_EQ(ok.inverted, 0u);
  const MeshQuality bad = mesh_quality(two_tets(true), {});
  EXPECT_EQ(bad.inverted, 1u);
  EXPECT_EQ(bad.of(ElementType::Tetrahedron).inverted, 1u);
  EXPECT_EQ(bad.of(ElementType::Tetrahedron).validity[1], Validity::Inverted);
  EXPECT_LT((*bad.of(ElementType::Tetrahedron).find(Metric::ScaledJacobian))[1], 0);
  EXPECT_FALSE(bad.planar);
}

TEST(QualityMeshQuality, ClockwiseTriangleIsInvertedOnlyInA2DMesh) {
  Mesh m;
  m.add_node(0, 0, 0);
  m.add_node(0, 1, 0);
  m.add_node(1, 0, 0);
  const Index tri[3] = {0, 1, 2};
  m.block(ElementType::Triangle).add(tri, 1);
  const MeshQuality surface = mesh_quality(m, {});
  EXPECT_FALSE(surface.planar);
  EXPECT_EQ(surface.inverted, 0u);
  m.dimension = 2;
  const MeshQuality planar = mesh_quality(m, {});
  EXPECT_TRUE(planar.planar);
  EXPECT_EQ(planar.inverted, 1u);
  EXPECT_LT((*planar.of(ElementType::Triangle).find(Metric::Area))[0], 0);
}

TEST(QualityMeshQuality, SelectsMetricsAndSizing) {
  QualityOptions opt;
  opt.metrics = {Metric::RadiusEdge, Metric::SizeMax};
  opt.size = 0.5;
  const MeshQuality q = mesh_quality(two_tets(false), opt);
  const TypeQuality& tets = q.of(ElementType::Tetrahedron);
  ASSERT_EQ(tets.metrics.size(), 2u);
  EXPECT_EQ(tets.find(Metric::MinDihedral), nullptr);
  // Longest edge of the first tet is sqrt(2); / 0.5.
  EXPECT_NEAR((*tets.find(Metric::SizeMax))[0], 2 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(q.size_source, "--size");

  QualityOptions no_size;
  no_size.metrics = {Metric::SizeMin};
  EXPECT_THROW(mesh_quality(two_tets(false), no_size), Error);
  QualityOptions gated;
  gated.required = {Metric::SizeMax};
  EXPECT_THROW(mesh_quality(two_tets(false), gated), Error);
  gated.size = 1;
  const MeshQuality all = mesh_quality(two_tets(false), gated);
  EXPECT_NE(all.of(ElementType::Tetrahedron).find(Metric::SizeMax), nullptr);
  EXPECT_NE(all.of(ElementType::Tetrahedron).find(Metric::MinDihedral), nullptr);
}

TEST(QualityMeshQuality, PointSizeArrayGivesPerEdgeTargets) {
  Mesh m = two_tets(false);
  DataArray size;
  size.name = "size";
  size.values = {1, 1, 1, 1, 1};
  m.set_point_data(size);
  const MeshQuality q = mesh_quality(m, {});
  EXPECT_EQ(q.size_source, "point array 'size'");
  EXPECT_NEAR((*q.of(ElementType::Triangle).find(Metric::SizeMin))[0], 1.0, 1e-12);
  size.values[0] = 0;
  m.set_point_data(size);
  EXPECT_THROW(mesh_quality(m, {}), Error);
}

TEST(QualityMeshQuality, StatsMedianAndArgs) {
  const Stats s = stats({3, 1, 4, 1, 5, 9});
  EXPECT_EQ(s.count, 6u);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 9);
  EXPECT_EQ(s.argmax, 5u);
  EXPECT_EQ(s.argmin, 1u);
  EXPECT_DOUBLE_EQ(s.mean, 23.0 / 6.0);
  EXPECT_DOUBLE_EQ(s.median, 3.5);
  EXPECT_DOUBLE_EQ(stats({2, 7, 5}).median, 5);
}

// A long sequence's median comes from its buckets (core/rank_select.h): the
// same value as a selection on a copy, odd and even counts, ties, a subset;
// and -0.0 or NaN among the values keeps the plain selection.
TEST(QualityMeshQuality, LongStatsMedianIsTheSelectionsMedian) {
  const auto plain_median = [](std::vector<double> v) {
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    double m = v[mid];
    if (v.size() % 2 == 0) m = 0.5 * (*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)) + m);
    return m;
  };
  std::mt19937_64 rng(1);
  std::lognormal_distribution<double> metric(0.2, 0.3);
  for (std::size_t n : {4095, 4096, 4097, 100000, 100001}) {
    std::vector<double> v(n);
    for (double& x : v) x = metric(rng);
    EXPECT_EQ(stats(v).median, plain_median(v)) << n;
    std::vector<std::size_t> odd_ones;
    std::vector<double> picked;
    for (std::size_t j = 1; j < n; j += 2) {
      odd_ones.push_back(j);
      picked.push_back(v[j]);
    }
    EXPECT_EQ(stats(v, odd_ones).median, plain_median(picked)) << n;
    for (double& x : v) x = std::round(x * 4) / 4;  // ties
    EXPECT_EQ(stats(v).median, plain_median(v)) << n;
  }
  std::vector<double> zeros(5000, 0.0);
  for (std::size_t j = 0; j < zeros.size(); j += 3) zeros[j] = -0.0;
  EXPECT_EQ(std::signbit(stats(zeros).median), std::signbit(plain_median(zeros)));
}

// The histogram's bins from a product per value, corrected at the exact
// edges, count as a division per value did.
TEST(QualityMeshQuality, HistogramCountsAsTheDivisionDid) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<double> v(200000);
  for (double& x : v) x = u(rng);
  const std::vector<double> edges = histogram_edges(Metric::ScaledJacobian, ElementType::Tetrahedron, {});
  for (double e : edges) v.push_back(e);  // every edge itself, and just beside it
  for (double e : edges) v.push_back(std::nextafter(e, -2.0));
  for (double e : edges) v.push_back(std::nextafter(e, 2.0));
  const Histogram h = histogram(v, edges);
  const std::size_t bins = edges.size() - 1;
  std::vector<std::size_t> want(bins, 0);
  std::size_t below = 0, above = 0;
  for (double x : v) {
    if (x < edges.front()) { ++below; continue; }
    if (x > edges.back()) { ++above; continue; }
    std::size_t bin = bins - 1;  // the last bin is closed on the right
    for (std::size_t b = 0; b + 1 < bins; ++b)
      if (x < edges[b + 1]) { bin = b; break; }
    ++want[bin];
  }
  EXPECT_EQ(h.below, below);
  EXPECT_EQ(h.above, above);
  EXPECT_EQ(h.counts, want);
}

TEST(QualityMeshQuality, HistogramUsesFixedBinsWithClosedLastBin) {
  const std::vector<double> edges = histogram_edges(Metric::ScaledJacobian, ElementType::Tetrahedron, {});
  ASSERT_EQ(edges.size(), 21u);
  EXPECT_EQ(edges.front(), -1);
  EXPECT_EQ(edges.back(), 1);
  const Histogram h = histogram({-2, -1, 0, 0.999, 1, 1.5}, edges);
  EXPECT_EQ(h.below, 1u);
  EXPECT_EQ(h.above, 1u);
  EXPECT_EQ(h.counts.front(), 1u);
  EXPECT_EQ(h.counts[10], 1u);
  EXPECT_EQ(h.counts.back(), 2u);
  std::size_t total = h.below + h.above;
  for (auto c : h.counts) total += c;
  EXPECT_EQ(total, 6u);
}

TEST(QualityMeshQuality, DimensionalBinsSpanBothMeshes) {
  const MeshQuality a = mesh_quality(two_tets(false), {});
  Mesh bigger = two_tets(false);
  for (double& c : bigger.coords) c *= 2;
  const MeshQuality b = mesh_quality(bigger, {});
  const std::vector<double>& va = *a.of(ElementType::Tetrahedron).find(Metric::Volume);
  const std::vector<double>& vb = *b.of(ElementType::Tetrahedron).find(Metric::Volume);
  const std::vector<double> edges = histogram_edges(Metric::Volume, ElementType::Tetrahedron, {&a, &b});
  EXPECT_DOUBLE_EQ(edges.front(), std::min(*std::min_element(va.begin(), va.end()), *std::min_element(vb.begin(), vb.end())));
  EXPECT_DOUBLE_EQ(edges.back(), 8 * *std::max_element(va.begin(), va.end()));
}

TEST(QualityMeshQuality, QualityArraysCoverEveryElementInBlockOrder) {
  Mesh m = two_tets(true);
  const MeshQuality q = mesh_quality(m, {});
  add_quality_arrays(m, q);
  const DataArray* sj = m.find_cell_data("quality:scaled_jacobian");
  ASSERT_NE(sj, nullptr);
  ASSERT_EQ(sj->values.size(), 3u);  // triangle first, then the two tets
  EXPECT_GT(sj->values[0], 0);
  EXPECT_LT(sj->values[2], 0);
  const DataArray* vol = m.find_cell_data("quality:volume");
  ASSERT_NE(vol, nullptr);
  EXPECT_EQ(vol->values[0], 0);  // does not apply to the triangle
  const DataArray* status = m.find_cell_data("quality:status");
  ASSERT_NE(status, nullptr);
  EXPECT_EQ(status->values[2], 2);
}

TEST(QualityMeshQuality, ReportHasStableKeysAndByRef) {
  Mesh m = two_tets(true);
  const MeshQuality q = mesh_quality(m, {});
  MeasuredMesh mm{"two.mesh", &m, &q, {evaluate(parse_requirement("inverted==0"), q)}};
  QualityReportOptions opt;
  opt.by_ref = true;
  opt.exit_code = 1;
  const auto j = quality_report({mm}, opt);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  ASSERT_GE(keys.size(), 6u);
  EXPECT_EQ(keys[0], "schema");
  EXPECT_EQ(keys[1], "tool");
  EXPECT_EQ(keys[2], "input");
  EXPECT_EQ(j["schema"], "pam.report/1");
  EXPECT_EQ(j["status"], "requirements_failed");
  EXPECT_EQ(j["inverted"], 1);
  EXPECT_EQ(j["counts"]["tetrahedra"], 2);
  EXPECT_EQ(j["by_ref"]["tetrahedra"].size(), 2u);
  EXPECT_EQ(j["by_ref"]["tetrahedra"][1]["ref"], 2);
  EXPECT_EQ(j["by_ref"]["tetrahedra"][1]["inverted"], 1);
  EXPECT_FALSE(j["requirements"][0]["passed"]);
  EXPECT_TRUE(j["metrics"]["tetrahedra"].contains("radius_edge"));
  EXPECT_EQ(quality_report({mm}, opt).dump(), j.dump());
}


TEST(QualityMeshQuality, FiguresInPlaceAreThoseOfThisVeryMeshOnly) {
  // The stored array itself where the figures are this mesh's and hold the
  // metric; nothing for a copy of the mesh (figure_reuse's matching is for
  // that), a metric not measured, a type without figures or a sizing metric.
  const Mesh m = two_tets(false);
  QualityOptions q;
  q.metrics = {Metric::RadiusEdge, Metric::MinDihedral};
  const MeshQuality measured = mesh_quality(m, q);
  const EarlierFigures earlier = earlier_figures(m, measured);
  const double* radius_edge = figures_in_place(earlier, m, ElementType::Tetrahedron, Metric::RadiusEdge);
  ASSERT_NE(radius_edge, nullptr);
  EXPECT_EQ(radius_edge, measured.of(ElementType::Tetrahedron).find(Metric::RadiusEdge)->data());
  EXPECT_NE(figures_in_place(earlier, m, ElementType::Tetrahedron, Metric::MinDihedral), nullptr);
  EXPECT_EQ(figures_in_place(earlier, m, ElementType::Tetrahedron, Metric::MeanRatio), nullptr);
  EXPECT_EQ(figures_in_place(earlier, m, ElementType::Tetrahedron, Metric::SizeMax), nullptr);
  EXPECT_EQ(figures_in_place(earlier, m, ElementType::Hexahedron, Metric::RadiusEdge), nullptr);
  const Mesh copy = m;
  EXPECT_EQ(figures_in_place(earlier, copy, ElementType::Tetrahedron, Metric::RadiusEdge), nullptr);
}

}  // namespace
}  // namespace pam
