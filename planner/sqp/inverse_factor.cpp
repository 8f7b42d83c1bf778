#include "planner/sqp/inverse_factor.hpp"

#include <cmath>

namespace knotspan::sqp {

FactorStatus inverse_cholesky_factor(const Eigen::MatrixXd& H, Eigen::MatrixXd& J,
                                     const std::function<bool()>& stop) {
  const Eigen::Index n = H.rows();
  const auto stopped = [&](Eigen::Index j) { return stop && j % 64 == 63 && stop(); };
  // Left-looking Cholesky by columns (one matrix-vector product per column, contiguous in column-major).
  Eigen::MatrixXd L = H;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (stopped(j)) return FactorStatus::kStopped;
    if (j > 0) L.col(j).tail(n - j).noalias() -= L.block(j, 0, n - j, j) * L.row(j).head(j).transpose();
    const double d = L(j, j);
    if (!(d > 0.0) || !std::isfinite(d)) return FactorStatus::kNotPositiveDefinite;
    L.col(j).tail(n - j) /= std::sqrt(d);
  }
  // U = Lᵀ is upper triangular and so is J = U⁻¹; its column j is −J(0:j, 0:j) U(0:j, j) / U(j, j) above the
  // diagonal and 1 / U(j, j) on it (n³/6 multiply-adds, the identity's zeros never touched).
  J.setZero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (stopped(j)) return FactorStatus::kStopped;
    const double ujj = L(j, j);
    if (j > 0)
      J.col(j).head(j).noalias() =
          -(J.topLeftCorner(j, j).triangularView<Eigen::Upper>() * L.row(j).head(j).transpose()) / ujj;
    J(j, j) = 1.0 / ujj;
  }
  return FactorStatus::kDone;
}

}  // namespace knotspan::sqp
