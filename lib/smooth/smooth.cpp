#include "smooth/smooth.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.h"
#include "core/parallel_chunks.h"
#include "smooth/active_nodes.h"
#include "smooth/element_shape_cache.h"
#include "smooth/laplacian_sweep.h"
#include "smooth/move_guard.h"
#include "smooth/optimization_sweep.h"
#include "smooth/smoothing_region.h"
#include "smooth/untangle_mesh.h"
#include "smooth/untangling_sweep.h"

namespace pam::smooth {
namespace {

// Fewer elements than this per thread are not worth starting one for.
constexpr std::size_t kMinElementsPerThread = 8192;

void check_options(const SmoothOptions& o) {
  auto bad = [](const std::string& why) { throw_bad_input("bad smoothing option", "", 0, why); };
  if (o.iterations < 0) bad("iterations must be >= 0, got " + std::to_string(o.iterations));
  if (o.untangling_iterations < 0)
    bad("untangling iterations must be >= 0, got " + std::to_string(o.untangling_iterations));
  if (!(o.relaxation > 0 && o.relaxation <= 1)) bad("relaxation must be in (0, 1], got " + std::to_string(o.relaxation));
  if (o.layers < 0) bad("layers must be >= 0, got " + std::to_string(o.layers));
  if (o.threads < 1) bad("threads must be >= 1, got " + std::to_string(o.threads));
  if (!(o.untangling_epsilon > 0 && std::isfinite(o.untangling_epsilon)))
    bad("untangling epsilon must be > 0, got " + std::to_string(o.untangling_epsilon));
}

UntangleOptions untangle_options(const SmoothOptions& o) {
  UntangleOptions u;
  u.method = o.untangler;
  u.max_sweeps = o.untangling_iterations;
  u.epsilon = o.untangling_epsilon;
  u.threads = o.threads;
  return u;
}

RegularizedSweepOptions regularized_smoothing(const SmoothOptions& o) {
  RegularizedSweepOptions r;
  r.epsilon = o.untangling_epsilon;
  r.keep_valid = true;
  r.threads = o.threads;
  return r;
}

// The mean ratio and exact validity of each domain element at the current
// positions.
struct ElementShapes {
  std::vector<double> ratio;
  std::vector<std::uint8_t> valid;
};

// Every element's shape, measured on the threads, each element into its own slot.
void measure_elements(const Mesh& mesh, const SmoothingDomain& domain, int threads, ElementShapes& shapes) {
  shapes.ratio.resize(domain.element_count());
  shapes.valid.resize(domain.element_count());
  parallel_chunks(shapes.ratio.size(), threads, kMinElementsPerThread, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t e = begin; e < end; ++e) {
      const ElementView v = domain.view(mesh, e);
      shapes.ratio[e] = mean_ratio(mesh, domain.frame(), v);
      shapes.valid[e] = is_valid(mesh, domain.frame(), v) ? 1 : 0;
    }
  });
}

// The shapes of the listed elements measured again (the others have not
// changed: none of their nodes moved).
void remeasure_elements(const Mesh& mesh, const SmoothingDomain& domain, int threads,
                        const std::vector<std::size_t>& elements, ElementShapes& shapes) {
  parallel_chunks(elements.size(), threads, kMinElementsPerThread, [&](std::size_t begin, std::size_t end, int) {
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t e = elements[i];
      const ElementView v = domain.view(mesh, e);
      shapes.ratio[e] = mean_ratio(mesh, domain.frame(), v);
      shapes.valid[e] = is_valid(mesh, domain.frame(), v) ? 1 : 0;
    }
  });
}

