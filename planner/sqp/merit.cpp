#include "planner/sqp/merit.hpp"

#include <algorithm>
#include <cmath>

namespace knotspan::sqp {

void Merit::update(const Eigen::VectorXd& lambda) {
  const double top = lambda.size() ? lambda.cwiseAbs().maxCoeff() : 0.0;
  if (penalty < 1.1 * top) penalty = std::max(1.5 * top, 1e-3);
}

double backtrack(double phi0, double dphi0, double alpha, double phi) {
  const double curvature = phi - phi0 - dphi0 * alpha;
  double next = 0.5 * alpha;
  if (curvature > 0.0) next = -dphi0 * alpha * alpha / (2.0 * curvature);
  if (!std::isfinite(next)) next = 0.5 * alpha;
  return std::clamp(next, 0.1 * alpha, 0.5 * alpha);
}

}  // namespace knotspan::sqp
