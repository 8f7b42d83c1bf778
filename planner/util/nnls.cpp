#include "planner/util/nnls.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

namespace knotspan {

namespace {

// Least squares on the passive columns, the others zero: by the normal equations on the precomputed Gram
// matrix (k^3 / 3 a solve instead of a QR of the rows x k columns, which made the certificate ~30 % of a
// default plan's time), by column-pivoted QR where the passive columns are (nearly) dependent.
Eigen::VectorXd passive_solution(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& gram,
                                 const Eigen::VectorXd& Atb, const std::vector<bool>& passive) {
  std::vector<int> cols;
  for (int j = 0; j < static_cast<int>(passive.size()); ++j)
    if (passive[j]) cols.push_back(j);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(A.cols());
  if (cols.empty()) return z;
  const auto k = static_cast<Eigen::Index>(cols.size());
  Eigen::MatrixXd Gp(k, k);
  Eigen::VectorXd cp(k);
  for (Eigen::Index r = 0; r < k; ++r) {
    cp[r] = Atb[cols[r]];
    for (Eigen::Index c = 0; c < k; ++c) Gp(r, c) = gram(cols[r], cols[c]);
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(Gp);
  Eigen::VectorXd zp;
  // rcond of the Gram matrix is the square of the columns': 1e-12 keeps the normal equations to well-
  // conditioned sets, where they lose nothing the certificate's 1e-4 tolerances could see.
  if (ldlt.info() == Eigen::Success && ldlt.isPositive() && ldlt.rcond() > 1e-12) {
    zp = ldlt.solve(cp);
  } else {
    Eigen::MatrixXd Ap(A.rows(), k);
    for (Eigen::Index c = 0; c < k; ++c) Ap.col(c) = A.col(cols[c]);
    zp = Ap.colPivHouseholderQr().solve(b);
  }
  for (Eigen::Index c = 0; c < k; ++c) z[cols[c]] = zp[c];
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
  const Eigen::MatrixXd gram = A.transpose() * A;
  const Eigen::VectorXd Atb = A.transpose() * b;
  Eigen::VectorXd w = Atb;  // A^T (b - A x) at x = 0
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
      Eigen::VectorXd z = passive_solution(A, b, gram, Atb, passive);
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
    w = Atb - gram * r.x;
    // A column entered whose own solution had no positive part (dependent on the others): it stays out.
    if (!passive[t]) w[t] = 0.0;
  }
  r.x = r.x.cwiseMax(0.0);
  r.residual = (A * r.x - b).norm();
  return r;
}

}  // namespace knotspan