// Summed in element order, so the figures are the same for any thread
// count and whichever elements were measured again.
QualitySummary summary_of(const ElementShapes& shapes) {
  QualitySummary s;
  s.elements = shapes.ratio.size();
  double sum = 0;
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < s.elements; ++e) {
    worst = std::min(worst, shapes.ratio[e]);
    sum += shapes.ratio[e];
    if (!shapes.valid[e]) ++s.inverted;
  }
  s.worst_mean_ratio = s.elements ? worst : 0;
  s.mean_mean_ratio = s.elements ? sum / static_cast<double>(s.elements) : 0;
  return s;
}

}  // namespace

const char* smooth_method_name(SmoothMethod m) {
  switch (m) {
    case SmoothMethod::Laplace: return "laplace";
    case SmoothMethod::Smart: return "smart";
    case SmoothMethod::Optimize: return "optimize";
    case SmoothMethod::Regularized: return "regularized";
  }
  return "?";
}

std::optional<SmoothMethod> smooth_method_from_name(const std::string& name) {
  for (SmoothMethod m : {SmoothMethod::Laplace, SmoothMethod::Smart, SmoothMethod::Optimize, SmoothMethod::Regularized})
    if (name == smooth_method_name(m)) return m;
  return std::nullopt;
}

QualitySummary quality_summary(const Mesh& mesh, const SmoothingDomain& domain, int threads) {
  ElementShapes shapes;
  measure_elements(mesh, domain, threads, shapes);
  return summary_of(shapes);
}

