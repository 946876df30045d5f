#include "quality/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "core/parallel_chunks.h"
#include "core/rank_select.h"
#include "quality/figure_reuse.h"
#include "quality/hex_quad_metrics.h"
#include "quality/simplex_metrics.h"

namespace pam {

namespace {

// Local edges per element type, in VTK/MEDIT node order.
const std::vector<std::array<int, 2>>& local_edges(ElementType t) {
  static const std::vector<std::array<int, 2>> edge = {{0, 1}};
  static const std::vector<std::array<int, 2>> tri = {{0, 1}, {1, 2}, {2, 0}};
  static const std::vector<std::array<int, 2>> quad = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  static const std::vector<std::array<int, 2>> tet = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  static const std::vector<std::array<int, 2>> hex = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                                      {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  switch (t) {
    case ElementType::Edge: return edge;
    case ElementType::Triangle: return tri;
    case ElementType::Quadrilateral: return quad;
    case ElementType::Tetrahedron: return tet;
    case ElementType::Hexahedron: return hex;
  }
  return edge;
}

// True when every metric asked of a tet is one tet_radius_and_angles gives
// (sizing metrics are measured apart): the lighter kernel then serves.
bool radius_and_angles_suffice(const Metric* metrics, std::size_t count) {
  return std::all_of(metrics, metrics + count, [](Metric m) {
    return metric_info(m).needs_size || m == Metric::RadiusEdge || m == Metric::EdgeRatio || m == Metric::MinDihedral ||
           m == Metric::MaxDihedral;
  });
}

// The value of metric `m` from the per-type metric structs; the switch is the
// one place that maps catalog names to kernel fields.
double pick(Metric m, const TetMetrics& q) {
  switch (m) {
    case Metric::RadiusEdge: return q.radius_edge;
    case Metric::RadiusRatio: return q.radius_ratio;
    case Metric::AspectRatio: return q.aspect_ratio;
    case Metric::MeanRatio: return q.mean_ratio;
    case Metric::ScaledJacobian: return q.scaled_jacobian;
    case Metric::Jacobian: return q.jacobian;
    case Metric::MinDihedral: return q.min_dihedral;
    case Metric::MaxDihedral: return q.max_dihedral;
    case Metric::EdgeRatio: return q.edge_ratio;
    case Metric::Volume: return q.volume;
    default: throw_internal(std::string("metric ") + metric_name(m) + " is not a tetrahedron metric");
  }
}
double pick(Metric m, const TriangleMetrics& q) {
  switch (m) {
    case Metric::RadiusEdge: return q.radius_edge;
    case Metric::MinAngle: return q.min_angle;
    case Metric::MaxAngle: return q.max_angle;
    case Metric::AspectRatio: return q.aspect_ratio;
    case Metric::ScaledJacobian: return q.scaled_jacobian;
    case Metric::EdgeRatio: return q.edge_ratio;
    case Metric::Area: return q.area;
    default: throw_internal(std::string("metric ") + metric_name(m) + " is not a triangle metric");
  }
}
template <class Q>
double pick_quad_hex(Metric m, const Q& q) {
  switch (m) {
    case Metric::ScaledJacobian: return q.scaled_jacobian;
    case Metric::Shape: return q.shape;
    case Metric::Skew: return q.skew;
    case Metric::Condition: return q.condition;
    case Metric::EdgeRatio: return q.edge_ratio;
    case Metric::Taper: return q.taper;
    case Metric::Stretch: return q.stretch;
    case Metric::Jacobian: return q.jacobian;
    default: throw_internal(std::string("metric ") + metric_name(m) + " is not a quad/hex metric");
  }
}
double pick(Metric m, const QuadMetrics& q) { return m == Metric::Area ? q.area : pick_quad_hex(m, q); }
double pick(Metric m, const HexMetrics& q) { return m == Metric::Volume ? q.volume : pick_quad_hex(m, q); }

bool is_sizing(Metric m) { return metric_info(m).needs_size; }

// True when the earlier figures of type `t` can stand for what `now` is
// about to measure: every metric asked for is there, none is a sizing
// metric (a size is not a function of the points), and the elements lie in
// the same kind of space (a planar mesh's triangles are signed).
bool reusable(const EarlierFigures& earlier, ElementType t, const TypeQuality& now, bool planar) {
  const EarlierType& was = earlier.types[static_cast<int>(t)];
  if (!earlier.mesh || !was.measured || was.count != earlier.mesh->block(t).size() || was.count == 0) return false;
  if (earlier.planar != planar) return false;
  return std::all_of(now.metrics.begin(), now.metrics.end(),
                     [&](Metric m) { return !is_sizing(m) && was.find(m) != nullptr; });
}

}  // namespace

const double* EarlierType::find(Metric m) const {
  for (std::size_t k = 0; k < metrics.size(); ++k)
    if (metrics[k] == m) return values[k];
  return nullptr;
}

const double* figures_in_place(const EarlierFigures& earlier, const Mesh& mesh, ElementType t, Metric m) {
  if (earlier.mesh != &mesh || is_sizing(m)) return nullptr;
  TypeQuality now;
  now.metrics = {m};
  if (!reusable(earlier, t, now, is_planar(mesh))) return nullptr;
  return earlier.types[static_cast<int>(t)].find(m);
}

EarlierFigures earlier_figures(const Mesh& mesh, const MeshQuality& quality) {
  EarlierFigures f;
  f.mesh = &mesh;
  f.planar = quality.planar;
  for (const TypeQuality& tq : quality.types) {
    EarlierType& et = f.types[static_cast<int>(tq.type)];
    et.measured = tq.count > 0 && tq.validity.size() == tq.count;
    if (!et.measured) continue;
    et.count = tq.count;
    et.validity = tq.validity.data();
    for (std::size_t k = 0; k < tq.metrics.size(); ++k) {
      if (is_sizing(tq.metrics[k])) continue;
      et.metrics.push_back(tq.metrics[k]);
      et.values.push_back(tq.values[k].data());
    }
  }
  return f;
}

const std::vector<double>* TypeQuality::find(Metric m) const {
  for (std::size_t k = 0; k < metrics.size(); ++k)
    if (metrics[k] == m) return &values[k];
  return nullptr;
}

bool is_planar(const Mesh& mesh) {
  // The readers decide: MEDIT says Dimension 2; the VTK and MSH readers set
  // 2 for a mesh without volume elements whose z are all 0. A MEDIT
  // "Dimension 3" surface that happens to lie in z = 0 stays a surface.
  return mesh.dimension == 2;
}

MeshQuality mesh_quality(const Mesh& mesh, const QualityOptions& options, const std::string& path,
                         const EarlierFigures* earlier) {
  MeshQuality result;
  result.planar = is_planar(mesh);
  std::vector<std::uint8_t> in_place;  // filled for the first type that can reuse

  const DataArray* size_array = nullptr;
  if (options.size > 0) {
    result.size_source = "--size";
    result.size = options.size;
  } else if ((size_array = mesh.find_point_data("size")) != nullptr) {
    if (size_array->components != 1 || size_array->values.size() != mesh.node_count())
      throw_bad_input("bad size array", path, 0, "point array 'size' must have one value per node");
    for (std::size_t n = 0; n < size_array->values.size(); ++n)
      if (!(size_array->values[n] > 0) || !std::isfinite(size_array->values[n]))
        throw_bad_input("bad size array", path, 0,
                        "point array 'size' must be positive; node " + std::to_string(n + 1) + " has " +
                            std::to_string(size_array->values[n]));
    result.size_source = "point array 'size'";
  }
  const bool have_size = !result.size_source.empty();
  std::vector<Metric> asked = options.metrics;
  asked.insert(asked.end(), options.required.begin(), options.required.end());
  for (Metric m : asked)
    if (is_sizing(m) && !have_size)
      throw_bad_input("cannot compute metric", path, 0,
                      std::string("'") + metric_name(m) + "' needs a target size: give --size H or a point array 'size'");

  for (ElementType t : kAllElementTypes) {
    const ElementBlock& block = mesh.block(t);
    TypeQuality& tq = result.types[static_cast<int>(t)];
    tq.type = t;
    tq.count = block.size();
    if (block.empty()) continue;
    if (!options.types.empty() && std::find(options.types.begin(), options.types.end(), t) == options.types.end())
      continue;
    for (const MetricDefinition& d : metric_definitions()) {
      if (d.type != t) continue;
      const auto listed = [&](const std::vector<Metric>& list) {
        return std::find(list.begin(), list.end(), d.metric) != list.end();
      };
      const bool wanted = listed(options.required) ||
                          (options.metrics.empty() ? (!is_sizing(d.metric) || have_size) : listed(options.metrics));
      if (wanted) tq.metrics.push_back(d.metric);
    }
    tq.values.assign(tq.metrics.size(), std::vector<double>(block.size(), 0.0));
    tq.validity.assign(block.size(), Validity::Valid);

    const int stride = block.stride();
    const auto& edges = local_edges(t);
    const bool angles_only = radius_and_angles_suffice(tq.metrics.data(), tq.metrics.size());
    // Where each element's figures come from: the earlier mesh's element
    // (its index in the earlier block) or kNotReused, measured here.
    std::vector<std::size_t> source;
    std::vector<const double*> earlier_values;
    const EarlierType* earlier_type = nullptr;
    if (earlier && reusable(*earlier, t, tq, result.planar)) {
      earlier_type = &earlier->types[static_cast<int>(t)];
      for (Metric m : tq.metrics) earlier_values.push_back(earlier_type->find(m));
      if (in_place.empty()) in_place = nodes_in_place(mesh, *earlier->mesh);
      source = figure_sources(mesh, *earlier->mesh, t, in_place);
    }
    // Each element writes only its own slots: the blocks go in chunks on
    // options.threads threads, and the counts are taken afterwards.
    auto measure = [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t e = begin; e < end; ++e) {
        if (earlier_type && source[e] != kNotReused) {
          const std::size_t from = source[e];
          tq.validity[e] = earlier_type->validity[from];
          for (std::size_t k = 0; k < tq.metrics.size(); ++k) tq.values[k][e] = earlier_values[k][from];
          continue;
        }
        const Index* nodes = block.element(e);
        const double* p[8];
        for (int k = 0; k < stride; ++k) p[k] = mesh.point(nodes[k]);
        Validity validity = Validity::Valid;
        auto store = [&](auto const& q) {
          validity = q.validity;
          for (std::size_t k = 0; k < tq.metrics.size(); ++k)
            if (!is_sizing(tq.metrics[k])) tq.values[k][e] = pick(tq.metrics[k], q);
        };
        switch (t) {
          case ElementType::Edge: break;
          case ElementType::Triangle: store(triangle_metrics(p[0], p[1], p[2], result.planar)); break;
          case ElementType::Quadrilateral: store(quad_metrics(p, result.planar)); break;
          case ElementType::Tetrahedron:
            store(angles_only ? tet_radius_and_angles(p[0], p[1], p[2], p[3]) : tet_metrics(p[0], p[1], p[2], p[3]));
            break;
          case ElementType::Hexahedron: store(hex_metrics(p)); break;
        }
        if (t == ElementType::Edge && p[0][0] == p[1][0] && p[0][1] == p[1][1] && p[0][2] == p[1][2])
          validity = Validity::Degenerate;
        tq.validity[e] = validity;

        if (have_size) {
          double smax = 0, smin = kMetricMax;
          for (const auto& ed : edges) {
            const double* a = p[ed[0]];
            const double* b = p[ed[1]];
            const double len = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                         (a[2] - b[2]) * (a[2] - b[2]));
            const double target = size_array ? 0.5 * (size_array->values[nodes[ed[0]]] + size_array->values[nodes[ed[1]]])
                                             : options.size;
            smax = std::max(smax, len / target);
            smin = std::min(smin, len / target);
          }
          for (std::size_t k = 0; k < tq.metrics.size(); ++k) {
            if (tq.metrics[k] == Metric::SizeMax) tq.values[k][e] = smax;
            if (tq.metrics[k] == Metric::SizeMin) tq.values[k][e] = smin;
          }
        }
      }
    };
    parallel_chunks(block.size(), options.threads, 2048, measure);  // a small block is not worth a thread
    if (earlier_type)
      tq.reused = static_cast<std::size_t>(
          std::count_if(source.begin(), source.end(), [](std::size_t s) { return s != kNotReused; }));
    for (Validity v : tq.validity) {
      if (v == Validity::Inverted) ++tq.inverted;
      if (v == Validity::Degenerate) ++tq.degenerate;
    }
    result.inverted += tq.inverted;
    result.degenerate += tq.degenerate;
  }
  return result;
}

