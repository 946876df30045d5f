#include "quality/element_figures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unistd.h>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/output_set.h"
#include "quality/metric_selection.h"
#include "../core/damaged_file_test_support.h"
#include "../smooth/smoothing_fixtures.h"

namespace pam {
namespace {

using smooth::testing::cube_grid;
using smooth::testing::square_grid;

// The gate's metrics, whose tets take the full kernel.
QualityOptions gate_metrics() {
  QualityOptions o;
  o.metrics = metrics_from_names({"radius_edge", "min_dihedral", "scaled_jacobian", "edge_ratio"});
  return o;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pam_figures_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string write_figures_file(const Mesh& mesh, const MeshQuality& q, const std::string& name) {
  const std::string path = temp_path(name);
  OutputSet outputs;
  write_figures(outputs.open(path), mesh, q);
  outputs.commit();
  return path;
}

// Every figure, bit for bit: what reuse must keep.
void expect_same_figures(const MeshQuality& a, const MeshQuality& b) {
  EXPECT_EQ(a.inverted, b.inverted);
  EXPECT_EQ(a.degenerate, b.degenerate);
  for (ElementType t : kAllElementTypes) {
    const TypeQuality& x = a.of(t);
    const TypeQuality& y = b.of(t);
    ASSERT_EQ(x.metrics, y.metrics) << element_type_name(t);
    EXPECT_EQ(x.validity, y.validity) << element_type_name(t);
    for (std::size_t k = 0; k < x.values.size(); ++k)
      for (std::size_t e = 0; e < x.values[k].size(); ++e)
        ASSERT_EQ(std::memcmp(&x.values[k][e], &y.values[k][e], sizeof(double)), 0)
            << element_type_name(t) << " " << metric_name(x.metrics[k]) << " element " << e;
  }
}

// The cube grid with its boundary triangles, one node moved and one tet
// inverted by moving a node through its opposite face: some elements
// change, most do not.
Mesh with_boundary(int n) {
  Mesh m = cube_grid(n, ElementType::Tetrahedron);
  const Index tri[3] = {0, 1, static_cast<Index>(n + 2)};
  m.block(ElementType::Triangle).add(tri, 3);
  return m;
}

TEST(QualityElementFigures, ReusedFiguresAreTheMeasuredOnesBitForBit) {
  const Mesh earlier = with_boundary(4);
  const MeshQuality measured_earlier = mesh_quality(earlier, gate_metrics());
  const std::string path = write_figures_file(earlier, measured_earlier, "reuse");

  Mesh now = earlier;
  double* p = now.point(31);  // an interior node
  p[0] += 0.07;
  p[2] -= 0.05;
  const StoredFigures stored(path);
  EXPECT_EQ(stored.signature(), mesh_signature(earlier));
  EXPECT_NE(stored.signature(), mesh_signature(now));
  try {
    (void)stored.figures_of(now, "the moved mesh");
    ADD_FAILURE() << "figures taken for another mesh";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("not measured on the moved mesh"), std::string::npos) << e.what();
  }
  const EarlierFigures figures = stored.figures_of(earlier, "earlier");
  const MeshQuality reused = mesh_quality(now, gate_metrics(), "", &figures);
  expect_same_figures(reused, mesh_quality(now, gate_metrics()));
  // Only the tets around the moved node were measured.
  const TypeQuality& tets = reused.of(ElementType::Tetrahedron);
  EXPECT_GT(tets.reused, 0u);
  EXPECT_LT(tets.reused, tets.count);
  EXPECT_EQ(reused.of(ElementType::Triangle).reused, 1u);
  std::filesystem::remove(path);
}

TEST(QualityElementFigures, RenumberedAndAppendedElementsAreFoundByTheirNodes) {
  // A repair as refine makes one: elements reordered, one split with a new
  // node appended, the inverted figure carried too.
  Mesh earlier = with_boundary(3);
  double* q = earlier.point(21);  // (1/3, 1/3, 1/3), inside
  q[0] = q[1] = q[2] = 0.95;       // past its neighbours: tets at it invert
  const MeshQuality measured_earlier = mesh_quality(earlier, gate_metrics());
  ASSERT_GT(measured_earlier.inverted, 0u);
  const std::string path = write_figures_file(earlier, measured_earlier, "renumbered");

  Mesh now = earlier;
  ElementBlock& tets = now.block(ElementType::Tetrahedron);
  std::reverse(tets.refs.begin(), tets.refs.end());
  for (std::size_t a = 0, b = tets.size() - 1; a < b; ++a, --b)
    std::swap_ranges(tets.element(a), tets.element(a) + 4, tets.element(b));
  const Index centre = now.add_node(0.5, 0.5, 0.5);
  Index* last = tets.element(tets.size() - 1);
  const Index split[4] = {last[0], last[1], last[2], centre};
  last[3] = centre;  // the old tet is gone: two new ones stand for it
  tets.add(split, 1);
  const StoredFigures stored(path);
  const EarlierFigures figures = stored.figures_of(earlier, "earlier");
  const MeshQuality reused = mesh_quality(now, gate_metrics(), "", &figures);
  expect_same_figures(reused, mesh_quality(now, gate_metrics()));
  EXPECT_EQ(reused.of(ElementType::Tetrahedron).reused, tets.size() - 2);
  std::filesystem::remove(path);
}

TEST(QualityElementFigures, SameNodesInAnotherOrderAreMeasured) {
  // The same node set, two nodes swapped: the other orientation, whose
  // figures (inverted, a negative scaled Jacobian) differ.
  const Mesh earlier = cube_grid(2, ElementType::Tetrahedron);
  const std::string path = write_figures_file(earlier, mesh_quality(earlier, gate_metrics()), "order");
  Mesh now = earlier;
  Index* t = now.block(ElementType::Tetrahedron).element(0);
  std::swap(t[1], t[2]);
  const StoredFigures stored(path);
  const EarlierFigures figures = stored.figures_of(earlier, "earlier");
  const MeshQuality reused = mesh_quality(now, gate_metrics(), "", &figures);
  expect_same_figures(reused, mesh_quality(now, gate_metrics()));
  EXPECT_EQ(reused.of(ElementType::Tetrahedron).validity[0], Validity::Inverted);
  EXPECT_EQ(reused.of(ElementType::Tetrahedron).reused, now.block(ElementType::Tetrahedron).size() - 1);
  std::filesystem::remove(path);
}

TEST(QualityElementFigures, NothingIsTakenWhereAMetricIsMissingOrSized) {
  const Mesh mesh = cube_grid(2, ElementType::Tetrahedron);
  const std::string path = write_figures_file(mesh, mesh_quality(mesh, gate_metrics()), "missing");
  const StoredFigures stored(path);
  const EarlierFigures figures = stored.figures_of(mesh, "mesh");
  // A metric the file lacks.
  QualityOptions more = gate_metrics();
  more.metrics.push_back(Metric::MeanRatio);
  EXPECT_EQ(mesh_quality(mesh, more, "", &figures).of(ElementType::Tetrahedron).reused, 0u);
  // A sizing metric: a size is not a function of the points.
  QualityOptions sized = gate_metrics();
  sized.size = 0.5;
  sized.metrics.push_back(Metric::SizeMax);
  EXPECT_EQ(mesh_quality(mesh, sized, "", &figures).of(ElementType::Tetrahedron).reused, 0u);
  // A subset of the stored metrics is taken.
  QualityOptions fewer;
  fewer.metrics = metrics_from_names({"radius_edge", "scaled_jacobian"});
  const MeshQuality subset = mesh_quality(mesh, fewer, "", &figures);
  EXPECT_EQ(subset.of(ElementType::Tetrahedron).reused, mesh.block(ElementType::Tetrahedron).size());
  expect_same_figures(subset, mesh_quality(mesh, fewer));
  std::filesystem::remove(path);
}

TEST(QualityElementFigures, EitherTetKernelsFiguresStandForTheOthers) {
  // The lighter kernel (radius-edge, edge ratio and dihedrals only) and the
  // full one give those figures through the same functions: taken either
  // way, they are bit for bit what the other kernel measures. Tets of all
  // shapes: a grid with nodes jittered, one pushed through a face.
  Mesh mesh = cube_grid(3, ElementType::Tetrahedron);
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    double* p = mesh.point(static_cast<Index>(n));
    p[0] += 0.05 * std::sin(3.1 * static_cast<double>(n));
    p[1] += 0.04 * std::cos(1.7 * static_cast<double>(n));
  }
  mesh.point(21)[0] = 0.9;
  QualityOptions light;
  light.metrics = metrics_from_names({"radius_edge", "min_dihedral", "max_dihedral", "edge_ratio"});
  const std::size_t tets = mesh.block(ElementType::Tetrahedron).size();
  const std::string full_path = write_figures_file(mesh, mesh_quality(mesh, gate_metrics()), "full");
  const std::string light_path = write_figures_file(mesh, mesh_quality(mesh, light), "light");
  {
    const StoredFigures full(full_path);
    const EarlierFigures figures = full.figures_of(mesh, "mesh");
    QualityOptions asked = light;
    asked.metrics.pop_back();  // max_dihedral: not in the gate's file
    asked.metrics.pop_back();
    asked.metrics.push_back(Metric::EdgeRatio);
    const MeshQuality taken = mesh_quality(mesh, asked, "", &figures);
    EXPECT_EQ(taken.of(ElementType::Tetrahedron).reused, tets);
    expect_same_figures(taken, mesh_quality(mesh, asked));
  }
  {
    const StoredFigures lighter(light_path);
    const EarlierFigures figures = lighter.figures_of(mesh, "mesh");
    // The light file's figures, taken, against the full kernel's measure
    // of the same metrics.
    QualityOptions asked;
    asked.metrics = metrics_from_names({"radius_edge", "min_dihedral", "edge_ratio"});
    asked.required = {Metric::RadiusEdge};
    QualityOptions full_kernel = asked;
    full_kernel.metrics.push_back(Metric::ScaledJacobian);  // measured, to compare with
    const MeshQuality measured = mesh_quality(mesh, full_kernel);
    const MeshQuality taken = mesh_quality(mesh, asked, "", &figures);
    EXPECT_EQ(taken.of(ElementType::Tetrahedron).reused, tets);
    for (Metric m : asked.metrics) {
      const std::vector<double>& a = *taken.of(ElementType::Tetrahedron).find(m);
      const std::vector<double>& b = *measured.of(ElementType::Tetrahedron).find(m);
      ASSERT_EQ(std::memcmp(a.data(), b.data(), tets * sizeof(double)), 0) << metric_name(m);
    }
  }
  std::filesystem::remove(full_path);
  std::filesystem::remove(light_path);
}

TEST(QualityElementFigures, APlanarMeshsFiguresAreNotTakenForASurfaces) {
  Mesh planar = square_grid(3, ElementType::Triangle);
  QualityOptions o;
  o.metrics = metrics_from_names({"radius_edge", "scaled_jacobian", "area"});
  const std::string path = write_figures_file(planar, mesh_quality(planar, o), "planar");
  const StoredFigures stored(path);
  const EarlierFigures figures = stored.figures_of(planar, "planar");
  EXPECT_EQ(mesh_quality(planar, o, "", &figures).of(ElementType::Triangle).reused,
            planar.block(ElementType::Triangle).size());
  Mesh surface = planar;
  surface.dimension = 3;  // the same points, unsigned areas
  EXPECT_EQ(mesh_quality(surface, o, "", &figures).of(ElementType::Triangle).reused, 0u);
  std::filesystem::remove(path);
}

TEST(QualityElementFigures, ADamagedFileIsBadInput) {
  const Mesh mesh = cube_grid(1, ElementType::Tetrahedron);
  const std::string path = write_figures_file(mesh, mesh_quality(mesh, gate_metrics()), "damaged");
  const std::string bytes = test::file_bytes(path);
  const auto expect_bad = [&](const std::string& content, const std::string& why) {
    test::expect_refused(path, content, why, [](const std::string& p) { const StoredFigures stored(p); });
  };
  expect_bad("MeshVersionFormatted 2\n", "no PAMFIG1 header");
  expect_bad(bytes.substr(0, bytes.size() - 8), "ends inside");
  expect_bad(bytes + "x", "bytes after");
  std::string bad_metric = bytes;
  const std::size_t at = bad_metric.find("edge_ratio");
  ASSERT_NE(at, std::string::npos);
  bad_metric.replace(at, 10, "edge_ratia");
  expect_bad(bad_metric, "is not a stored metric");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pam
