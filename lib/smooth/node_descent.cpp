#include "smooth/node_descent.h"

#include <algorithm>
#include <cmath>

#include "smooth/node_patch.h"

namespace pam::smooth {
namespace {

// Solves a x = b for the symmetric n x n (n <= 3) matrix a by Cholesky;
// false when a is not positive definite (to a relative tolerance).
bool solve_positive_definite(int n, double a[3][3], const double b[3], double x[3]) {
  double l[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double scale = 0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(a[i][i]));
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  for (int j = 0; j < n; ++j) {
    double d = a[j][j];
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    if (!(d > 1e-12 * scale)) return false;
    l[j][j] = std::sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      double v = a[i][j];
      for (int k = 0; k < j; ++k) v -= l[i][k] * l[j][k];
      l[i][j] = v / l[j][j];
    }
  }
  double y[3];
  for (int i = 0; i < n; ++i) {
    double v = b[i];
    for (int k = 0; k < i; ++k) v -= l[i][k] * y[k];
    y[i] = v / l[i][i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double v = y[i];
    for (int k = i + 1; k < n; ++k) v -= l[k][i] * x[k];
    x[i] = v / l[i][i];
  }
  return true;
}

// The line search of both descents: trial points best.position + s *
// direction for s = first, first / 2, ... (options.max_halvings of them),
// each put on the node's constraint; the first whose objective is under the
// Armijo line best.value + 1e-4 s slope (slope: the objective's derivative
// along direction, negative) becomes `best`. Returns the accepted s, 0 when
// none was accepted; *found: the decrease was worth another step.
double backtrack(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints, Index node,
                 const std::function<double()>& objective, const DescentOptions& options, const Vec3& direction,
                 double first, double slope, DescentResult& best, bool* found) {
  *found = false;
  double s = first;
  for (int k = 0; k < options.max_halvings; ++k, s *= 0.5) {
    const Vec3 trial = constrained_position(mesh, domain, constraints, node, best.position + s * direction);
    place(mesh, node, trial);
    const double f = objective();
    // Armijo: at least a small fraction of the decrease the slope promises.
    if (std::isfinite(f) && f < best.value + 1e-4 * s * slope) {
      const double decrease = best.value - f;
      best.position = trial;
      best.value = f;
      best.improved = true;
      *found = decrease > options.min_decrease * std::abs(f);
      return s;
    }
  }
  return 0;
}

}  // namespace

DescentResult descend(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints, Index node,
                      const std::function<double()>& objective, const DescentOptions& options) {
  return descend_with_gradient(mesh, domain, constraints, node, objective, std::function<Vec3()>(), options);
}

DescentResult descend_with_gradient(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                                    Index node, const std::function<double()>& objective,
                                    const std::function<Vec3()>& analytic_gradient, const DescentOptions& options) {
  const Vec3 start = to_vec3(mesh.point(node));
  const double start_value = objective();
  DescentResult best{start, start_value, false, start_value};
  const double length = patch_length(mesh, domain, node);
  if (!(length > 0) || !std::isfinite(best.value)) return best;

  auto value_at = [&](const Vec3& p) {
    place(mesh, node, p);
    return objective();
  };
  double trial_step = options.first_step * length;
  for (int step = 0; step < options.max_steps; ++step) {
    place(mesh, node, best.position);
    const MoveBasis basis = move_basis(mesh, domain, constraints, node);
    if (basis.size == 0) break;
    const double h = options.difference_step * length;
    double gradient[3] = {0, 0, 0};
    double gradient_norm2 = 0;
    if (analytic_gradient) {
      const Vec3 g = analytic_gradient();
      for (int i = 0; i < basis.size; ++i) {
        gradient[i] = dot(g, basis.axes[i]);
        gradient_norm2 += gradient[i] * gradient[i];
      }
    }
    for (int i = 0; i < basis.size && !analytic_gradient; ++i) {
      const Vec3 plus = constrained_position(mesh, domain, constraints, node, best.position + h * basis.axes[i]);
      const Vec3 minus = constrained_position(mesh, domain, constraints, node, best.position - h * basis.axes[i]);
      const double fp = value_at(plus), fm = value_at(minus);
      // Next to a barrier one side is infinite: fall back to a one-sided difference.
      if (std::isfinite(fp) && std::isfinite(fm)) gradient[i] = (fp - fm) / (2 * h);
      else if (std::isfinite(fp)) gradient[i] = (fp - best.value) / h;
      else if (std::isfinite(fm)) gradient[i] = (best.value - fm) / h;
      gradient_norm2 += gradient[i] * gradient[i];
    }
    const double gradient_norm = std::sqrt(gradient_norm2);
    if (!(gradient_norm > 0) || !std::isfinite(gradient_norm)) break;
    Vec3 direction{0, 0, 0};
    for (int i = 0; i < basis.size; ++i) direction = direction + (-gradient[i] / gradient_norm) * basis.axes[i];

    bool found = false;
    const double s = backtrack(mesh, domain, constraints, node, objective, options, direction, trial_step,
                               -gradient_norm, best, &found);
    // The next step starts from twice this one: near a minimum the accepted
    // steps shrink, and restarting from first_step would spend most
    // evaluations on halving.
    if (s > 0) trial_step = std::min(2 * s, options.first_step * length);
    if (!found) break;
  }
  place(mesh, node, start);
  return best;
}

DescentResult descend_newton(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                             Index node, const std::function<double()>& objective,
                             const std::function<bool(NodeDerivatives*)>& derivatives,
                             const DescentOptions& options) {
  const Vec3 start = to_vec3(mesh.point(node));
  const double start_value = objective();
  DescentResult best{start, start_value, false, start_value};
  const double length = patch_length(mesh, domain, node);
  if (!(length > 0) || !std::isfinite(best.value)) return best;

  const double max_step = options.first_step * length;
  double trial_step = max_step;  // the steepest-descent fallback's, as descend_with_gradient
  for (int step = 0; step < options.max_steps; ++step) {
    place(mesh, node, best.position);
    const MoveBasis basis = move_basis(mesh, domain, constraints, node);
    if (basis.size == 0) break;
    NodeDerivatives at;
    if (!derivatives(&at) || !std::isfinite(at.value)) break;
    const int n = basis.size;
    double g[3] = {0, 0, 0}, h[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double gradient_norm2 = 0;
    for (int i = 0; i < n; ++i) {
      g[i] = dot(at.gradient, basis.axes[i]);
      gradient_norm2 += g[i] * g[i];
      Vec3 hv{0, 0, 0};
      for (int r = 0; r < 3; ++r)
        hv[r] = at.hessian[r][0] * basis.axes[i][0] + at.hessian[r][1] * basis.axes[i][1] +
                at.hessian[r][2] * basis.axes[i][2];
      for (int j = 0; j < n; ++j) h[j][i] = dot(basis.axes[j], hv);
    }
    const double gradient_norm = std::sqrt(gradient_norm2);
    if (!(gradient_norm > 0) || !std::isfinite(gradient_norm)) break;

    double minus_g[3] = {-g[0], -g[1], -g[2]}, p[3] = {0, 0, 0};
    Vec3 direction{0, 0, 0};
    double slope = 0;  // directional derivative along `direction`
    const bool newton = solve_positive_definite(n, h, minus_g, p);
    if (newton) {
      for (int i = 0; i < n; ++i) {
        direction = direction + p[i] * basis.axes[i];
        slope += g[i] * p[i];
      }
      // The decrement -slope is twice the decrease the quadratic model
      // promises: below the threshold the node has converged.
      if (0.5 * -slope <= options.min_decrease * std::abs(best.value)) break;
      const double length_of_step = norm(direction);
      if (length_of_step > max_step) {
        direction = (max_step / length_of_step) * direction;
        slope *= max_step / length_of_step;
      }
    } else {
      for (int i = 0; i < n; ++i) direction = direction + (-trial_step * g[i] / gradient_norm) * basis.axes[i];
      slope = -trial_step * gradient_norm;
    }

    bool found = false;
    const double s = backtrack(mesh, domain, constraints, node, objective, options, direction, 1, slope, best, &found);
    if (s > 0 && !newton) trial_step = std::min(2 * s * trial_step, max_step);
    if (!found) break;
  }
  place(mesh, node, start);
  return best;
}

}  // namespace pam::smooth
