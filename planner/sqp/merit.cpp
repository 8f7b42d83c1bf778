#include "planner/sqp/merit.hpp"

#include <algorithm>
#include <cmath>

namespace knotspan::sqp {

void Merit::update(const Eigen::VectorXd& lambda) {
  const double top = lambda.size() ? lambda.cwiseAbs().maxCoeff() : 0.0;
  // Powell's rule: at least 1.5 x the largest multiplier, and half-way down towards it when larger (a penalty
  // kept at a transient peak would make the line search blind to the objective).
  const double target = std::max(1.5 * top, 1e-3);
  penalty = penalty < target ? target : 0.5 * (penalty + target);
}

double backtrack(double phi0, double dphi0, double alpha, double phi) {
  const double curvature = phi - phi0 - dphi0 * alpha;
  double next = 0.5 * alpha;
  if (curvature > 0.0) next = -dphi0 * alpha * alpha / (2.0 * curvature);
  if (!std::isfinite(next)) next = 0.5 * alpha;
  return std::clamp(next, 0.1 * alpha, 0.5 * alpha);
}

}  // namespace knotspan::sqp
