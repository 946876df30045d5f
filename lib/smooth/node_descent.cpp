#include "smooth/node_descent.h"

#include <algorithm>
#include <cmath>

#include "smooth/node_patch.h"

namespace pam::smooth {

DescentResult descend(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints, Index node,
                      const std::function<double()>& objective, const DescentOptions& options) {
  return descend_with_gradient(mesh, domain, constraints, node, objective, std::function<Vec3()>(), options);
}

DescentResult descend_with_gradient(Mesh& mesh, const SmoothingDomain& domain, const NodeConstraints& constraints,
                                    Index node, const std::function<double()>& objective,
                                    const std::function<Vec3()>& analytic_gradient, const DescentOptions& options) {
  const Vec3 start = to_vec3(mesh.point(node));
  DescentResult best{start, objective(), false};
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
    double s = trial_step;
    for (int k = 0; k < options.max_halvings; ++k, s *= 0.5) {
      const Vec3 trial = constrained_position(mesh, domain, constraints, node, best.position + s * direction);
      const double f = value_at(trial);
      // Armijo: at least a small fraction of the decrease the slope promises.
      if (std::isfinite(f) && f < best.value - 1e-4 * s * gradient_norm) {
        const double decrease = best.value - f;
        best.position = trial;
        best.value = f;
        best.improved = true;
        found = decrease > options.min_decrease * std::abs(f);
        // The next step starts from twice this one: near a minimum the
        // accepted steps shrink, and restarting from first_step would spend
        // most evaluations on halving.
        trial_step = std::min(2 * s, options.first_step * length);
        break;
      }
    }
    if (!found) break;
  }
  place(mesh, node, start);
  return best;
}

}  // namespace pam::smooth
