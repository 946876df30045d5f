#pragma once
// Smoothing (§4.2): better node positions, same connectivity. The driver
// lists the domain's elements, measures them once and finds the region,
// builds the adjacency of the region's nodes only (smoothing_domain.h),
// untangles inverted elements first (any method; untangle_mesh.h), then
// runs the chosen method's sweeps until a sweep moves nothing or the sweep
// budget is spent, and reports quality before and after (after: the
// elements around the moved nodes measured again, the rest as before) and
// where inverted elements remain.
//
// Guarantees (checked with exact orientation predicates, per move in the
// method sweeps, per sweep in untangling, which keeps the positions of its
// best sweep): a valid input never gains an inverted element; the count of
// inverted elements never rises; Fixed nodes never move; Curve and Surface
// nodes that move land on their entity's projection; with keep
// requirements, a requirement the input meets still holds after the method
// sweeps, and one it fails is failed no worse (move_guard.h). Same input,
// same output: nodes are visited in index or colour order, the same for any
// thread count, and nothing is random.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "quality/requirement.h"
#include "smooth/node_constraints.h"
#include "smooth/smoothing_domain.h"
#include "smooth/untangle_mesh.h"

namespace pam::smooth {

enum class SmoothMethod {
  Laplace,   // global Laplacian, moves that would invert are refused
  Smart,     // smart Laplacian: a move is kept only if the patch's worst element improves
  Optimize,  // local optimisation of the mean ratio (optimization_sweep.h)
  // the untangling kernel's regularised mean ratio over every movable node,
  // a move kept unless it makes a valid element invalid (untangling_sweep.h)
  Regularized,
};

// "laplace", "smart", "optimize", "regularized".
const char* smooth_method_name(SmoothMethod m);
std::optional<SmoothMethod> smooth_method_from_name(const std::string& name);

struct SmoothOptions {
  SmoothMethod method = SmoothMethod::Optimize;
  int iterations = 10;           // sweeps of the method
  int untangling_iterations = 50;  // sweeps of untangling, while inverted elements remain
  Untangler untangler = Untangler::Regularized;  // untangle_mesh.h
  double untangling_epsilon = 0.01;  // the regularized untangler and method: eps, times l^3 (l^2 in 2D)
  double relaxation = 0.5;       // Laplacian: fraction of the way to the centroid, (0, 1]
  // Only the poor region: elements below this mean ratio (and inverted ones)...
  std::optional<double> only_below_mean_ratio;
  // ...or, for other metrics, one flag per mesh element in cell-data order.
  std::vector<std::uint8_t> poor_cells;
  // ...and/or the elements a repair changed: one flag per mesh element in
  // cell-data order (changed_elements.h); the region is the union of both.
  std::vector<std::uint8_t> changed_cells;
  int layers = 0;                // rings of elements added around the region
  // Requirements no move may break (move_guard.h); count subjects need
  // nothing. Untangling is exempt.
  std::vector<Requirement> keep;
  bool measure_time = false;     // timings only on request (deterministic reports)
  // Threads for the optimisation sweeps; the result is the same for any count.
  int threads = 1;
};

struct QualitySummary {
  std::size_t elements = 0;
  std::size_t inverted = 0;   // failing the exact orientation test
  double worst_mean_ratio = 0;
  double mean_mean_ratio = 0;
};

struct SmoothReport {
  SmoothMethod method = SmoothMethod::Optimize;
  OrientationFrame frame = OrientationFrame::Volume;
  int sweeps = 0;             // method sweeps run
  Untangler untangler = Untangler::Regularized;
  double untangling_epsilon = 0.01;
  int untangling_sweeps = 0;  // untangling sweeps run
  std::size_t inverted_after_untangling = 0;  // before the method's sweeps
  std::size_t nodes_moved = 0;        // nodes whose final position differs from the input
  std::size_t nodes_movable = 0;      // nodes that were allowed to move
  std::size_t elements_selected = 0;  // elements of the region (all, without a region)
  std::size_t changed_elements = 0;   // domain elements flagged by changed_cells
  std::size_t moves_refused_by_keep = 0;
  std::array<std::size_t, 4> nodes_by_motion{};  // fixed, curve, surface, free (nodes of elements)
  QualitySummary before, after;
  // The elements still inverted at the end (after.inverted of them), in
  // domain order (SmoothRun gives their cells in the input's numbering).
  std::vector<InvertedElement> inverted;
  std::optional<double> seconds;  // only with SmoothOptions::measure_time
};

QualitySummary quality_summary(const Mesh& mesh, const SmoothingDomain& domain, int threads = 1);

// Smooths mesh in place. Throws BadInput for a mesh without elements of
// dimension 2 or 3, a bad option (iterations < 0, relaxation outside (0, 1],
// layers < 0), poor_cells or changed_cells of the wrong length, or a keep
// requirement on a sizing metric.
SmoothReport smooth_mesh(Mesh& mesh, const NodeConstraints& constraints, const SmoothOptions& options);

}  // namespace pam::smooth
