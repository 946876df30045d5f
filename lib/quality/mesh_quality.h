#pragma once
// Per-element quality arrays for a whole mesh, one set per element type, and
// what is derived from them: statistics, per-ref summaries, histograms with
// fixed bins, and the cell-data arrays written for ParaView.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "quality/element_validity.h"
#include "quality/metric_catalog.h"

namespace pam {

struct QualityOptions {
  // Metrics to compute; empty: every metric that applies (sizing metrics only
  // when a target size is known).
  std::vector<Metric> metrics;
  // Metrics computed in addition (those a requirement gates on), whatever
  // `metrics` says.
  std::vector<Metric> required;
  // Target edge length; 0: use the point array "size" when the mesh has one.
  double size = 0;
  // Threads measuring the elements; the figures are the same for any count.
  int threads = 1;
  // The element types measured; empty: every type. The others keep their
  // count and nothing else.
  std::vector<ElementType> types;
};

struct TypeQuality {
  ElementType type = ElementType::Edge;
  std::size_t count = 0;
  std::size_t inverted = 0;
  std::size_t degenerate = 0;
  std::vector<Validity> validity;            // #count
  std::vector<Metric> metrics;               // computed metrics, catalog order
  std::vector<std::vector<double>> values;   // #metrics by #count
  // Elements whose figures were taken from earlier ones (EarlierFigures)
  // rather than measured.
  std::size_t reused = 0;

  // nullptr when the metric was not computed for this type.
  const std::vector<double>* find(Metric m) const;
};

struct MeshQuality {
  std::array<TypeQuality, kElementTypeCount> types;
  std::size_t inverted = 0;
  std::size_t degenerate = 0;
  bool planar = false;       // 2D mesh: triangles and quads carry an orientation
  std::string size_source;   // "", "--size", "point array 'size'"
  double size = 0;           // the --size value when size_source is "--size"

  const TypeQuality& of(ElementType t) const { return types[static_cast<int>(t)]; }
};

// Figures measured earlier on `mesh` (quality/element_figures.h keeps them
// in a file and reads them in place): an element of the mesh measured now
// that is one of `mesh`'s, by quality/figure_reuse.h's rule, takes its
// figures from here. A type whose earlier figures lack a metric asked for
// now, or for which a sizing metric is asked, is measured whole. The tets'
// two kernels (tet_radius_and_angles and tet_metrics) give the lighter
// one's figures through the same functions of the same core, so either
// kernel's figures stand for the other's.
struct EarlierType {
  bool measured = false;  // false: no figures for this type
  std::size_t count = 0;
  const Validity* validity = nullptr;  // #count
  std::vector<Metric> metrics;
  std::vector<const double*> values;   // #metrics arrays of #count

  // nullptr when the metric is not there.
  const double* find(Metric m) const;
};
struct EarlierFigures {
  const Mesh* mesh = nullptr;
  bool planar = false;
  std::array<EarlierType, kElementTypeCount> types;
};

// The figures `quality` holds of `mesh`, as EarlierFigures (pointing into
// `quality`, which must outlive the result): figures measured in this
// process, for a second mesh that shares elements with `mesh`.
EarlierFigures earlier_figures(const Mesh& mesh, const MeshQuality& quality);

// The values of metric `m` for the elements of type `t` of `mesh` straight
// from `earlier`, where those are figures of this very mesh (earlier.mesh
// is &mesh) holding `m` for every such element, as mesh_quality() would
// take them: the same numbers, without copying a whole mesh's worth of
// them. nullptr otherwise (another mesh, a type or metric not there, a
// sizing metric), where mesh_quality() is the way.
const double* figures_in_place(const EarlierFigures& earlier, const Mesh& mesh, ElementType t, Metric m);

// Throws BadInput when a sizing metric is asked for without a target size,
// or when the 'size' point array is not positive everywhere. With
// `earlier`, the figures are the same numbers, only fewer are measured.
MeshQuality mesh_quality(const Mesh& mesh, const QualityOptions& options, const std::string& path = "",
                         const EarlierFigures* earlier = nullptr);

// True for a 2D mesh (mesh.dimension == 2): its triangles and quads lie in
// the xy plane and carry an orientation.
bool is_planar(const Mesh& mesh);

// The metrics of one element (element `e` of the block of type `t`) with the
// same definitions and the same numbers mesh_quality() gives, for callers
// that measure a few elements many times (smoothing's move guard):
// values[k] is metrics[k]. Every metric must apply to `t` (find_definition)
// and not be a sizing metric; throws Internal otherwise (from the same
// field mapping mesh_quality() uses).
void element_metrics(const Mesh& mesh, ElementType t, std::size_t e, const Metric* metrics, std::size_t count,
                     double* values);

struct Stats {
  std::size_t count = 0;
  double min = 0, max = 0, mean = 0, median = 0;
  std::size_t argmin = 0, argmax = 0;  // element index within its type's block
};

// Median of an even count is the mean of the two middle values.
Stats stats(const std::vector<double>& values);
Stats stats(const std::vector<double>& values, const std::vector<std::size_t>& subset);

struct RefSummary {
  Ref ref = 0;
  std::size_t count = 0;
  std::size_t inverted = 0;
  std::size_t degenerate = 0;
  std::vector<Stats> metrics;  // parallel to TypeQuality::metrics
};

// Ascending by ref.
std::vector<RefSummary> by_ref(const ElementBlock& block, const TypeQuality& quality);

struct Histogram {
  std::vector<double> edges;  // #bins + 1, ascending
  std::vector<std::size_t> counts;
  std::size_t below = 0;  // values < edges.front()
  std::size_t above = 0;  // values > edges.back()
};

// Bin edges for `m` on type `t`: the catalog's fixed bins, or for dimensional
// metrics the range of the data over all `meshes` measured together.
std::vector<double> histogram_edges(Metric m, ElementType t, const std::vector<const MeshQuality*>& meshes);
Histogram histogram(const std::vector<double>& values, const std::vector<double>& edges);

// Adds one cell-data array per computed metric, named "quality:<metric>", and
// "quality:status" (0 valid, 1 degenerate, 2 inverted). Elements a metric
// does not apply to get 0.
void add_quality_arrays(Mesh& mesh, const MeshQuality& quality);

}  // namespace pam
