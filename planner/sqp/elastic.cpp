#include "planner/sqp/elastic.hpp"

#include <algorithm>
#include <limits>

namespace knotspan::sqp {

ElasticResult solve_elastic(const QpView& qp, const Eigen::VectorXd& g, double rho,
                            const QpOptions& options) {
  const std::vector<int> one(static_cast<std::size_t>(qp.A.rows()), 0);
  return solve_elastic(qp, g, rho, Eigen::VectorXd::Ones(qp.A.rows()), one, 1, options);
}

ElasticResult solve_elastic(const QpView& qp, const Eigen::VectorXd& g, double rho, const Eigen::VectorXd& weight,
                            const std::vector<int>& group, int groups, const QpOptions& options) {
  const int n = static_cast<int>(qp.c.size()), m = qp.A.rows();
  // A violated row with a zero gradient cannot be moved by any step and would pin its ξ at 1 (no progress on
  // the others of its group): it is left out here (seen at samples whose support is only the fixed boundary
  // control points). It still counts in the merit and in the KKT test.
  Eigen::VectorXd b = qp.b;
  std::vector<int> column(static_cast<std::size_t>(m), -1);
  Eigen::VectorXd share = Eigen::VectorXd::Zero(groups);  // each group's weighted violation
  for (int i = 0; i < m; ++i) {
    if (!(g[i] > 0.0)) continue;
    if (qp.A.nonzeros(i) == 0) {
      b[i] = std::numeric_limits<double>::max();
      continue;
    }
    column[static_cast<std::size_t>(i)] = group[static_cast<std::size_t>(i)];
    share[group[static_cast<std::size_t>(i)]] += weight[i] * g[i];
  }
  // Each group's ξ costs ρ times its share of the weighted violation (one group: ρξ + ½ρξ², as before), so
  // the QP trades the groups' violations as the ℓ1 merit does. A group without violated rows keeps ξ = 0
  // (its column is empty; its tiny curvature keeps H positive definite).
  const double total = share.sum();
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n + groups, n + groups);
  H.topLeftCorner(n, n) = qp.H;
  Eigen::VectorXd c(n + groups), lower(n + groups), upper(n + groups);
  c.head(n) = qp.c;
  lower.head(n) = qp.lower;
  upper.head(n) = qp.upper;
  for (int k = 0; k < groups; ++k) {
    const double rk = total > 0.0 ? rho * std::max(share[k] / total, 1e-9) : rho;
    H(n + k, n + k) = rk;
    c[n + k] = rk;
    lower[n + k] = 0.0;
    upper[n + k] = share[k] > 0.0 ? 1.0 : 0.0;
  }
  const SparseRows A = qp.A.with_columns(groups, column, -g.cwiseMax(0.0));
  const QpView e{H, c, A, b, lower, upper};
  QpResult r = solve_qp(e, options);
  ElasticResult out;
  out.xi = 1.0;
  if (r.d.size() == n + groups && total > 0.0) {
    out.xi = 0.0;
    for (int k = 0; k < groups; ++k) out.xi += share[k] / total * r.d[n + k];
  }
  out.qp = r;
  out.qp.d = r.d.head(n);
  out.qp.mu_lower = r.mu_lower.head(n);
  out.qp.mu_upper = r.mu_upper.head(n);
  // active indices of the (n + groups)-variable QP mapped back to the n-variable numbering; the ξ bounds
  // dropped (layout: rows, then the lower bounds of every variable, then the upper bounds)
  out.qp.active.clear();
  for (int k : r.active) {
    if (k < m + n)
      out.qp.active.push_back(k);
    else if (k >= m + n + groups && k < m + 2 * n + groups)
      out.qp.active.push_back(k - groups);
  }
  return out;
}

}  // namespace knotspan::sqp