void element_metrics(const Mesh& mesh, ElementType t, std::size_t e, const Metric* metrics, std::size_t count,
                     double* values) {
  const Index* nodes = mesh.block(t).element(e);
  const double* p[8];
  for (int k = 0; k < nodes_per_element(t); ++k) p[k] = mesh.point(nodes[k]);
  auto store = [&](auto const& q) {
    for (std::size_t k = 0; k < count; ++k) values[k] = pick(metrics[k], q);
  };
  switch (t) {
    case ElementType::Edge:  // edges have sizing metrics only
      if (count) throw_internal(std::string("metric ") + metric_name(metrics[0]) + " cannot be measured per edge");
      break;
    case ElementType::Triangle: store(triangle_metrics(p[0], p[1], p[2], is_planar(mesh))); break;
    case ElementType::Quadrilateral: store(quad_metrics(p, is_planar(mesh))); break;
    case ElementType::Tetrahedron:
      store(radius_and_angles_suffice(metrics, count) ? tet_radius_and_angles(p[0], p[1], p[2], p[3])
                                                      : tet_metrics(p[0], p[1], p[2], p[3]));
      break;
    case ElementType::Hexahedron: store(hex_metrics(p)); break;
  }
}

namespace {

// Below this many values the median is selected on a copy of them all:
// bucketing them first would cost more than it saves.
constexpr std::size_t kBucketedMedianFrom = 4096;

// The figures of `count` values, value(j) for j < count standing for
// element index(j): one pass for the extremes and the sum, a selection for
// the median (by buckets, core/rank_select.h, where the values allow it).
template <class Value, class IndexOf>
Stats stats_of(std::size_t count, Value value, IndexOf index) {
  Stats s;
  s.count = count;
  if (count == 0) return s;
  s.min = s.max = value(0);
  s.argmin = s.argmax = index(0);
  double sum = 0;
  bool ordered = true;  // no NaN, no -0.0: values_at_rank's answer is nth_element's
  for (std::size_t j = 0; j < count; ++j) {
    const double v = value(j);
    if (v < s.min) { s.min = v; s.argmin = index(j); }
    if (v > s.max) { s.max = v; s.argmax = index(j); }
    sum += v;
    if (std::isnan(v) || (v == 0 && std::signbit(v))) ordered = false;
  }
  s.mean = sum / static_cast<double>(count);
  const std::size_t mid = count / 2;
  if (ordered && count >= kBucketedMedianFrom && std::isfinite(s.min) && std::isfinite(s.max)) {
    const RankValues r = values_at_rank(count, value, s.min, s.max, mid);
    s.median = count % 2 == 0 ? 0.5 * (r.below + r.at) : r.at;
    return s;
  }
  std::vector<double> sorted(count);
  for (std::size_t j = 0; j < count; ++j) sorted[j] = value(j);
  std::nth_element(sorted.begin(), sorted.begin() + mid, sorted.end());
  s.median = sorted[mid];
  if (sorted.size() % 2 == 0) {
    const double lower = *std::max_element(sorted.begin(), sorted.begin() + mid);
    s.median = 0.5 * (lower + s.median);
  }
  return s;
}

}  // namespace

