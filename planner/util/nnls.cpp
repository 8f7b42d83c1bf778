#include "planner/util/nnls.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

namespace knotspan {

namespace {

// Least squares on the passive columns, the others zero.
Eigen::VectorXd passive_solution(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                 const std::vector<bool>& passive) {
  std::vector<int> cols;
  for (int j = 0; j < static_cast<int>(passive.size()); ++j)
    if (passive[j]) cols.push_back(j);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(A.cols());
  if (cols.empty()) return z;
  Eigen::MatrixXd Ap(A.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < cols.size(); ++k) Ap.col(static_cast<Eigen::Index>(k)) = A.col(cols[k]);
  const Eigen::VectorXd zp = Ap.colPivHouseholderQr().solve(b);
  for (std::size_t k = 0; k < cols.size(); ++k) z[cols[k]] = zp[static_cast<Eigen::Index>(k)];
  return z;
}

}  // namespace

NnlsResult nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double dual_tol, const Deadline& deadline) {
  const int n = static_cast<int>(A.cols());
  NnlsResult r;
  r.x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(n, false);
  const double scale = std::max(1e-300, A.cwiseAbs().maxCoeff() * std::max(1.0, b.norm()));
  const int max_outer = 3 * std::max(1, n);
  Eigen::VectorXd w = A.transpose() * (b - A * r.x);
  while (r.iterations < max_outer) {
    if (deadline.passed()) {
      r.stopped = true;
      break;
    }
    // The zero variable whose increase lowers the residual fastest.
    int t = -1;
    double best = dual_tol * scale;
    for (int j = 0; j < n; ++j)
      if (!passive[j] && w[j] > best) best = w[t = j];
    if (t < 0) {
      r.converged = true;
      break;
    }
    ++r.iterations;
    passive[t] = true;
    // Inner loop: step towards the passive least-squares point, dropping variables that would turn negative.
    for (int inner = 0; inner <= n; ++inner) {
      if (deadline.passed()) {
        r.stopped = true;
        break;
      }
      Eigen::VectorXd z = passive_solution(A, b, passive);
      bool feasible = true;
      for (int j = 0; j < n; ++j)
        if (passive[j] && z[j] <= 0.0) feasible = false;
      if (feasible) {
        r.x = z;
        break;
      }
      double alpha = 1.0;
      for (int j = 0; j < n; ++j)
        if (passive[j] && z[j] <= 0.0) alpha = std::min(alpha, r.x[j] / (r.x[j] - z[j]));
      r.x += alpha * (z - r.x);
      for (int j = 0; j < n; ++j)
        if (passive[j] && r.x[j] <= 1e-15 * std::max(1.0, r.x.cwiseAbs().maxCoeff())) {
          passive[j] = false;
          r.x[j] = 0.0;
        }
    }
    if (r.stopped) break;
    w = A.transpose() * (b - A * r.x);
    // A column entered whose own solution had no positive part (dependent on the others): it stays out.
    if (!passive[t]) w[t] = 0.0;
  }
  r.x = r.x.cwiseMax(0.0);
  r.residual = (A * r.x - b).norm();
  return r;
}

}  // namespace knotspan
