#include "planner/sqp/merit.hpp"

#include <algorithm>
#include <cmath>

namespace knotspan::sqp {

void Merit::set_weights(const Eigen::VectorXd& tolerances) {
  weight.resize(tolerances.size());
  if (!tolerances.size()) return;
  const double loosest = tolerances.maxCoeff();
  // A row without a positive tolerance (none in knotspan) keeps weight 1 rather than an infinite one.
  for (Eigen::Index i = 0; i < tolerances.size(); ++i)
    weight[i] = tolerances[i] > 0.0 && std::isfinite(loosest) ? loosest / tolerances[i] : 1.0;
}

double Merit::violation(const Eigen::VectorXd& g) const {
  if (!weight.size()) return g.cwiseMax(0.0).sum();
  double v = 0.0;
  for (Eigen::Index i = 0; i < g.size(); ++i) v += weight[i] * std::max(0.0, g[i]);
  return v;
}

double Merit::violation(const Eigen::VectorXd& g, const std::vector<int>& rows) const {
  double v = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    v += weight_of(rows[k]) * std::max(0.0, g[static_cast<Eigen::Index>(k)]);
  return v;
}

void Merit::update(const Eigen::VectorXd& lambda, const std::vector<int>& rows) {
  double top = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    top = std::max(top, std::abs(lambda[static_cast<Eigen::Index>(k)]) / weight_of(rows[k]));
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