// The whole array without an index list of the same length, which the gate's
// statistics of every metric would otherwise fill and read (docs/pipeline.md).
Stats stats(const std::vector<double>& values) {
  return stats_of(values.size(), [&](std::size_t j) { return values[j]; }, [](std::size_t j) { return j; });
}

Stats stats(const std::vector<double>& values, const std::vector<std::size_t>& subset) {
  return stats_of(subset.size(), [&](std::size_t j) { return values[subset[j]]; },
                  [&](std::size_t j) { return subset[j]; });
}

std::vector<RefSummary> by_ref(const ElementBlock& block, const TypeQuality& quality) {
  std::map<Ref, std::vector<std::size_t>> members;  // ordered: deterministic output
  for (std::size_t e = 0; e < block.size(); ++e) members[block.refs[e]].push_back(e);
  std::vector<RefSummary> out;
  for (const auto& [ref, elems] : members) {
    RefSummary r;
    r.ref = ref;
    r.count = elems.size();
    for (std::size_t e : elems) {
      if (quality.validity[e] == Validity::Inverted) ++r.inverted;
      if (quality.validity[e] == Validity::Degenerate) ++r.degenerate;
    }
    for (const auto& v : quality.values) r.metrics.push_back(stats(v, elems));
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<double> histogram_edges(Metric m, ElementType t, const std::vector<const MeshQuality*>& meshes) {
  HistogramBins bins = metric_info(m).histogram;
  if (bins.from_data) {
    bool any = false;
    double lo = 0, hi = 0;
    for (const MeshQuality* q : meshes) {
      const std::vector<double>* v = q->of(t).find(m);
      if (!v || v->empty()) continue;
      const auto [mn, mx] = std::minmax_element(v->begin(), v->end());
      lo = any ? std::min(lo, *mn) : *mn;
      hi = any ? std::max(hi, *mx) : *mx;
      any = true;
    }
    if (!any || !(hi > lo)) {
      // One value (or none): a unit-wide bin range around it.
      lo = lo - 0.5;
      hi = lo + 1.0;
    }
    bins.lo = lo;
    bins.hi = hi;
  }
  std::vector<double> edges(bins.bins + 1);
  for (int i = 0; i <= bins.bins; ++i) edges[i] = bins.lo + (bins.hi - bins.lo) * i / bins.bins;
  edges.back() = bins.hi;
  return edges;
}

Histogram histogram(const std::vector<double>& values, const std::vector<double>& edges) {
  Histogram h;
  h.edges = edges;
  const std::size_t bins = edges.size() - 1;
  h.counts.assign(bins, 0);
  const double lo = edges.front(), hi = edges.back();
  // Bins per unit, once: the bin it gives is only a first guess, which the
  // exact edges below correct, so a product in place of each value's
  // division changes no count.
  double per_unit = static_cast<double>(bins) / (hi - lo);
  if (!std::isfinite(per_unit)) per_unit = 0;  // the edges below find the bin from the first
  for (double v : values) {
    if (v < lo) { ++h.below; continue; }
    if (v > hi) { ++h.above; continue; }
    // The last bin is closed on the right so that the ideal value of a
    // bounded metric (1 for a shape measure) falls inside.
    // (NaN, which no comparison above caught, to the last bin.)
    const double guess = (v - lo) * per_unit;
    auto bin = !(guess < static_cast<double>(bins)) ? bins - 1 : static_cast<std::size_t>(guess);
    // Guard the rounding of the guess against the exact edges.
    while (bin > 0 && v < edges[bin]) --bin;
    while (bin + 1 < bins && v >= edges[bin + 1]) ++bin;
    ++h.counts[bin];
  }
  return h;
}

void add_quality_arrays(Mesh& mesh, const MeshQuality& quality) {
  const std::size_t total = mesh.element_count();
  std::vector<Metric> present;
  for (const MetricInfo& info : metric_infos())
    for (const TypeQuality& tq : quality.types)
      if (tq.find(info.metric)) {
        present.push_back(info.metric);
        break;
      }
  for (Metric m : present) {
    DataArray a;
    a.name = std::string("quality:") + metric_name(m);
    a.values.assign(total, 0.0);
    for (const TypeQuality& tq : quality.types) {
      const std::vector<double>* v = tq.find(m);
      if (!v) continue;
      std::copy(v->begin(), v->end(), a.values.begin() + static_cast<std::ptrdiff_t>(mesh.cell_offset(tq.type)));
    }
    mesh.set_cell_data(std::move(a));
  }
  DataArray status;
  status.name = "quality:status";
  status.integer = true;
  status.values.assign(total, 0.0);
  for (const TypeQuality& tq : quality.types) {
    const std::size_t off = mesh.cell_offset(tq.type);
    for (std::size_t e = 0; e < tq.validity.size(); ++e) status.values[off + e] = static_cast<double>(tq.validity[e]);
  }
  mesh.set_cell_data(std::move(status));
}

}  // namespace pam
