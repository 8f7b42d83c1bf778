#include "planner/sqp/quasi_newton.hpp"

#include <cmath>

namespace knotspan::sqp {

namespace {
// Powell's damping threshold: sᵀy must be at least this share of sᵀBs.
constexpr double kDamping = 0.2;
// Ceiling of the initial rescaling, so one huge curvature pair cannot freeze the steps.
constexpr double kMaxInitialScale = 1e6;
}  // namespace

void QuasiNewton::reset(int n, double initial_scale) {
  scale_ = initial_scale;
  B_ = Eigen::MatrixXd::Identity(n, n) * initial_scale;
  updates_ = 0;
}

bool QuasiNewton::update(const Eigen::VectorXd& s, const Eigen::VectorXd& y_in) {
  const double ss = s.squaredNorm();
  if (!(ss > 1e-24)) return false;
  Eigen::VectorXd y = y_in;
  if (updates_ == 0) {
    const double sy = s.dot(y), yy = y.squaredNorm();
    if (sy > 0.0 && std::isfinite(yy)) B_ *= std::min(kMaxInitialScale, yy / sy) / B_(0, 0);
  }
  const Eigen::VectorXd Bs = B_ * s;
  const double sBs = s.dot(Bs);
  double sy = s.dot(y);
  if (!(sBs > 0.0) || !std::isfinite(sy)) return false;
  if (sy < kDamping * sBs) {
    const double theta = (1.0 - kDamping) * sBs / (sBs - sy);
    y = theta * y + (1.0 - theta) * Bs;
    sy = s.dot(y);
    ++damped_;
  }
  B_.noalias() += y * (y.transpose() / sy);
  B_.noalias() -= Bs * (Bs.transpose() / sBs);
  B_ = 0.5 * (B_ + B_.transpose()).eval();  // keep exact symmetry against rounding drift
  ++updates_;
  return true;
}

}  // namespace knotspan::sqp