SmoothReport smooth_mesh(Mesh& mesh, const NodeConstraints& constraints, const SmoothOptions& options) {
  check_options(options);
  const auto started = std::chrono::steady_clock::now();
  // The element list first, with no adjacency: the region, found from
  // per-element passes, decides whose adjacency is built (its nodes').
  SmoothingDomain domain(mesh, constraints, std::vector<std::uint8_t>(mesh.node_count(), 0));
  SmoothReport report;
  report.method = options.method;
  report.frame = domain.frame();
  // Measured once for the report and the region; after the smoothing only
  // the elements around a moved node are measured again.
  ElementShapes measured;
  measure_elements(mesh, domain, options.threads, measured);
  report.before = summary_of(measured);

  std::vector<std::uint8_t> selected(domain.element_count(), 1);
  const bool poor_region = !options.poor_cells.empty() || options.only_below_mean_ratio;
  const bool changed_region = !options.changed_cells.empty();
  if (poor_region || changed_region) {
    std::vector<std::uint8_t> seed(domain.element_count(), 0);
    if (!options.poor_cells.empty()) {
      seed = domain_elements_from_cells(mesh, domain, options.poor_cells);
    } else if (options.only_below_mean_ratio) {
      // As elements_below_mean_ratio() decides, from the values measured above.
      for (std::size_t e = 0; e < seed.size(); ++e)
        seed[e] = measured.ratio[e] < *options.only_below_mean_ratio || !measured.valid[e];
    }
    if (changed_region) {
      const std::vector<std::uint8_t> changed = domain_elements_from_cells(mesh, domain, options.changed_cells);
      report.changed_elements = static_cast<std::size_t>(std::count(changed.begin(), changed.end(), 1));
      for (std::size_t e = 0; e < seed.size(); ++e) seed[e] = seed[e] || changed[e];
    }
    // An inverted element is always poor: a region that left one out would
    // leave it inverted, whatever the metric asked for says of it.
    for (std::size_t e = 0; e < seed.size(); ++e) seed[e] = seed[e] || !measured.valid[e];
    selected = grow_by_layers(mesh, domain, std::move(seed), options.layers);
  }
  report.elements_selected = static_cast<std::size_t>(std::count(selected.begin(), selected.end(), 1));

  std::vector<std::uint8_t> movable = nodes_of_elements(mesh, domain, selected);
  // Every node that may move is a node of the region: only those need the
  // elements and neighbours around them.
  const std::vector<std::uint8_t> region_nodes = movable;
  domain.restrict_adjacency(mesh, region_nodes);
  const std::vector<std::uint8_t> used =
      nodes_of_elements(mesh, domain, std::vector<std::uint8_t>(domain.element_count(), 1));
  for (std::size_t n = 0; n < movable.size(); ++n) {
    const NodeMotion m = constraints.motion(static_cast<Index>(n));
    if (used[n]) ++report.nodes_by_motion[static_cast<int>(m)];
    if (m == NodeMotion::Fixed) movable[n] = 0;
    if (movable[n]) ++report.nodes_movable;
  }
  const std::vector<double> input_coords = mesh.coords;
  constraints.prepare(movable, options.threads);
  MoveGuard guard(mesh, options.keep, movable);

  // Nothing inverted: untangling would find nothing to do (the same
  // figures), so the measuring above stands for its own.
  const UntangleResult untangled = report.before.inverted > 0
                                       ? untangle_mesh(mesh, domain, constraints, movable, untangle_options(options))
                                       : UntangleResult{};
  report.untangler = options.untangler;
  report.untangling_epsilon = options.untangling_epsilon;
  report.untangling_sweeps = untangled.sweeps;
  report.inverted_after_untangling = untangled.inverted_after;

  ActiveNodes active(movable);
  MoveGuard* keep = guard.empty() ? nullptr : &guard;
  NodeColouring colouring;
  std::optional<ElementShapeCache> shapes;  // across the optimisation sweeps: their moves are its only changes
  if (options.method == SmoothMethod::Optimize || options.method == SmoothMethod::Regularized)
    colouring = colour_nodes(mesh, domain, movable);
  if (options.method == SmoothMethod::Optimize) shapes.emplace(domain);
  for (int sweep = 0; sweep < options.iterations; ++sweep) {
    SweepResult r;
    switch (options.method) {
      case SmoothMethod::Laplace:
        r = laplacian_sweep(mesh, domain, constraints, active, options.relaxation, LaplacianAcceptance::KeepValid,
                            keep);
        break;
      case SmoothMethod::Smart:
        r = laplacian_sweep(mesh, domain, constraints, active, options.relaxation, LaplacianAcceptance::ImproveWorst,
                            keep);
        break;
      case SmoothMethod::Optimize:
        r = optimization_sweep(mesh, domain, constraints, active, colouring, options.threads, {}, keep, &*shapes);
        break;
      case SmoothMethod::Regularized:
        r = regularized_sweep(mesh, domain, constraints, active, colouring, regularized_smoothing(options), keep);
        break;
    }
    ++report.sweeps;
    if (r.nodes_moved == 0) break;
  }

  // Only the elements around a moved node can have changed shape; every
  // node that moves is a node of the region, whose adjacency is complete.
  std::vector<std::uint8_t> stale(domain.element_count(), 0);
  std::vector<std::size_t> remeasure;
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    bool moved = false;
    for (int k = 0; k < 3 && !moved; ++k) moved = mesh.coords[3 * n + k] != input_coords[3 * n + k];
    if (!moved) continue;
    ++report.nodes_moved;
    if (!region_nodes[n]) throw_internal("smoothing moved node " + std::to_string(n) + ", outside its region");
    std::size_t count = 0;
    const Index* elems = domain.elements_of(static_cast<Index>(n), &count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t e = static_cast<std::size_t>(elems[i]);
      if (!stale[e]) remeasure.push_back(e);
      stale[e] = 1;
    }
  }
  std::sort(remeasure.begin(), remeasure.end());
  report.moves_refused_by_keep = guard.refused();
  remeasure_elements(mesh, domain, options.threads, remeasure, measured);
  report.after = summary_of(measured);
  if (report.after.inverted > 0) {
    std::vector<std::size_t> inverted;
    for (std::size_t e = 0; e < measured.valid.size(); ++e)
      if (!measured.valid[e]) inverted.push_back(e);
    report.inverted = describe_inverted(mesh, domain, constraints, movable, inverted);
  }
  if (options.measure_time)
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace pam::smooth
